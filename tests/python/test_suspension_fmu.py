"""External checks of the packaged SuspensionPoint FMU with fmpy: the insulator string between
span k (its end B) and span k+1 (its end A), against the closed forms of docs/suspension.md, and
coupled to two CableSpan FMUs."""
import math

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import Recorder, assert_rollback_replays, fmu_from_env, slave

G = 9.81
# The defaults: l = 3 m, m_string = 60 kg, m_tip = 10 kg.
L, M_S, M_T = 3.0, 60.0, 10.0
WEIGHT = (M_S + M_T) * G
PORT = ["X", "Y", "Z", "vX", "vY", "vZ"]


@pytest.fixture(scope="session")
def suspension_fmu():
    return fmu_from_env("SUSPENSION_FMU", "SuspensionPoint.fmu")


def spans(h, v, dh=0.0):
    """Span k's end B and span k+1's end A forces: tensions H and H + dH, half of V each."""
    return {"F_B_X": -h, "F_B_Z": -v / 2, "F_A_X": h + dh, "F_A_Z": -v / 2}


@pytest.mark.parametrize("suffix", ["", "-fmi3"])
def test_validate_fmu_reports_no_problems(suspension_fmu, suffix):
    assert validate_fmu(suspension_fmu.replace(".fmu", f"{suffix}.fmu")) == []


def test_ports_carry_the_span_and_tower_names(suspension_fmu):
    md = read_model_description(suspension_fmu)
    assert md.modelName == "SuspensionPoint"
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    assert inputs == ["F_B_X", "F_B_Y", "F_B_Z", "F_A_X", "F_A_Y", "F_A_Z",
                      "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert outputs == [f"{q}_{e}" for e in "BA" for q in PORT] + \
        ["phi_x", "phi_y", "omega_x", "omega_y", "T_string", "F_x", "F_y", "F_z", "E_mech",
         "x_top", "y_top", "z_top", "vx_top", "vy_top", "vz_top"]
    # The span's inputs and outputs of the same names, the other way round.
    span = read_model_description(fmu_from_env("CABLESPAN_FMU", "CableSpan.fmu"))
    span_io = {v.name: v.causality for v in span.modelVariables}
    for e in "BA":
        for q in PORT:
            assert span_io[f"{q}_{e}"] == "input"
        for axis in "XYZ":
            assert span_io[f"F_{e}_{axis}"] == "output"
    tower = read_model_description(fmu_from_env("TOWER_FMU", "SupportTower.fmu"))
    tower_io = {v.name: v.causality for v in tower.modelVariables}
    for name in ["x", "y", "z", "vx", "vy", "vz"]:
        assert tower_io[name] == "output"
    for name in ["F_x", "F_y", "F_z"]:
        assert tower_io[name] == "input"
    deps = {u.variable.name: sorted(v.name for v in u.dependencies) for u in md.outputs}
    assert deps["X_B"] == sorted(["x", "x_top", "phi_x", "phi_y"])
    # Every Real parameter has both bounds.
    for v in md.modelVariables:
        if v.causality == "parameter" and v.type == "Real":
            assert v.min is not None and v.max is not None, v.name


def test_still_air_equal_spans_hang_vertical(suspension_fmu):
    r = simulate_fmu(suspension_fmu, stop_time=10.0, output_interval=0.05,
                     start_values=spans(25_000.0, 4_000.0),
                     output=["phi_x", "phi_y", "X_B", "Z_A", "F_x", "F_y", "F_z", "T_string"])
    for name in ["phi_x", "phi_y", "X_B", "Z_A", "F_x", "F_y"]:
        assert np.all(r[name] == 0.0), name
    assert np.all(r["F_z"] == -(4_000.0 + WEIGHT))
    assert np.all(r["T_string"] == 4_000.0 + WEIGHT)


