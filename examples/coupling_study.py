"""The coupling study of the tower-line example (issue 20, "coupling that holds at practical
steps"): the CableSpan between two SupportTowers of examples/tower_line, with the towers'
along-line frequency f_x at 3 Hz (the example uses 8 Hz because plain Jacobi gains energy at
3 Hz and 10 ms), in still air and vacuum (span U = 0 and air density 1e-12 kg/m3: at U = 0 the
quasi-steady loads still resist the cable's own motion, 4.85 J over the 4 s at 1.25 kg/m3),
without damping, run by the reference Jacobi master of examples/cosim.py (fmpy's FMU2Slave)
at communication steps 20 ... 0.625 ms:

* jacobi: inputs held over a step (the span's end displacements still move with their velocity
  inputs, its first-order hold);
* extrapolated: the master also passes the output derivatives (fmi2GetRealOutputDerivatives)
  as input derivatives (fmi2SetRealInputDerivatives), so every input moves linearly over the
  step;
* jacobi+accel, extrapolated+accel: the same, and the master also solves the end-acceleration
  loop at each communication point (`EndAccelerations`): the span's end forces depend on its end
  accelerations aX_A ... (the inertia of its quasi-static part), which the plain wiring leaves
  at 0; the towers' accelerations depend on those forces.

and as one model, LineSection.fmu with n_spans = 1 (the monolithic column: one solver, the
end-acceleration loop solved exactly at every evaluation).

Measured: the drift of the system's mechanical energy (span E_mech + both towers' E_mech about
their static equilibrium) over the run, and the error of the mid-span displacement in_plane_2
and the end force F_A_Z against the monolithic LineSection (rel_tol 1e-12) and against a
fine-step co-simulation (0.1 ms, extrapolated, the plain wiring's own limit), with the
convergence orders fitted over the three finest steps.

Usage: python examples/coupling_study.py <fmu-dir> <out-dir> [--stop S]
Writes <out-dir>/coupling_study.csv and <out-dir>/coupling_study.png and prints the table.
"""
from __future__ import annotations

import argparse
import csv
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cosim import EXAMPLES, Example  # noqa: E402

STEPS = [0.02, 0.01, 0.005, 0.0025, 0.00125, 0.000625]
REFERENCE_STEP = 1e-4
STOP = 4.0
# The grid every step's record shares (a multiple of every step and of the reference step).
COMMON = 0.02
TOWERS = {"tower_A": "A", "tower_B": "B"}
AXES = ("x", "y", "z")
ENERGY = [("span", "E_mech")] + [(t, "E_mech") for t in TOWERS]
COMPARED = [("span", "in_plane_2"), ("span", "F_A_Z")]
RECORD = ENERGY + COMPARED + [(t, a) for t in TOWERS for a in AXES]
# method: (extrapolate, solve the end accelerations)
METHODS = {"jacobi": (False, False), "extrapolated": (True, False),
           "jacobi+accel": (False, True), "extrapolated+accel": (True, True)}
# Still air in vacuum: CableSpan's air density must be > 0.
VACUUM = 1e-12
# LineSection's names of the example's components (docs/line-section.md, "Naming convention").
LINE = {"span": "span1", "tower_A": "support0", "tower_B": "support1"}
# The monolithic reference's inner tolerance (Dormand-Prince 5(4)) and communication step;
# `monolithic_convergence` shows it converged by halving both.
MONOLITHIC_TOL = 1e-12
MONOLITHIC_STEP = 0.01
# The monolithic column of the table: LineSection's default tolerance, and a tight one.
COLUMN_TOLS = [1e-6, 1e-9]


def overrides():
    """Tower f_x = 3 Hz; no damping anywhere, no wind (the wind's connections are left out and
    the span's U is 0), no air."""
    towers = {"f_x": 3.0, "zeta_x": 0.0, "zeta_y": 0.0, "zeta_z": 0.0}
    span = {"U": 0.0, "zeta_in": 0.0, "zeta_out": 0.0, "rho": VACUUM}
    return {"span": span, **{t: dict(towers) for t in TOWERS}}


