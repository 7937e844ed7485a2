"""TetheredRotorcraft FMU (seed 001, Eq. 24) with fmpy, against an independent NumPy model of
hover on a vertical tether: the x- and moment equations written directly from the seed's
Eqs. (4)-(8), (12)-(14) and the rotor derivatives after its Eq. (30) (not the FMU's Eq. 24
matrices), solved by modal superposition, and the roots of the closed-form quartic Eq. (30)."""
import math

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import Recorder, assert_rollback_replays, slave, step_and_read

G = 9.80665
DEFAULTS = dict(a=5.2, B=2.853, b=1.0, c=0.124, k2=0.473, l_r=0.06, h_r=0.1, h_p=0.05, l_c=1.0,
                m=30.0, R=1.803, delta=0.012, Omega=62.83, rotors=2.0, Gamma=1.2, rho=1.225)


def hover_model(**over):
    """Dimensional M, C, K, F (rows: x-equation, moment equation) and the constants."""
    p = dict(DEFAULTS, **over)
    a, R, Om, rho = p["a"], p["R"], p["Omega"], p["rho"]
    s = p["b"] * p["c"] / (math.pi * R)
    area = p["rotors"] * math.pi * R * R
    mh = p["m"] / (rho * s * area * R)
    gh = G / (Om * Om * R)
    lock = rho * a * p["c"] * R ** 4 / p["B"]
    t = p["Gamma"] * mh * gh
    f = t - mh * gh
    lam = math.sqrt(s * t / 2)
    th0 = 1.5 * (4 * t / a + lam)
    zw = -2 * a * lam / (16 * lam + a * s)
    xq = (2 * a * lam - 16 * t) / lock
    xu = -a / 2 * (p["delta"] / (2 * a) + 8 / 9 * th0 ** 2 - 2 * th0 * lam + lam ** 2)
    zt0 = 8 * a * lam / (3 * (16 * lam + a * s))
    lp = p["l_r"] * p["Gamma"] / (p["Gamma"] - 1)
    hp, hr, lc, lr, kk = p["h_p"], p["h_r"], p["l_c"], p["l_r"], p["k2"] + lp * lp
    pz = (lp - lr) ** 2 * zw
    # In tau = t Omega / m_hat: m x'' + c x' + k x = f u on x = (theta, alpha_c), u = (theta0, zeta).
    m = np.array([[hp, lc], [kk, 0.0]])
    c = np.array([[xu * (hr - hp) + xq, -xu * lc],
                  [-(pz + hr * (hr - hp) * xu + hr * xq), hr * lc * xu]])
    k = mh * np.array([[t, f], [-f * hp, -f * hp]])
    fu = mh * np.array([[0.0, 0.0], [(lr - lp) * zt0, 0.0]])
    tu = mh / Om
    consts = dict(p, s=s, area=area, mh=mh, gh=gh, t=t, f=f, zw=zw, xq=xq, xu=xu, zt0=zt0, lp=lp,
                  kk=kk, pz=pz, tu=tu, force=rho * s * area * (Om * R) ** 2)
    return m * tu * tu, c * tu, k, fu, consts


def eq30_roots(k):
    """Roots [1/s] of the seed's closed-form hover quartic, Eq. (30)."""
    mh, f, lc, hp, hr = k["mh"], k["f"], k["l_c"], k["h_p"], k["h_r"]
    xu, xq, pz, kk, mg = k["xu"], k["xq"], k["pz"], k["kk"], k["mh"] * k["gh"]
    dh = hr - hp
    sigma = (kk + hr * hr) * xu + pz + hr * xq
    q = [lc * kk, -lc * sigma, mh * f * (kk + hp * hp - hp * lc) + lc * pz * xu,
         -mh * (f * ((dh * dh + lc * dh) * xu + pz + dh * xq) + mg * hr * lc * xu),
         mh * mh * f * hp * mg]
    return np.roots(q) / k["tu"]