def test_unequal_tensions_swing_towards_the_higher_one_by_the_closed_form(suspension_fmu):
    h, dh, v = 25_000.0, 1_500.0, 4_000.0
    r = simulate_fmu(suspension_fmu, stop_time=30.0, output_interval=0.1,
                     start_values={**spans(h, v, dh), "c_swing": 4_000.0},
                     output=["phi_x", "phi_y", "X_A", "X_B", "Z_B", "F_x", "F_z"])
    phi = math.atan(dh / (G * (M_S / 2 + M_T) + v))  # tan φ = ΔH / (W_s/2 + W_t + V)
    assert r["phi_x"][-1] == pytest.approx(phi, rel=1e-9)
    assert np.all(r["phi_y"] == 0.0)
    assert r["X_B"][-1] == r["X_A"][-1] == pytest.approx(L * math.sin(phi), rel=1e-9)
    assert r["Z_B"][-1] == pytest.approx(L * (1 - math.cos(phi)), rel=1e-8)
    assert r["F_x"][-1] == pytest.approx(dh, rel=1e-9)
    assert r["F_z"][-1] == pytest.approx(-(v + WEIGHT), rel=1e-12)


def test_small_free_swing_has_the_frequency_of_the_equivalent_pendulum(suspension_fmu):
    theta0 = 1e-3
    r = simulate_fmu(suspension_fmu, stop_time=40.0, output_interval=0.005,
                     start_values={"c_swing": 0.0, "phi_x0": theta0}, output=["phi_x"])
    t, p = r["time"], r["phi_x"]
    k = np.nonzero((p[:-1] < 0) & (p[1:] >= 0))[0]
    crossings = t[k] + (t[k + 1] - t[k]) * p[k] / (p[k] - p[k + 1])
    w = 2 * math.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])
    l_eff = (M_S / 3 + M_T) * L / (M_S / 2 + M_T)  # I / S
    expected = math.sqrt(G / l_eff) * (1 - theta0 ** 2 / 16)
    assert w == pytest.approx(expected, rel=1e-8)


def test_bad_input_is_refused_naming_it_and_the_state_is_kept(suspension_fmu, tmp_path):
    rec = Recorder()
    fmu, vrs = slave(suspension_fmu, extract(suspension_fmu, unzipdir=str(tmp_path / "x")),
                     recorder=rec)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vrs["F_A_X"], vrs["phi_y0"]], [2_000.0, 0.1])
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.1)

    def advance():
        fmu.doStep(0.1, 0.2)
        return fmu.getReal([vrs["phi_x"], vrs["phi_y"], vrs["T_string"]])

    # FMU states: a rollback replays the step bit for bit.
    assert_rollback_replays(fmu, advance)
    before = fmu.getReal([vrs["phi_x"], vrs["phi_y"], vrs["omega_x"], vrs["F_x"]])
    with pytest.raises(FMICallException):
        fmu.setReal([vrs["F_B_X"]], [float("nan")])
    assert any("F_B_X = NaN" in msg for _, _, msg in rec.messages), rec.messages
    assert fmu.getReal([vrs["phi_x"], vrs["phi_y"], vrs["omega_x"], vrs["F_x"]]) == before
    fmu.freeInstance()


def test_fmi3_gives_the_fmi2_results_bit_for_bit(suspension_fmu):
    start = {**spans(20_000.0, 3_000.0, 800.0), "F_B_Y": 400.0, "F_A_Y": 350.0, "az": 0.3}
    out = ["phi_x", "phi_y", "T_string", "F_x", "F_y", "F_z", "vY_A"]
    a = simulate_fmu(suspension_fmu, stop_time=3.0, output_interval=0.01, start_values=start,
                     output=out)
    b = simulate_fmu(suspension_fmu.replace(".fmu", "-fmi3.fmu"), stop_time=3.0,
                     output_interval=0.01, start_values=start, output=out)
    for name in out:
        assert np.array_equal(a[name], b[name]), name
    assert np.max(np.abs(a["phi_y"])) > 0.01


# The Jacobi loop's step: since the spans' chord-wise end forces carry the stretch parabola's
# generalised force (docs/span.md, "End forces") this explicit loop diverges at 1 ms.
STEP = 5e-4


