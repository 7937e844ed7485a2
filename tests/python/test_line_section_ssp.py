"""The SSP that `line-section ssp` writes, run in libcosim with examples/cosim.py's runner:
one span between dead ends (examples/line_section/one_span.toml) carries its weight into the
supports; three spans in still air hang their insulators vertical when the spans are equal and
swing them towards the longer span (the higher tension) by the rigid-string balance when they
are not; `line-section report` reads the run's CSV."""
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from conftest import fmu_folder

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import cosim  # noqa: E402

TOOL = ROOT / "target" / "release" / "line-section"
FMUS = ["WindField.fmu", "CableSpan.fmu", "SupportTower.fmu", "SuspensionPoint.fmu",
        "LineSection.fmu"]
G = 9.81


@pytest.fixture(scope="module")
def fmu_dir(fmu_path):
    d = fmu_folder(fmu_path, FMUS)
    if not TOOL.exists():
        pytest.fail(f"{TOOL} not found: cargo build --release --bin line-section")
    return d


def generate(case_text, tmp, name, fmu_dir):
    """Writes the case, runs `line-section ssp --fmus` on it; returns (case path, Example)."""
    case = tmp / f"{name}.toml"
    case.write_text(case_text)
    out = tmp / name
    subprocess.run([str(TOOL), "ssp", str(case), "--out", str(out), "--fmus", str(fmu_dir)],
                   check=True, capture_output=True)
    return case, cosim.Example(out)


def run(example, stop):
    """The run in libcosim of the .ssp that `line-section ssp --fmus` zipped."""
    return example.run_libcosim(example.folder / f"{example.name}.ssp", stop=stop)


def still_air(text):
    """A case in still air: no mean wind, no turbulence, no initial mode amplitude."""
    return (text.replace("U_mean = 15.0", "U_mean = 0.0")
            .replace("turbulence_intensity = 0.1", "turbulence_intensity = 0.0")
            .replace("q_in1_0 = 0.05", ""))


def test_one_span_carries_its_weight_into_the_dead_ends_and_reports(fmu_dir, tmp_path):
    text = still_air((ROOT / "examples" / "line_section" / "one_span.toml").read_text())
    case, ex = generate(text, tmp_path, "one_span", fmu_dir)
    rec = run(ex, stop=2.0)
    # The span's end forces are what the dead ends take (F_z up on the support, negative):
    # together the conductor's weight m g L (m = 1.8 kg/m, L = 200 m, level chord).
    carried = -(rec["span1.F_A_Z"] + rec["span1.F_B_Z"])
    weight = 1.8 * G * 200.0
    assert abs(np.mean(carried) / weight - 1.0) < 1e-5, np.mean(carried)
    # The towers' tops sit at their start values' static deflection, down by W/2 over k_z.
    k_z = 2000.0 * (2 * math.pi * 3.0) ** 2
    assert abs(np.mean(rec["support0.z"]) + weight / 2 / k_z) < 0.02 * weight / 2 / k_z
    csv = tmp_path / "one_span.csv"
    cosim.write_csv(rec, csv)
    report = tmp_path / "report"
    out = subprocess.run([str(TOOL), "report", str(csv), "--case", str(case), "--out",
                          str(report)], check=True, capture_output=True, text=True).stdout
    assert "span1" in out and "support1" in out
    for f in ["spans.csv", "supports.csv", "summary.txt", "line_section.png",
              "line-section-report.record.toml"]:
        assert (report / f).is_file(), f


THREE = """
[line]
n_spans = 3
z_A = 25.0
n_in = 3
n_out = 1
n_twist = 1
zeta_in = 0.3
zeta_out = 0.3
{span_tension}

[run]
step = 0.0005
stop = 4.0

[wind]
U_mean = 0.0
turbulence_intensity = 0.0

[[span]]
L = {l1}
[[span]]
L = 200.0
[[span]]
L = {l1}

"""


def support(mass, f, extra=""):
    return f"[[support]]\n{extra}M = {mass}\nf_x = {f}\nf_y = {f}\nf_z = {f}\n"


# Stiff dead ends, two suspension points on elastic tower tops.
THREE += (support(1e7, 20.0) + 2 * support(1e6, 10.0, "c_swing = 3e4\n")
          + support(1e7, 20.0))


def test_three_equal_spans_in_still_air_hang_their_insulators_vertical(fmu_dir, tmp_path):
    _, ex = generate(THREE.format(span_tension="T = 25000.0", l1=200.0), tmp_path, "equal",
                     fmu_dir)
    rec = run(ex, stop=1.0)
    for k in (1, 2):
        for angle in ("phi_x", "phi_y"):
            worst = np.max(np.abs(rec[f"support{k}.{angle}"]))
            assert worst < 1e-6, (k, angle, worst)
    # The supports carry the conductor (1.8 kg/m over 600 m) and the two strings (70 kg each):
    # the dead ends' span end forces and the suspension points' crossarm forces, up.
    carried = -(rec["span1.F_A_Z"] + rec["span3.F_B_Z"] + rec["support1.F_z"]
                + rec["support2.F_z"])
    weight = G * (1.8 * 600.0 + 2 * 70.0)
    assert abs(np.mean(carried) / weight - 1.0) < 1e-4, np.mean(carried) / weight - 1.0