def state_space(**over):
    m, c, k, fu, consts = hover_model(**over)
    mi = np.linalg.inv(m)
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-mi @ k, -mi @ c]])
    b = np.vstack([np.zeros((2, 2)), mi @ fu])
    return a, b, consts


def modal_response(a, b, z0, u, times):
    """z(t) = z_p + V exp(L t) V^-1 (z0 - z_p), z_p = -A^-1 B u (modal superposition)."""
    lam, v = np.linalg.eig(a)
    zp = -np.linalg.solve(a, b @ u)
    coef = np.linalg.solve(v, z0 - zp)
    return np.array([(zp + v @ (np.exp(lam * t) * coef)).real for t in times])


def test_validate_fmu_reports_no_problems(rotorcraft_fmu_path):
    assert validate_fmu(rotorcraft_fmu_path) == []


def test_model_description_declares_inputs_outputs_and_feedthrough(rotorcraft_fmu_path):
    md = read_model_description(rotorcraft_fmu_path)
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    by_name = {v.name: v for v in md.modelVariables}
    assert [n for n, v in by_name.items() if v.causality == "input"] == ["delta_theta0", "delta_zeta"]
    deps = {u.variable.name: sorted(d.name for d in u.dependencies) for u in md.outputs}
    # With directional derivatives the dependencies include the states (FMI 2.0 §2.2.8).
    assert deps["delta_F_c"] == sorted(["delta_theta0", "delta_zeta", "theta", "alpha_c",
                                        "omega_theta", "omega_alpha"])
    assert deps["theta"] == ["theta"] and deps["delta_x"] == ["alpha_c", "theta"]
    for name, value in DEFAULTS.items():
        assert float(by_name[name].start) == value, name


@pytest.mark.parametrize("gamma", [1.2, 2.0])
def test_collective_step_response_equals_the_modal_solution(rotorcraft_fmu_path, gamma):
    a, b, k = state_space(Gamma=gamma)
    u = np.array([0.005, 0.0])
    z0 = np.array([0.001, 0.0, 0.0, 0.0])
    r = simulate_fmu(rotorcraft_fmu_path, stop_time=10.0, output_interval=0.05,
                     start_values={"Gamma": gamma, "delta_theta0": u[0], "theta_start": z0[0]},
                     output=["theta", "alpha_c", "omega_theta", "omega_alpha", "delta_F_c",
                             "delta_x", "delta_z", "growth_rate"])
    exact = modal_response(a, b, z0, u, r["time"])
    for i, name in enumerate(["theta", "alpha_c", "omega_theta", "omega_alpha"]):
        scale = np.max(np.abs(exact[:, i]))
        err = np.max(np.abs(r[name] - exact[:, i]))
        assert err < 1e-6 * scale, (name, err, scale)
    # Cable force from the vertical balance m z'' = -dF_c + Z_w w_r + Z_theta0 dtheta0 with
    # z = -l_p R theta (Eq. 8) and w_r = z' + l_r R theta' (Eq. 13).
    theta_dd = (exact @ a.T + b @ u)[:, 2]
    R, Om, force = k["R"], k["Omega"], k["force"]
    f_c = (k["zw"] * force / (Om * R) * (k["l_r"] - k["lp"]) * R * exact[:, 2]
           + k["zt0"] * force * u[0] + k["m"] * k["lp"] * R * theta_dd)
    assert np.max(np.abs(r["delta_F_c"] - f_c)) < 1e-6 * np.max(np.abs(f_c))
    # Eqs. (7)-(8) at alpha_ce = 90 deg, theta_e = 0.
    dx = R * (-k["l_c"] * exact[:, 1] - k["h_p"] * exact[:, 0])
    dz = -k["lp"] * R * exact[:, 0]
    assert np.max(np.abs(r["delta_x"] - dx)) < 1e-6 * np.max(np.abs(dx))
    assert np.max(np.abs(r["delta_z"] - dz)) < 1e-6 * np.max(np.abs(dz))
    # Growth rate = largest real part of the eigenvalues = of the Eq. (30) roots.
    lam = np.linalg.eigvals(a)
    roots = eq30_roots(k)
    assert r["growth_rate"][-1] == pytest.approx(max(lam.real), rel=1e-9)
    assert np.sort_complex(lam) == pytest.approx(np.sort_complex(roots), rel=1e-8)
    assert (r["growth_rate"][-1] > 0) == (gamma < 1.5)  # Fig. 5: stable only above Gamma ~1.53