def component_values(component):
    """The example's parameter values of one component with the study's overrides."""
    ex = Example(EXAMPLES / "tower_line")
    values = {name: value for name, _, value in ex.parameters(component)}
    values.update(overrides()[component])
    return values


def open_slave(path, values, instance):
    """An initialised FMU2Slave of the FMU at `path` with the start values `values` ({name:
    value}, set by the variables' types); returns (slave, {name: value reference})."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(path))
    vrs = {v.name: (v.valueReference, v.type) for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=instance)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for name, value in values.items():
        vr, kind = vrs[name]
        {"Real": fmu.setReal, "Integer": fmu.setInteger, "Enumeration": fmu.setInteger,
         "Boolean": fmu.setBoolean}[kind]([vr], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, {name: vr for name, (vr, _) in vrs.items()}


def close(fmu):
    fmu.terminate()
    fmu.freeInstance()


def static_end_forces(fmu_dir):
    """{tower: (F_x, F_y, F_z)}: the span's end forces in its reference configuration (ends at
    rest at 0, no motion), read from the CableSpan FMU alone."""
    ex = Example(EXAMPLES / "tower_line")
    values = component_values("span")
    values.update({"q_in1_0": 0.0})
    fmu, vr = open_slave(pathlib.Path(fmu_dir) / ex.components["span"][0], values, "span")
    forces = {t: fmu.getReal([vr[f"F_{end}_{a.upper()}"] for a in AXES])
              for t, end in TOWERS.items()}
    close(fmu)
    return forces


def system_energy(record, static_forces):
    """Span E_mech plus each tower's E_mech about its static equilibrium under the span's static
    end forces F_s, E_t - F_s . u (+ a constant): the span's energy is measured from its
    reference configuration, where the static reactions F_s act on the towers; their work on
    the towers' motion is stored in neither E_mech."""
    e = record["span.E_mech"].copy()
    for t, forces in static_forces.items():
        e += record[f"{t}.E_mech"]
        for a, f in zip(AXES, forces):
            e -= f * record[f"{t}.{a}"]
    return e


def energy_drift(record, static_forces):
    """The drift of the system's mechanical energy over the run, E(T) - E(t_1) [J] (t_1: the
    first communication point after the start); the monolithic column's from its record too."""
    e = system_energy(record, static_forces)
    return float(e[-1] - e[0])


def monolithic_parameters():
    """LineSection's start values for the study's case: one span, the example's span and tower
    parameters under their LineSection names, the same overrides, its wind field still
    (U_mean = 0, no turbulence), and started like the co-simulation: from the span's reference
    configuration (start_at_rest = false) plus the span's q_in1_0 and the towers' x0, z0."""
    values = {"n_spans": 1, "start_at_rest": False, "wind.U_mean": 0.0,
              "wind.turbulence_intensity": 0.0}
    for component, prefix in LINE.items():
        for name, value in component_values(component).items():
            if name != "U":  # the span's wind input: the field's U_mean
                values[f"{prefix}.{name}"] = value
    return values


def run_monolithic(fmu_dir, step, stop, rel_tol):
    """The record of LineSection.fmu (fmpy's FMU2Slave, communication step `step`) under the
    study's names: span.*, tower_A.* and tower_B.* (x, y, z and E_mech, SupportTower's
    sum of M (v^2 + (2 pi f)^2 u^2) / 2 from the tower tops' motion), and line.E_total."""
    values = monolithic_parameters()
    values["rel_tol"] = rel_tol
    fmu, vrs = open_slave(pathlib.Path(fmu_dir) / "LineSection.fmu", values, "line")
    names = ["E_total", "span1.E_mech"] + [f"span1.{v}" for _, v in COMPARED] + [
        f"{LINE[t]}.{q}" for t in TOWERS for q in ("x", "y", "z", "vx", "vy", "vz")]
    refs = [vrs[n] for n in names]
    rows = []
    for k in range(int(round(stop / step))):
        fmu.doStep(k * step, step)
        rows.append([(k + 1) * step] + fmu.getReal(refs))
    close(fmu)
    a = np.array(rows)
    got = {n: a[:, j + 1] for j, n in enumerate(names)}
    record = {"time": a[:, 0], "line.E_total": got["E_total"], "span.E_mech": got["span1.E_mech"]}
    record.update({f"span.{v}": got[f"span1.{v}"] for _, v in COMPARED})
    for t in TOWERS:
        p = component_values(t)
        e = 0.0
        for a_ in AXES:
            u, v = got[f"{LINE[t]}.{a_}"], got[f"{LINE[t]}.v{a_}"]
            record[f"{t}.{a_}"] = u
            e = e + 0.5 * p["M"] * (v**2 + (2 * np.pi * p[f"f_{a_}"] * u) ** 2)
        record[f"{t}.E_mech"] = e
    return record