def test_unequal_spans_swing_the_insulators_towards_the_longer_span(fmu_dir, tmp_path):
    # The same sag in every span: the longer the span the higher its tension, T = q L²/(8 sag).
    _, ex = generate(THREE.format(span_tension="sag = 4.0", l1=300.0), tmp_path, "unequal",
                     fmu_dir)
    rec = run(ex, stop=10.0)
    last = rec["time"] > 8.0  # settled (the string and span modes are damped): the last 2 s

    def mean(name):
        return float(np.mean(rec[name][last]))

    # support1 has the long span 1 on its -X side: it swings towards -X; support2 towards +X.
    phi1, phi2 = mean("support1.phi_x"), mean("support2.phi_x")
    assert phi1 < -1e-2 and phi2 > 1e-2, (phi1, phi2)
    # The rigid-string balance: tan φ_x = ΔH / (W_s/2 + W_t + V) with ΔH and V the two spans'
    # end forces on the clamp (the defaults' string: 60 kg, 10 kg tip) [Zhou2017].
    dh = mean("span1.F_B_X") + mean("span2.F_A_X")
    v = -(mean("span1.F_B_Z") + mean("span2.F_A_Z"))
    expected = math.atan2(dh, G * (60.0 / 2 + 10.0) + v)
    assert abs(phi1 - expected) < 0.02 * abs(expected), (phi1, expected)
    # Symmetric section, mirrored swings.
    assert abs(phi1 + phi2) < 1e-3 * abs(phi1)
    # The swing relieves most of the initial difference of the horizontal tensions.
    h1 = 1.8 * G * 300.0**2 / (8 * 4.0)
    h2 = 1.8 * G * 200.0**2 / (8 * 4.0)
    assert abs(dh) < 0.05 * (h1 - h2), (dh, h1 - h2)
    # The same case as one LineSection FMU (`line-section parameters`), which starts at its
    # still-air equilibrium: the co-simulation settles to the monolithic model's swing and loads.
    mono = monolithic(ex.folder.parent / "unequal.toml", tmp_path, fmu_dir, stop=0.5)
    assert abs(mono["support1.phi_x"][-1] - phi1) < 5e-3 * abs(phi1), \
        (mono["support1.phi_x"][-1], phi1)
    assert abs(mono["support2.phi_x"][-1] - phi2) < 5e-3 * abs(phi2)
    for name in ("span1.F_B_X", "span2.F_A_Z", "support1.F_z"):
        assert abs(mono[name][-1] - mean(name)) < 3e-3 * abs(mean(name)), \
            (name, mono[name][-1], mean(name))


def monolithic(case, tmp, fmu_dir, stop, outputs=None):
    """The case run as the monolithic LineSection FMU with the parameter set `line-section
    parameters` writes (fmpy, co-simulation), recording `outputs` every 0.05 s."""
    from fmpy import simulate_fmu

    ssv = tmp / f"{case.stem}_line.ssv"
    subprocess.run([str(TOOL), "parameters", str(case), "--out", str(ssv)], check=True,
                   capture_output=True)
    start = {name: value for name, _, value in cosim.read_ssv(ssv)}
    if outputs is None:
        outputs = ["support1.phi_x", "support2.phi_x", "span1.F_B_X", "span2.F_A_Z",
                   "support1.F_z"]
    return simulate_fmu(str(fmu_dir / "LineSection.fmu"), stop_time=stop, output_interval=0.05,
                        start_values=start, output=outputs)


def test_fmpy_ssp_runs_the_generated_ssp_as_the_reference_master_does(fmu_dir, tmp_path):
    # fmpy.ssp starts every connector at 0 (examples/cosim.py): so does the reference master
    # with init="zero"; on the same wiring they agree to rounding (turbulent one-span case).
    _, ex = generate((ROOT / "examples" / "line_section" / "one_span.toml").read_text(),
                     tmp_path, "one_span", fmu_dir)
    fmpy_run = ex.run_fmpy_ssp(ex.folder / "one_span.ssp", stop=2.0)
    reference = ex.run_reference(fmu_dir, stop=2.0, init="zero")
    for signal in ["span1.in_plane_2",
                   "span1.F_A_Z", "span1.T_total", "support0.z", "support1.x", "wind.U_1"]:
        assert cosim.max_difference(reference, fmpy_run, signal) < 1e-9, signal


