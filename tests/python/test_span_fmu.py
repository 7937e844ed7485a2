"""External validation of the CableSpan FMU with fmpy."""
import math

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import Recorder, fmu_from_env, slave, write_table
from test_fmu_fmpy import growth_rate

M, G, L, T, EA, RHO, D = 1.8, 9.81, 200.0, 25_000.0, 2.9e7, 1.25, 0.0286  # FMU start values


@pytest.fixture(scope="session")
def span_fmu():
    return fmu_from_env("CABLESPAN_FMU", "CableSpan.fmu")


def irvine_first_symmetric():
    """First in-plane symmetric frequency [rad/s] of the default span from Irvine's equation
    tan(w/2) = w/2 - (4/lambda^2)(w/2)^3, w = omega L / sqrt(T/m) (Irvine & Caughey 1974)."""
    q = M * G
    sag = q * L**2 / (8 * T)
    le = L * (1 + 8 * (sag / L) ** 2)
    lam2 = (q * L / T) ** 2 * L * EA / (T * le)
    f = lambda w: math.tan(w / 2) - w / 2 + 4 / lam2 * (w / 2) ** 3
    lo, hi = math.pi + 1e-9, 3 * math.pi - 1e-9
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if f(mid) > 0 else (mid, hi)
    return 0.5 * (lo + hi) * math.sqrt(T / M) / L


def test_validate_fmu_reports_no_problems(span_fmu):
    assert validate_fmu(span_fmu) == []


def test_model_structure_declares_the_direct_dependencies(span_fmu):
    md = read_model_description(span_fmu)
    deps = {u.variable.name: sorted(v.name for v in u.dependencies) for u in md.outputs}
    # With Model Exchange the knowns are the inputs and the 60 declared states.
    amplitudes = [f"a_{f}_{k}" for f in ("in", "out") for k in range(1, 11)]
    displacements = sorted([f"{c}_{e}" for c in "XYZ" for e in "AB"] + amplitudes)
    assert deps["h"] == displacements
    # The end forces come from the equilibrium of the whole span: the loads and the inertia
    # (every input and state, the end accelerations included).
    assert len(deps["F_A_Z"]) == 86 and "aZ_B" in deps["F_A_Z"] and "p_tw_10" in deps["F_A_Z"]
    assert deps["q_in_1"] == ["a_in_1"] and deps["q_out_3"] == ["a_out_3"]
    # The twist may be quasi-static (a parameter), so it is declared to depend on every input
    # and state.
    # (20 inputs: U, psi, phi, U_w_1..U_w_5, the ends' displacements and velocities.)
    assert len(deps["twist_2"]) == 80 and len(deps["E_mech"]) == 80
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate


def test_still_air_span_hangs_with_its_weight_on_the_towers(span_fmu):
    r = simulate_fmu(span_fmu, stop_time=2.0, output_interval=0.5,
                     start_values={"U": 0.0, "chord_angle": 0.2},
                     output=["F_A_X", "F_B_X", "F_A_Z", "F_B_Z", "h", "in_plane_2"])
    w = M * G * L
    assert r["F_A_Z"][-1] + r["F_B_Z"][-1] == pytest.approx(-w, rel=1e-9)
    assert r["F_A_X"][-1] == pytest.approx(-r["F_B_X"][-1], rel=1e-9)
    assert np.all(r["h"] == 0.0) and np.all(r["in_plane_2"] == 0.0)


def test_first_in_plane_mode_gallops_at_den_hartogs_rate(span_fmu, tmp_path):
    # C_D = 1, C_L = -3 sin(alpha): Den Hartog coefficient C_D + C_L' = -2 at alpha = 0.
    table = write_table(tmp_path / "dh.csv", lambda a: 1.0, lambda a: -3.0 * math.sin(a))
    w1 = irvine_first_symmetric()
    zeta, u = 0.01, 14.0
    expected = -zeta * w1 + RHO * u * D * 2.0 / (4 * M)
    r = simulate_fmu(span_fmu, stop_time=60.0, output_interval=0.05,
                     start_values={"coefficient_table": table, "U": u, "zeta_in": zeta,
                                   "theta_ref": 0.0,  # the mean angle of attack 0
                                   "n_in": 5, "n_out": 0, "n_twist": 0, "q_in1_0": 1e-4},
                     output=["in_plane_2"])
    rate = growth_rate(r["time"], r["in_plane_2"])
    assert rate == pytest.approx(expected, rel=0.02)
    # Below the onset speed the same mode decays.
    u_c = 4 * M * zeta * w1 / (RHO * D * 2.0)
    r = simulate_fmu(span_fmu, stop_time=60.0, output_interval=0.05,
                     start_values={"coefficient_table": table, "U": 0.8 * u_c, "zeta_in": zeta,
                                   "theta_ref": 0.0,
                                   "n_in": 5, "n_out": 0, "n_twist": 0, "q_in1_0": 1e-4},
                     output=["in_plane_2"])
    assert growth_rate(r["time"], r["in_plane_2"]) < 0