class EndAccelerations:
    """The master's solution of the end-acceleration loop at each communication point, as
    `run_reference(after_exchange=...)`. The span's end forces are affine in its end
    accelerations a (inputs aX_A ... aZ_B), F = F0 + G a, and each tower's acceleration
    (der(vx) ...) is affine in its force, a = a(F_k) + D (F - F_k) at its present force F_k:
    G and D are probed column by column (exact: both are affine), then (1 - D G) a =
    a(F_k) + D (F0 - F_k) is solved (the loop docs/line-section.md solves at every evaluation),
    a set on the span and F = F0 + G a on the towers, held over the step. With `extrapolate`
    the accelerations also move over the step, at the slope of the last two solutions, and the
    towers get the span's end-force derivatives at that slope and the span its end velocities'
    derivatives a."""

    ACCELERATIONS = ["aX_A", "aY_A", "aZ_A", "aX_B", "aY_B", "aZ_B"]
    FORCES = ["F_A_X", "F_A_Y", "F_A_Z", "F_B_X", "F_B_Y", "F_B_Z"]
    VELOCITIES = ["vX_A", "vY_A", "vZ_A", "vX_B", "vY_B", "vZ_B"]

    def __init__(self, step, extrapolate):
        self.step, self.extrapolate, self.last = step, extrapolate, None

    def __call__(self, fmus, vr_of):
        span = fmus["span"]
        acc = [vr_of("span", n) for n in self.ACCELERATIONS]
        forces = [vr_of("span", n) for n in self.FORCES]
        span.setReal(acc, [0.0] * 6)
        f0 = np.array(span.getReal(forces))
        g = np.zeros((6, 6))
        for c in range(6):
            span.setReal([acc[c]], [1.0])
            g[:, c] = np.array(span.getReal(forces)) - f0
            span.setReal([acc[c]], [0.0])
        d, a_k, f_k = np.zeros((6, 6)), np.zeros(6), np.zeros(6)
        for e, t in enumerate(TOWERS):
            tower = fmus[t]
            f_in = [vr_of(t, f"F_{a}") for a in AXES]
            rates = [vr_of(t, f"der(v{a})") for a in AXES]
            rows = slice(3 * e, 3 * e + 3)
            f_k[rows] = tower.getReal(f_in)
            a_k[rows] = tower.getReal(rates)
            for i in range(3):
                tower.setReal([f_in[i]], [f_k[3 * e + i] + 1.0])
                d[rows, 3 * e + i] = np.array(tower.getReal(rates)) - a_k[rows]
                tower.setReal([f_in[i]], [f_k[3 * e + i]])
        a = np.linalg.solve(np.eye(6) - d @ g, a_k + d @ (f0 - f_k))
        span.setReal(acc, list(a))
        f = span.getReal(forces)
        for e, t in enumerate(TOWERS):
            fmus[t].setReal([vr_of(t, f"F_{x}") for x in AXES], f[3 * e:3 * e + 3])
        if self.extrapolate:
            slope = np.zeros(6) if self.last is None else (a - self.last) / self.step
            span.setRealInputDerivatives(acc, [1] * 6, list(slope))
            span.setRealInputDerivatives([vr_of("span", n) for n in self.VELOCITIES], [1] * 6,
                                         list(a))
            df = span.getRealOutputDerivatives(forces, [1] * 6)
            for e, t in enumerate(TOWERS):
                fmus[t].setRealInputDerivatives([vr_of(t, f"F_{x}") for x in AXES], [1] * 3,
                                                df[3 * e:3 * e + 3])
        self.last = a


