"""CableSpan through FMI 2.0 and 3.0 Model Exchange: the 60 declared states (10 modes per family,
amplitudes and momenta; the inactive ones stay 0) integrated by fmpy's own CVode and Euler, against
the FMU's FMI 2.0 co-simulation (its Dormand-Prince over the active states only)."""
import math
import pathlib

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import fmu_from_env

# The first in-plane mode gallops (tests/python/test_span_fmu.py): eccentric ice at -38 deg, two
# in-plane modes, the twist coupled by the eccentricity.
GALLOPING = {"U": 10.0, "L_e": 0.008, "theta_ref": math.radians(-38.0), "q_in1_0": 0.05,
             "n_in": 2}
OUT = ["in_plane_2", "out_of_plane_2", "twist_2", "h", "F_A_Z"]


@pytest.fixture(scope="module")
def span_fmu():
    return fmu_from_env("CABLESPAN_FMU", "CableSpan.fmu")


@pytest.fixture(scope="module")
def span_fmi3(span_fmu):
    return str(pathlib.Path(span_fmu).parent / "CableSpan-fmi3.fmu")


def test_archives_are_valid_and_declare_60_states(span_fmu, span_fmi3):
    for path in (span_fmu, span_fmi3):
        assert validate_fmu(path) == []
        md = read_model_description(path)
        assert md.modelExchange is not None and md.coSimulation is not None
    md = read_model_description(span_fmu)
    assert md.modelExchange.providesDirectionalDerivative
    assert md.numberOfContinuousStates == 60
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states[:2] == ["a_in_1", "a_in_2"] and states[30] == "p_in_1"
    deps = {d.variable.name: {v.name for v in d.dependencies} for d in md.derivatives}
    # q̇ = M⁻¹ (p − B v_qs): momenta and end velocities; ṗ: every state and input.
    assert deps["der(a_in_1)"] >= {"p_in_1", "p_tw_1", "vY_B"}
    assert "a_in_1" not in deps["der(a_in_1)"] and "U" not in deps["der(a_in_1)"]
    assert deps["der(p_in_1)"] >= {"a_in_1", "p_out_3", "U", "psi", "X_A"}


def run_cs(span_fmu, stop, interval, **start):
    # (fmpy passes the tolerance to fmi2SetupExperiment, where it overrides rel_tol.)
    return simulate_fmu(span_fmu, stop_time=stop, output_interval=interval, output=OUT,
                        relative_tolerance=1e-10, start_values={**GALLOPING, **start})


def test_cvode_equals_co_simulation_for_a_galloping_span(span_fmu):
    """CVode (rtol 1e-12 on the 60 states; at 1e-10 its own global error is 5e-7 m here)
    against the FMU's Dormand-Prince (rtol 1e-10, 1.3e-8 m from its 1e-12 run) over 10 s of
    growing galloping: the largest difference relative to each output's range."""
    cs = run_cs(span_fmu, 10.0, 0.02)
    me = simulate_fmu(span_fmu, fmi_type="ModelExchange", solver="CVode",
                      relative_tolerance=1e-12, stop_time=10.0, output_interval=0.02,
                      output=OUT, start_values=GALLOPING)
    assert np.max(np.abs(cs["in_plane_2"])) > 0.05
    for name in OUT:
        scale = np.max(np.abs(cs[name] - cs[name][0])) or np.max(np.abs(cs[name]))
        diff = np.max(np.abs(me[name] - cs[name]))
        print(f"CableSpan {name}: max |ME - CS| = {diff:.2e} on a range of {scale:.2e} "
              f"({diff / scale:.1e} relative)")
        assert scale > 0 and diff < 1e-6 * scale, name


def test_euler_converges_to_co_simulation_at_first_order(span_fmu):
    """fmpy's forward Euler at steps h: tenfold smaller steps give a tenfold smaller error."""
    errors = []
    for h in (1e-3, 1e-4):
        cs = run_cs(span_fmu, 1.0, h)
        me = simulate_fmu(span_fmu, fmi_type="ModelExchange", solver="Euler", step_size=h,
                          stop_time=1.0, output_interval=h, output=OUT, start_values=GALLOPING)
        errors.append(np.max(np.abs(me["in_plane_2"] - cs["in_plane_2"])))
    print(f"CableSpan Euler errors of in_plane_2 at h = 1e-3, 1e-4: {errors[0]:.2e}, {errors[1]:.2e} m "
          f"(ratio {errors[0] / errors[1]:.2f})")
    assert 8.0 < errors[0] / errors[1] < 12.0, errors


def test_fmi3_model_exchange_equals_fmi2_co_simulation(span_fmu, span_fmi3):
    cs = run_cs(span_fmu, 3.0, 0.02)
    me = simulate_fmu(span_fmi3, fmi_type="ModelExchange", relative_tolerance=1e-12,
                      stop_time=3.0, output_interval=0.02, output=OUT, start_values=GALLOPING)
    for name in OUT:
        scale = np.max(np.abs(cs[name] - cs[name][0])) or np.max(np.abs(cs[name]))
        diff = np.max(np.abs(me[name] - cs[name]))
        print(f"CableSpan FMI 3.0 ME {name}: max |ME - CS| = {diff / scale:.1e} of the range")
        assert diff < 1e-6 * scale, name