# The loads and motions compared under turbulence — the string's swing across and along the
# line, its crossarm loads, a dead end's transverse load, mid-span of the middle span — and how
# far the co-simulation may be from LineSection, a fraction of the signal's range over the run:
# about twice the difference measured at 0.5 ms, which stays put at 0.25 and 0.125 ms (the end
# accelerations' inertia the SSP leaves out, docs/line-generator.md, not a step error).
TURBULENT = {"support1.phi_y": 0.02, "support1.phi_x": 0.01, "support1.F_y": 0.06,
             "support1.F_z": 5e-3, "span1.F_A_Y": 0.02, "span2.out_of_plane_2": 5e-3,
             "span2.in_plane_2": 5e-3}


def turbulent(wind, tmp, name, fmu_dir, stop, outputs=()):
    """The three equal spans in turbulent wind (`wind`: more [wind] lines) as the generated SSP
    in libcosim and as LineSection; returns (Example, co-simulation, LineSection, at) with
    at(record, name) a signal at LineSection's output times after the start, and asserts that
    both agree to TURBULENT's fractions of each signal's range."""
    text = THREE.format(span_tension="T = 25000.0", l1=200.0).replace(
        "U_mean = 0.0\nturbulence_intensity = 0.0\n",
        "U_mean = 15.0\nturbulence_intensity = 0.2\nseed = 3\n" + wind)
    case, ex = generate(text, tmp, name, fmu_dir)
    ex.record += [s for s in outputs if s not in ex.record]
    rec = run(ex, stop=stop)
    mono = monolithic(case, tmp, fmu_dir, stop,
                      outputs=list(TURBULENT) + [f"wind.U_{j}" for j in (1, 2, 3)])
    t = mono["time"][1:]

    def at(record, name):
        return np.interp(t, record["time"], record[name])

    for name, tolerance in TURBULENT.items():
        error = np.max(np.abs(at(rec, name) - mono[name][1:]))
        assert error < tolerance * np.ptp(mono[name]), (name, error, np.ptp(mono[name]))
    return ex, rec, mono, at


def test_one_station_per_span_in_a_wind_profile_agrees_with_line_section(fmu_dir, tmp_path):
    # A steep profile: the SSP's spans take the station's wind uniform, as LineSection does
    # (their own profile about it lowered the wind at the sag: span2.out_of_plane_2 was 0.084 m
    # off LineSection, 6 % of its range).
    _, rec, mono, at = turbulent("alpha_profile = 0.3\n", tmp_path, "profile", fmu_dir, 2.0)
    for j in (1, 2, 3):
        assert np.max(np.abs(at(rec, f"wind.U_{j}") - mono[f"wind.U_{j}"][1:])) < 1e-9, j


def test_three_stations_per_span_under_turbulence_agree_with_line_section(fmu_dir, tmp_path):
    # Three field stations per span (issue 20); co-simulation and LineSection agree (turbulent).
    stop = 2.0
    speeds = [("wind", f"U_{k}") for k in range(1, 8)]
    ex, rec, mono, at = turbulent("stations_per_span = 3\n", tmp_path, "stations", fmu_dir,
                                  stop, speeds)
    # The field's 2N + 1 stations: the supports and the mid-spans of the 200 m level chain.
    wind = {name: value for name, _, value in ex.parameters("wind")}
    assert [float(v) for v in wind["positions"].split(",")] == [100.0 * k for k in range(7)]
    assert [float(v) for v in wind["heights"].split(",")] == [25.0] * 7
    # LineSection's field has the SSP's stations (same synthesis and seed): its mid-span speeds
    # are the WindField's stations 2, 4, 6 to rounding (each station's series depends on every
    # station's position through the coherence).
    for j in (1, 2, 3):
        assert np.max(np.abs(at(rec, f"wind.U_{2 * j}") - mono[f"wind.U_{j}"][1:])) < 1e-9, j
    # The speeds differ along each span (end A, mid-span, end B).
    for a, b in [(1, 2), (2, 3), (3, 4)]:
        assert np.ptp(rec[f"wind.U_{a}"] - rec[f"wind.U_{b}"]) > 0.5, (a, b)
    # The three stations matter: the same field with each span's speed the mid-span station's,
    # uniform over the span (CableSpan's wind_stations = 0, its U wired from station 2j), moves
    # the dead end's load and the middle span far more than co-simulation and LineSection differ.
    for j in (1, 2, 3):
        ssv = ex.folder / ex.components[f"span{j}"][1]
        ssv.write_text(ssv.read_text().replace(
            '"wind_stations"><ssv:Integer value="3"/>', '"wind_stations"><ssv:Integer value="0"/>'))
    uniform = ex.run_libcosim(ex.build_ssp(fmu_dir, tmp_path / "uniform.ssp"), stop=stop)
    for name in ("span1.F_A_Y", "support1.F_z", "span2.out_of_plane_2"):
        error = np.max(np.abs(at(rec, name) - mono[name][1:]))
        change = np.max(np.abs(at(uniform, name) - at(rec, name)))
        assert change > 10 * error, (name, change, error)
