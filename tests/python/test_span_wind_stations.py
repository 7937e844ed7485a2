"""CableSpan's wind speed stations (docs/span.md, "Wind along the span") through fmpy: three
equal stations are the uniform wind, and a speed linear from end A to end B gives the
closed-form reactions of its drag."""
import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import write_table
from test_span_fmu import D, L, RHO, span_fmu  # noqa: F401 (the fixture)

OUTPUTS = ["F_A_X", "F_A_Y", "F_A_Z", "F_B_X", "F_B_Y", "F_B_Z", "h", "in_plane_2",
           "out_of_plane_2", "twist_2", "E_mech"]


def test_the_station_inputs_are_declared_and_bounded(span_fmu):
    md = read_model_description(span_fmu)
    v = {x.name: x for x in md.modelVariables}
    for i in range(1, 6):
        u = v[f"U_w_{i}"]
        assert u.causality == "input" and u.min == "0.0" and u.max == "100.0"
    assert v["wind_stations"].max == "5"
    deps = {u.variable.name: {d.name for d in u.dependencies} for u in md.outputs}
    assert {f"U_w_{i}" for i in range(1, 6)} <= deps["F_A_Y"]


def test_three_equal_stations_are_the_uniform_wind(span_fmu):
    common = {"q_in1_0": 0.05, "psi": 0.3, "L_e": 0.004}
    uniform = simulate_fmu(span_fmu, stop_time=2.0, output_interval=0.1, output=OUTPUTS,
                           start_values={**common, "U": 12.0})
    # U is not used for the speed with stations.
    stations = simulate_fmu(span_fmu, stop_time=2.0, output_interval=0.1, output=OUTPUTS,
                            start_values={**common, "U": 3.0, "wind_stations": 3,
                                          "U_w_1": 12.0, "U_w_2": 12.0, "U_w_3": 12.0})
    for name in OUTPUTS:
        scale = max(np.abs(uniform[name]).max(), 1e-12)
        assert np.abs(stations[name] - uniform[name]).max() <= 1e-12 * scale, name
    assert np.ptp(uniform["out_of_plane_2"]) > 0.0


def test_a_linear_speed_gives_the_closed_form_reactions_of_its_drag(span_fmu, tmp_path):
    # Drag only: C_D constant, C_L = C_M = 0, no eccentricity, no reference-point offset, the
    # wind normal to the cable along +x (global Y), heavily damped to its static equilibrium.
    cd, ua, ub = 1.2, 8.0, 16.0
    table = write_table(tmp_path / "drag.csv", lambda a: cd, lambda a: 0.0)
    r = simulate_fmu(span_fmu, stop_time=60.0, output_interval=1.0, output=["F_A_Y", "F_B_Y"],
                     start_values={"coefficient_table": table, "L_e": 0.0, "R_delta": 0.0,
                                   "theta_ref": 0.0, "psi": 0.0, "phi": math.pi / 2,
                                   "zeta_in": 0.5, "zeta_out": 0.5, "zeta_twist": 0.5,
                                   "wind_stations": 3, "U_w_1": ua, "U_w_2": 0.5 * (ua + ub),
                                   "U_w_3": ub})
    # q(xi) = 1/2 rho D C_D (a + b xi)^2; F_A = L int (1 - xi) q, F_B = L int xi q.
    q0, a, b = 0.5 * RHO * D * cd, ua, ub - ua
    at_a = q0 * L * (a * a / 2 + a * b / 3 + b * b / 12)
    at_b = q0 * L * (a * a / 2 + 2 * a * b / 3 + b * b / 4)
    assert r["F_A_Y"][-1] == pytest.approx(at_a, rel=1e-6)
    assert r["F_B_Y"][-1] == pytest.approx(at_b, rel=1e-6)
    # Not the uniform wind's equal halves: the faster end carries more.
    assert r["F_B_Y"][-1] - r["F_A_Y"][-1] > 0.5 * at_a
