"""The coupling study of issue 20 (examples/coupling_study.py) on the built FMUs: the tower-line
example at tower f_x = 3 Hz, no wind, no air, no damping, run by the reference Jacobi master
with and without input extrapolation (fmi2GetRealOutputDerivatives ->
fmi2SetRealInputDerivatives), with and without the master solving the span's end-acceleration
loop, and as the monolithic LineSection (n_spans = 1).

Measured against a 0.1 ms co-simulation reference, the plain wiring converges at least at
first order (loosely, >= 0.8) without, at second (>= 1.6) with extrapolation; against the
monolithic LineSection it converges only once the end accelerations are solved, at second order
with extrapolation (>= 1.7) and first without (<= 1.3); without them it stops at the model
difference. The monolithic model conserves the energy."""
import pathlib
import sys

import pytest
from conftest import fmu_from_env

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import coupling_study  # noqa: E402

FMUS = [("WINDSOURCE_FMU", "WindSource.fmu"), ("TOWER_FMU", "SupportTower.fmu"),
        ("CABLESPAN_FMU", "CableSpan.fmu"), ("LINESECTION_FMU", "LineSection.fmu")]
# A shorter run than the documented one (4 s): the orders and the drift's sign show in 1.5 s.
STOP = 1.5
STEPS = [0.01, 0.005, 0.0025, 0.00125]
COMPARED = ("span.in_plane_2", "span.F_A_Z")


@pytest.fixture(scope="module")
def fmu_dir():
    folders = {pathlib.Path(fmu_from_env(env, name)).parent for env, name in FMUS}
    assert len(folders) == 1, f"the example's FMUs in one folder, not {folders}"
    return folders.pop()


@pytest.fixture(scope="module")
def result(fmu_dir):
    return coupling_study.study(fmu_dir, stop=STOP, steps=STEPS)


def rows(result, method):
    return {r["step"]: r for r in result["rows"] if r["method"] == method}


def test_jacobi_converges_at_least_at_first_order(result):
    for name in COMPARED:
        order = result["orders"]["jacobi"][(name, "cosim")]
        assert order >= 0.8, (name, order)


def test_input_extrapolation_converges_at_second_order(result):
    for name in COMPARED:
        order = result["orders"]["extrapolated"][(name, "cosim")]
        assert order >= 1.6, (name, order)
    # and is the more accurate at every step.
    plain, extrapolated = rows(result, "jacobi"), rows(result, "extrapolated")
    for h in STEPS:
        for name in COMPARED:
            key = f"error_{name}_vs_cosim"
            assert extrapolated[h][key] < plain[h][key], (h, name)


def test_extrapolation_drifts_less_than_jacobi_at_10_ms(result):
    plain = rows(result, "jacobi")[0.01]["drift_vs_reference"]
    extrapolated = rows(result, "extrapolated")[0.01]["drift_vs_reference"]
    # Plain Jacobi gains energy at 3 Hz and 10 ms (why the example uses 8 Hz).
    assert plain > 0
    assert abs(extrapolated) < 0.1 * abs(plain), (extrapolated, plain)


def test_the_system_energy_is_nearly_conserved_by_the_fine_reference(result):
    plain = rows(result, "jacobi")[0.01]["drift_vs_reference"]
    assert abs(result["reference_drift"]) < 0.01 * abs(plain)


def test_the_monolithic_line_section_conserves_the_energy_and_is_converged(result):
    mono = result["monolithic"]
    # The study's system energy, composed from LineSection's span E_mech and tower-top motion,
    # is the FMU's own E_total (+ a constant).
    assert mono["energy_check"] < 1e-9 * mono["energy_range"], mono["energy_check"]
    # Its drift over the run at rel_tol 1e-9 and 10 ms, relative to the energy the span and
    # the towers exchange (the range of the span's E_mech).
    drift = mono["drift"][1e-9]
    assert abs(drift) < 1e-6 * mono["energy_range"], (drift, mono["energy_range"])
    # The reference (rel_tol 1e-12) moves by far less than any error measured against it when
    # its step and tolerance are halved.
    for name in COMPARED:
        finest = rows(result, "extrapolated+accel")[STEPS[-1]][f"error_{name}"]
        assert mono["moved_by_halving"][name] < 1e-4 * finest, (name, mono["moved_by_halving"])


def test_with_the_end_accelerations_solved_the_co_simulation_converges_to_the_monolithic(result):
    for name in COMPARED:
        extrapolated = result["orders"]["extrapolated+accel"][(name, "mono")]
        jacobi = result["orders"]["jacobi+accel"][(name, "mono")]
        assert extrapolated >= 1.7, (name, extrapolated)
        assert 0.8 <= jacobi <= 1.3, (name, jacobi)


def test_without_the_end_accelerations_it_converges_to_another_system(result):
    # The plain wiring's limit (its 0.1 ms run) is off the monolithic result by the end
    # accelerations' inertia in the end forces: at 1.25 ms the extrapolated co-simulation's
    # F_A_Z error is that model difference (within 10 %), not its step's, and 10 times the
    # error with the accelerations solved.
    limit = result["limit"]["span.F_A_Z"]
    plain = rows(result, "extrapolated")[STEPS[-1]]["error_span.F_A_Z"]
    solved = rows(result, "extrapolated+accel")[STEPS[-1]]["error_span.F_A_Z"]
    assert abs(plain / limit - 1.0) < 0.1, (plain, limit)
    assert solved < 0.1 * limit, (solved, limit)


def test_the_monolithic_case_starts_in_the_co_simulation_s_state(fmu_dir):
    # CableSpan with its ends where the towers start (x0, z0) and LineSection with the mapped
    # parameters, both just initialised: the same span state (its mid-span displacement, energy,
    # tension); the end force differs by the end accelerations' inertia only, which the plain
    # co-simulation sets to 0 (the towers start off their 3 Hz equilibrium, so they accelerate).
    towers = {t: coupling_study.component_values(t) for t in coupling_study.TOWERS}
    inputs = {f"{a.upper()}_{end}": towers[t][f"{a}0"]
              for t, end in coupling_study.TOWERS.items() for a in ("x", "z")}
    span, span_vr = coupling_study.open_slave(
        fmu_dir / "CableSpan.fmu", {**coupling_study.component_values("span"), **inputs}, "span")
    line, line_vr = coupling_study.open_slave(
        fmu_dir / "LineSection.fmu", coupling_study.monolithic_parameters(), "line")
    for name in ("in_plane_2", "in_plane_1", "E_mech", "h", "T_total"):
        a = span.getReal([span_vr[name]])[0]
        b = line.getReal([line_vr[f"span1.{name}"]])[0]
        assert abs(a - b) <= 1e-12 * abs(b), (name, a, b)
    a = span.getReal([span_vr["F_A_Z"]])[0]
    b = line.getReal([line_vr["span1.F_A_Z"]])[0]
    assert abs(a - b) > 10.0, (a, b)
    coupling_study.close(span)
    coupling_study.close(line)