def on_common_grid(record):
    """The record at the times that are multiples of COMMON."""
    t = record["time"]
    k = np.round(t / COMMON)
    keep = np.isclose(t, k * COMMON, rtol=0, atol=1e-9) & (k > 0)
    return {name: values[keep] for name, values in record.items()}


def max_error(record, reference, name):
    a, b = on_common_grid(record), on_common_grid(reference)
    n = min(len(a["time"]), len(b["time"]))
    assert np.allclose(a["time"][:n], b["time"][:n])
    return float(np.max(np.abs(a[name][:n] - b[name][:n])))


def fitted_order(steps, errors):
    """The slope of log(error) over log(step), least squares."""
    return float(np.polyfit(np.log(steps), np.log(errors), 1)[0])


def run(fmu_dir, step, method, stop):
    extrapolate, accelerations = METHODS[method]
    ex = Example(EXAMPLES / "tower_line")
    hook = EndAccelerations(step, extrapolate) if accelerations else None
    return ex.run_reference(fmu_dir, stop=stop, step=step, extrapolate=extrapolate,
                            without=[("wind", "span")], overrides=overrides(), record=RECORD,
                            after_exchange=hook)


def compared_names():
    return [f"{c}.{v}" for c, v in COMPARED]


def monolithic_convergence(fmu_dir, stop, reference):
    """How far the monolithic reference moves when its step and its tolerance are halved
    (every 20 ms, each compared output), and the energy check: the largest deviation of the
    study's system energy from LineSection's own E_total less their initial difference."""
    halved = run_monolithic(fmu_dir, MONOLITHIC_STEP / 2, stop, MONOLITHIC_TOL / 2)
    moved = {n: max_error(halved, reference, n) for n in compared_names()}
    forces = static_end_forces(fmu_dir)
    gap = system_energy(reference, forces) - reference["line.E_total"]
    return moved, float(np.max(np.abs(gap - gap[0])))


def study(fmu_dir, stop=STOP, steps=STEPS, reference_step=REFERENCE_STEP, methods=METHODS):
    """{method: [row per step]} with the drift, the errors against the monolithic and the
    fine co-simulation references, the fitted orders, and the monolithic column."""
    forces = static_end_forces(fmu_dir)
    reference = run(fmu_dir, reference_step, "extrapolated", stop)
    reference_drift = energy_drift(reference, forces)
    mono = run_monolithic(fmu_dir, MONOLITHIC_STEP, stop, MONOLITHIC_TOL)
    moved, energy_check = monolithic_convergence(fmu_dir, stop, mono)
    column = {tol: energy_drift(run_monolithic(fmu_dir, 0.01, stop, tol), forces)
              for tol in COLUMN_TOLS}
    rows, orders = [], {}
    for method in methods:
        errors = {(n, against): [] for n in compared_names() for against in ("mono", "cosim")}
        for h in steps:
            rec = run(fmu_dir, h, method, stop)
            drift = energy_drift(rec, forces)
            row = {"method": method, "step": h, "energy_drift": drift,
                   "drift_vs_reference": drift - reference_drift}
            for (name, against), values in errors.items():
                e = max_error(rec, mono if against == "mono" else reference, name)
                values.append(e)
                row[f"error_{name}" + ("" if against == "mono" else "_vs_cosim")] = e
            rows.append(row)
        # The asymptotic order: fitted over the three finest steps (at the coarsest ones
        # plain Jacobi is not in its asymptotic range: at 20 ms it is unstable).
        orders[method] = {key: fitted_order(steps[-3:], e[-3:]) for key, e in errors.items()}
    return {"rows": rows, "orders": orders, "reference_drift": reference_drift,
            "reference_energy": float(system_energy(reference, forces)[0]), "stop": stop,
            "monolithic": {"drift": column, "moved_by_halving": moved,
                           "energy_check": energy_check,
                           "drift_tight": energy_drift(mono, forces),
                           "energy_range": float(np.ptp(mono["span.E_mech"]))},
            "limit": {n: max_error(reference, mono, n) for n in compared_names()}}