def test_free_response_grows_at_the_critical_eigenvalue(rotorcraft_fmu_path):
    # Long cable attached below G (l_c = 100, h_p = -0.3): the static divergence (one real root,
    # Fig. 6) dominates after the transient; the oscillatory pair decays.
    a, b, k = state_space(l_c=100.0, h_p=-0.3)
    lam = np.linalg.eigvals(a)
    crit = lam[np.argmax(lam.real)]
    r = simulate_fmu(rotorcraft_fmu_path, stop_time=60.0, output_interval=0.1,
                     start_values={"l_c": 100.0, "h_p": -0.3, "theta_start": 1e-4}, output=["alpha_c"])
    y = np.abs(r["alpha_c"])
    i1, i2 = np.searchsorted(r["time"], [40.0, 60.0])
    i2 -= 1
    rate = math.log(y[i2] / y[i1]) / (r["time"][i2] - r["time"][i1])
    assert rate == pytest.approx(crit.real, rel=1e-3), (rate, lam)


@pytest.fixture(scope="module")
def unzipped(rotorcraft_fmu_path, tmp_path_factory):
    return extract(rotorcraft_fmu_path, str(tmp_path_factory.mktemp("rotorcraft")))


def test_fmu_state_rollback_and_serialization(rotorcraft_fmu_path, unzipped):
    fmu, vr = slave(rotorcraft_fmu_path, unzipped, instance_name="rotorcraft")
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([vr["theta_start"], vr["delta_theta0"]], [0.001, 0.002])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    t, h = 0.0, 0.1
    for _ in range(10):
        fmu.doStep(t, h)
        t += h
    outs = [vr[n] for n in ["theta", "alpha_c", "delta_F_c", "delta_x"]]

    def vary_input(i):
        fmu.setReal([vr["delta_theta0"]], [0.002 * (1 + i % 3)])

    assert_rollback_replays(fmu, lambda: step_and_read(fmu, t, h, 20, outs, vary_input))
    fmu.terminate()
    fmu.freeInstance()


def test_bad_values_are_errors_naming_the_variable_and_keep_the_state(rotorcraft_fmu_path, unzipped):
    rec = Recorder()
    fmu, vr = slave(rotorcraft_fmu_path, unzipped, rec, instance_name="rotorcraft")
    fmu.setupExperiment(startTime=0.0)
    with pytest.raises(FMICallException):
        fmu.setReal([vr["Gamma"]], [0.9])
    assert any(m.startswith("fmi2SetReal: Gamma = 0.9 is invalid") for _, _, m in rec.messages), rec.messages
    assert fmu.getReal([vr["Gamma"]]) == [1.2]
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([vr["theta_start"]], [0.001])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.1)
    before = fmu.getReal([vr["theta"], vr["delta_theta0"]])
    with pytest.raises(FMICallException):
        fmu.setReal([vr["delta_theta0"]], [float("nan")])
    assert any("delta_theta0 = NaN" in m for _, _, m in rec.messages), rec.messages
    assert fmu.getReal([vr["theta"], vr["delta_theta0"]]) == before
    fmu.reset()
    # A cable reaching above the standard atmosphere's 32 km fails at initialisation.
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([vr["l_c"]], [20000.0])
    fmu.setBoolean([vr["standard_atmosphere"]], [True])
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.exitInitializationMode()
    assert any("l_c = 20000" in m and "standard atmosphere" in m for _, _, m in rec.messages), rec.messages
    fmu.freeInstance()