def test_serialized_state_replays_bit_for_bit(span_fmu, tmp_path):
    unzip = extract(span_fmu, unzipdir=str(tmp_path / "x"))
    fmu, vrs = slave(span_fmu, unzip)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vrs["q_in1_0"], vrs["U"]], [0.2, 12.0])
    fmu.setInteger([vrs["n_in"], vrs["n_out"]], [3, 2])
    fmu.exitInitializationMode()
    outs = [vrs[n] for n in ["in_plane_2", "out_of_plane_2", "twist_2", "h", "F_B_Z"]]
    t, h = 0.0, 0.1
    for _ in range(20):
        fmu.doStep(t, h)
        t += h
    state = fmu.serializeFMUstate(fmu.getFMUstate())
    first = []
    for k in range(20):
        fmu.setReal([vrs["vZ_B"]], [0.01 * math.sin(k)])
        fmu.doStep(t + k * h, h)
        first.append(fmu.getReal(outs))
    fmu.setFMUstate(fmu.deSerializeFMUstate(state))
    second = []
    for k in range(20):
        fmu.setReal([vrs["vZ_B"]], [0.01 * math.sin(k)])
        fmu.doStep(t + k * h, h)
        second.append(fmu.getReal(outs))
    assert first == second
    fmu.terminate()
    fmu.freeInstance()


def test_bad_parameters_are_rejected_with_the_variable_named(span_fmu, tmp_path):
    unzip = extract(span_fmu, unzipdir=str(tmp_path / "x"))
    rec = Recorder()
    fmu, vrs = slave(span_fmu, unzip, recorder=rec)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setInteger([vrs["n_in"]], [11])
    assert any("n_in = 11 is invalid" in m for _, _, m in rec.messages)
    fmu.freeInstance()
    # A cross-check at initialisation: sag beyond the shallow-cable range.
    rec = Recorder()
    fmu, vrs = slave(span_fmu, unzip, recorder=rec)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vrs["sag"]], [30.0])
    with pytest.raises(FMICallException):
        fmu.exitInitializationMode()
    assert any("sag = 30 is invalid" in m for _, _, m in rec.messages)
    fmu.freeInstance()


def test_gallop_study_runs_the_span_and_agrees_with_a_direct_fmpy_run(span_fmu, tmp_path):
    """The span in a gallop-study (seed 002's wind speed x eccentricity): the study's amplitude
    metric equals the one computed here from fmpy.simulate_fmu of the same case."""
    from gallop_study import execute, store
    from gallop_study.study import load

    path = tmp_path / "span.toml"
    path.write_text(f'''name = "span"
fmu = "{span_fmu}"
results = "{tmp_path / 'res'}"
stop_time = 40.0
output_interval = 0.02
[wind]
source = "constant"
[fixed]
theta_ref = {{ value = -38.0, unit = "deg" }}
q_in1_0 = 0.05
[vary]
U = {{ values = [1.0, 10.0] }}
L_e = {{ values = [0.0, 0.008] }}
[metrics]
extract = ["amplitude(in_plane_2)"]
tail = 0.25
window = 4.0
gallop_variable = "in_plane_2"
gallop_amplitude = 0.05
''')
    study = load(path)
    execute.execute(study, serial=True, progress=False)
    rows = store.read(study.results).to_pylist()
    assert len(rows) == 4 and all(r["status"] == "ok" for r in rows)
    amp = {(r["U"], r["L_e"]): r["amplitude_in_plane_2"] for r in rows}
    # Below the onset the 5 cm seed decays; at 10 m/s the first in-plane mode gallops.
    assert amp[(1.0, 0.0)] < 0.05 < amp[(10.0, 0.0)]
    r = simulate_fmu(span_fmu, stop_time=40.0, output_interval=0.02,
                     start_values={"U": 10.0, "L_e": 0.008, "theta_ref": math.radians(-38.0),
                                   "q_in1_0": 0.05}, output=["in_plane_2"])
    tail = r["in_plane_2"][r["time"] >= 30.0]
    # The same case straight from fmpy (the tail's first sample may differ by one).
    assert amp[(10.0, 0.008)] == pytest.approx(0.5 * (tail.max() - tail.min()), rel=1e-2)