def test_between_two_cable_spans_it_hangs_vertical_for_equal_spans_and_swings_by_the_closed_form(
        suspension_fmu, tmp_path):
    """Span k (its end B) -- SuspensionPoint -- span k+1 (its end A), name to name, a Jacobi
    loop at 0.5 ms. Equal spans in still air: the string stays vertical. Span k+1 at a higher static
    tension: the string swings towards it until the spans' own end forces (which change as the
    clamp moves) satisfy tan φ = ΔH / (W_s/2 + W_t + V). The hinge damper is high (3000 N m s):
    with 300 N m s or less this explicit loop diverged at 1 ms even before (docs/suspension.md)."""
    from fmpy.fmi2 import FMU2Slave

    span_fmu = fmu_from_env("CABLESPAN_FMU", "CableSpan.fmu")

    def load(path, name):
        md = read_model_description(path)
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path, str(tmp_path / name)),
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        fmu.instantiate()
        return fmu, {v.name: v.valueReference for v in md.modelVariables}

    def run(t1, t2, n):
        sus, sv = load(suspension_fmu, f"sus{t1}{t2}")
        k, kv = load(span_fmu, f"k{t1}{t2}")
        k1, k1v = load(span_fmu, f"k1{t1}{t2}")
        for span, vr, tension in [(k, kv, t1), (k1, k1v, t2)]:
            span.setupExperiment(startTime=0.0)
            span.enterInitializationMode()
            # Damped spans so that the coupled system comes to rest.
            span.setReal([vr["U"], vr["T"], vr["zeta_in"], vr["zeta_out"]],
                         [0.0, tension, 0.5, 0.5])
            span.exitInitializationMode()
        sus.setupExperiment(startTime=0.0)
        sus.enterInitializationMode()
        sus.setReal([sv["c_swing"]], [3_000.0])
        sus.exitInitializationMode()
        to_b = [f"{q}_B" for q in PORT]
        to_a = [f"{q}_A" for q in PORT]
        force_b = [f"F_B_{a}" for a in "XYZ"]
        force_a = [f"F_A_{a}" for a in "XYZ"]
        h = STEP
        for i in range(n):
            # Jacobi: every output at t, then every input, then every step.
            clamp_b = sus.getReal([sv[q] for q in to_b])
            clamp_a = sus.getReal([sv[q] for q in to_a])
            fb = k.getReal([kv[q] for q in force_b])
            fa = k1.getReal([k1v[q] for q in force_a])
            k.setReal([kv[q] for q in to_b], clamp_b)
            k1.setReal([k1v[q] for q in to_a], clamp_a)
            sus.setReal([sv[q] for q in force_b + force_a], fb + fa)
            for f in (sus, k, k1):
                f.doStep(i * h, h)
        result = {
            "phi_x": sus.getReal([sv["phi_x"]])[0],
            "phi_y": sus.getReal([sv["phi_y"]])[0],
            "omega_x": sus.getReal([sv["omega_x"]])[0],
            "F": np.add(k.getReal([kv[q] for q in force_b]),
                        k1.getReal([k1v[q] for q in force_a])),
        }
        for f in (sus, k, k1):
            f.terminate()
            f.freeInstance()
        return result

    equal = run(25_000.0, 25_000.0, round(0.5 / STEP))
    assert equal["phi_x"] == 0.0 and equal["phi_y"] == 0.0
    assert equal["F"][0] == 0.0 and equal["F"][2] < 0.0
    # The coupled system settles slowly (a slow mode of the spans, damped by the hinge); at
    # 40 s what is left of the motion (|ω| < 1e-5 rad/s) is within the tolerance.
    unequal = run(25_000.0, 27_000.0, round(40.0 / STEP))
    dh, v = unequal["F"][0], -unequal["F"][2]
    assert unequal["phi_x"] > 0.0 and dh > 0.0 and abs(unequal["omega_x"]) < 1e-5
    assert unequal["phi_x"] == pytest.approx(math.atan(dh / (G * (M_S / 2 + M_T) + v)), rel=1e-3)
    # The spans' own stiffness takes most of the 2 kN difference: the swing relieves it.
    assert 0.0 < dh < 100.0


@pytest.mark.parametrize("suffix", ["", "-fmi3"])
def test_model_exchange_with_cvode_settles_at_the_closed_form(suspension_fmu, suffix):
    h, dh, v = 25_000.0, 1_500.0, 4_000.0
    r = simulate_fmu(suspension_fmu.replace(".fmu", f"{suffix}.fmu"), fmi_type="ModelExchange",
                     stop_time=30.0, output_interval=0.1, relative_tolerance=1e-10,
                     start_values={**spans(h, v, dh), "c_swing": 4_000.0},
                     output=["phi_x", "phi_y", "F_x", "T_string"])
    phi = math.atan(dh / (G * (M_S / 2 + M_T) + v))
    assert r["phi_x"][-1] == pytest.approx(phi, rel=1e-6)
    assert r["F_x"][-1] == pytest.approx(dh, rel=1e-6)
    assert np.all(r["phi_y"] == 0.0)
