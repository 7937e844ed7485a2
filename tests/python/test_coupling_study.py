"""The coupling study of issue 20 (examples/coupling_study.py) on the built FMUs: the tower-line
example at tower f_x = 3 Hz, still air, no damping, run by the reference Jacobi master with and
without input extrapolation (fmi2GetRealOutputDerivatives -> fmi2SetRealInputDerivatives).
The measured convergence orders against a 0.1 ms reference: at least first order (loosely,
>= 0.8) without, second (>= 1.6) with extrapolation; extrapolation's energy drift at 10 ms is
far below plain Jacobi's."""
import pathlib
import sys

import pytest
from conftest import fmu_from_env

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import coupling_study  # noqa: E402

FMUS = [("WINDSOURCE_FMU", "WindSource.fmu"), ("TOWER_FMU", "SupportTower.fmu"),
        ("CABLESPAN_FMU", "CableSpan.fmu")]
# A shorter run than the documented one (4 s): the orders and the drift's sign show in 1.5 s.
STOP = 1.5
STEPS = [0.01, 0.005, 0.0025, 0.00125]


@pytest.fixture(scope="module")
def result():
    folders = {pathlib.Path(fmu_from_env(env, name)).parent for env, name in FMUS}
    assert len(folders) == 1, f"the example's FMUs in one folder, not {folders}"
    return coupling_study.study(folders.pop(), stop=STOP, steps=STEPS)


def rows(result, method):
    return {r["step"]: r for r in result["rows"] if r["method"] == method}


def test_jacobi_converges_at_least_at_first_order(result):
    for name, order in result["orders"]["jacobi"].items():
        assert order >= 0.8, (name, order)


def test_input_extrapolation_converges_at_second_order(result):
    for name, order in result["orders"]["extrapolated"].items():
        assert order >= 1.6, (name, order)
    # and is the more accurate at every step.
    plain, extrapolated = rows(result, "jacobi"), rows(result, "extrapolated")
    for h in STEPS:
        for name in ("error_span.in_plane_2", "error_span.F_A_Z"):
            assert extrapolated[h][name] < plain[h][name], (h, name)


def test_extrapolation_drifts_less_than_jacobi_at_10_ms(result):
    plain = rows(result, "jacobi")[0.01]["drift_vs_reference"]
    extrapolated = rows(result, "extrapolated")[0.01]["drift_vs_reference"]
    # Plain Jacobi gains energy at 3 Hz and 10 ms (why the example uses 8 Hz).
    assert plain > 0
    assert abs(extrapolated) < 0.1 * abs(plain), (extrapolated, plain)


def test_the_system_energy_is_nearly_conserved_by_the_fine_reference(result):
    # Its residual (the span's end accelerations are not connected) is far below the coupling's.
    plain = rows(result, "jacobi")[0.01]["drift_vs_reference"]
    assert abs(result["reference_drift"]) < 0.01 * abs(plain)