def write(result, out):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = result["rows"]
    with open(out / "coupling_study.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.6))
    names = compared_names()
    methods = list(dict.fromkeys(r["method"] for r in rows))
    for m, method in enumerate(methods):
        colour = f"C{m}"
        sel = [r for r in rows if r["method"] == method]
        h = np.array([r["step"] for r in sel]) * 1e3
        axes[0].loglog(h, [abs(r["energy_drift"]) for r in sel], "o-", color=colour,
                       label=method)
        for ax, name in zip(axes[1:], names):
            order = result["orders"][method][(name, "mono")]
            ax.loglog(h, [r[f"error_{name}"] for r in sel], "o-", color=colour,
                      label=f"{method} (order {order:.2f})")
            if not METHODS[method][1]:
                ax.loglog(h, [r[f"error_{name}_vs_cosim"] for r in sel], ":", color=colour,
                          label=f"{method} vs 0.1 ms co-simulation")
    for tol, drift in result["monolithic"]["drift"].items():
        axes[0].axhline(abs(drift), ls="--", color="k" if tol == COLUMN_TOLS[0] else "grey",
                        label=f"monolithic, 10 ms, rel_tol {tol:g}")
    for ax, name in zip(axes[1:], names):
        ax.axhline(result["limit"][name], ls="--", color="grey",
                   label="0.1 ms co-simulation vs monolithic")
    axes[0].set_ylabel(f"|energy drift| over {result['stop']:g} s [J]")
    ticks = sorted({r["step"] * 1e3 for r in rows})
    for ax, name in zip(axes[1:], names):
        ax.set_ylabel(f"max |{name} - monolithic|")
    for ax in axes:
        ax.set_xlabel("communication step [ms]")
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
        ax.minorticks_off()
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6.5)
    fig.suptitle("Tower-line coupling at tower f_x = 3 Hz, no wind, no air, no damping: Jacobi, "
                 "input extrapolation, the end-acceleration loop, and the monolithic LineSection")
    fig.tight_layout()
    fig.savefig(out / "coupling_study.png", dpi=110)
    plt.close(fig)


def print_table(result):
    mono = result["monolithic"]
    print(f"monolithic LineSection (n_spans = 1), 10 ms: energy drift "
          + ", ".join(f"{d:.3g} J at rel_tol {t:g}" for t, d in mono["drift"].items())
          + f"; reference (rel_tol {MONOLITHIC_TOL:g}) {mono['drift_tight']:.3g} J; span E_mech "
          f"range {mono['energy_range']:.4g} J")
    print("monolithic reference moved by halving its step and tolerance: "
          + ", ".join(f"{n} {e:.2e}" for n, e in mono["moved_by_halving"].items())
          + f"; system energy vs its E_total: {mono['energy_check']:.2e} J")
    print(f"co-simulation reference (0.1 ms, extrapolated): energy "
          f"{result['reference_energy']:.6g} J, drift {result['reference_drift']:.3g} J over "
          f"{result['stop']:g} s; against the monolithic: "
          + ", ".join(f"{n} {e:.3e}" for n, e in result["limit"].items()))
    print("method              step [ms]  energy drift [J]  err in_plane_2 [m]  err F_A_Z [N]"
          "  (vs monolithic)  err in_plane_2  err F_A_Z  (vs 0.1 ms co-simulation)")
    for r in result["rows"]:
        print(f"{r['method']:19s} {r['step'] * 1e3:9.4g}  {r['energy_drift']:16.4g}  "
              f"{r['error_span.in_plane_2']:17.3e}  {r['error_span.F_A_Z']:13.3e}  "
              f"{'':15s}  {r['error_span.in_plane_2_vs_cosim']:14.3e}  "
              f"{r['error_span.F_A_Z_vs_cosim']:9.3e}")
    for method, orders in result["orders"].items():
        print(f"order {method}: " + ", ".join(
            f"{n} {o:.2f} (vs {'monolithic' if a == 'mono' else 'co-simulation'})"
            for (n, a), o in orders.items()))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("fmu_dir")
    p.add_argument("out_dir")
    p.add_argument("--stop", type=float, default=STOP)
    args = p.parse_args(argv)
    result = study(args.fmu_dir, stop=args.stop)
    write(result, args.out_dir)
    print_table(result)
    print(f"wrote {args.out_dir}/coupling_study.csv and {args.out_dir}/coupling_study.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
