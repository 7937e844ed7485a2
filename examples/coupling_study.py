"""The coupling study of the tower-line example (issue 20, "coupling that holds at practical
steps"): the CableSpan between two SupportTowers of examples/tower_line, with the towers'
along-line frequency f_x at 3 Hz (the example uses 8 Hz because plain Jacobi gains energy at
3 Hz and 10 ms), in still air and without damping, run by the reference Jacobi master of
examples/cosim.py (fmpy's FMU2Slave) at communication steps 20, 10, 5, 2.5 and 1.25 ms,

* plain: inputs held over a step (the span's end displacements still move with their velocity
  inputs, its first-order hold);
* extrapolated: the master also passes the output derivatives (fmi2GetRealOutputDerivatives)
  as input derivatives (fmi2SetRealInputDerivatives), so every input moves linearly over the
  step.

Measured: the drift of the system's mechanical energy (span E_mech + both towers' E_mech) over
the run, and the error of the mid-span displacement in_plane_2 and the end force F_A_Z against a
fine-step reference (0.1 ms, extrapolated), with the convergence order fitted over the three
finest steps.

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

STEPS = [0.02, 0.01, 0.005, 0.0025, 0.00125]
REFERENCE_STEP = 1e-4
STOP = 4.0
# The grid every step's record shares (a multiple of every step and of the reference step).
COMMON = 0.02
TOWERS = {"tower_A": "A", "tower_B": "B"}
AXES = ("x", "y", "z")
ENERGY = [("span", "E_mech")] + [(t, "E_mech") for t in TOWERS]
COMPARED = [("span", "in_plane_2"), ("span", "F_A_Z")]
RECORD = ENERGY + COMPARED + [(t, a) for t in TOWERS for a in AXES]
METHODS = {"jacobi": False, "extrapolated": True}


def overrides():
    """Tower f_x = 3 Hz; no damping anywhere, no wind (the wind's connections are left out and
    the span's U is 0)."""
    towers = {"f_x": 3.0, "zeta_x": 0.0, "zeta_y": 0.0, "zeta_z": 0.0}
    span = {"U": 0.0, "zeta_in": 0.0, "zeta_out": 0.0}
    return {"span": span, **{t: dict(towers) for t in TOWERS}}


def static_end_forces(fmu_dir):
    """{tower: (F_x, F_y, F_z)}: the span's end forces in its reference configuration (ends at
    rest at 0, no motion), read from the CableSpan FMU alone."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    ex = Example(EXAMPLES / "tower_line")
    path = str(pathlib.Path(fmu_dir) / ex.components["span"][0])
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="span")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    values = {name: value for name, _, value in ex.parameters("span")}
    values.update(overrides()["span"])
    values.update({"q_in1_0": 0.0})
    for name, value in values.items():
        (fmu.setInteger if isinstance(value, int) else fmu.setReal)([vr[name]], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    forces = {t: fmu.getReal([vr[f"F_{end}_{a.upper()}"] for a in AXES])
              for t, end in TOWERS.items()}
    fmu.terminate()
    fmu.freeInstance()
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
    first communication point after the start). The monolithic LineSection column will be
    computed with this same function from its record."""
    e = system_energy(record, static_forces)
    return float(e[-1] - e[0])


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


def run(fmu_dir, step, extrapolate, stop):
    ex = Example(EXAMPLES / "tower_line")
    return ex.run_reference(fmu_dir, stop=stop, step=step, extrapolate=extrapolate,
                            without=[("wind", "span")], overrides=overrides(), record=RECORD)


def study(fmu_dir, stop=STOP, steps=STEPS, reference_step=REFERENCE_STEP):
    """{method: [row per step]} with the drift, the errors, and the fitted orders."""
    forces = static_end_forces(fmu_dir)
    reference = run(fmu_dir, reference_step, True, stop)
    reference_drift = energy_drift(reference, forces)
    rows, orders = [], {}
    for method, extrapolate in METHODS.items():
        errors = {name: [] for name in (f"{c}.{v}" for c, v in COMPARED)}
        for h in steps:
            rec = run(fmu_dir, h, extrapolate, stop)
            drift = energy_drift(rec, forces)
            row = {"method": method, "step": h, "energy_drift": drift,
                   "drift_vs_reference": drift - reference_drift}
            for name in errors:
                e = max_error(rec, reference, name)
                errors[name].append(e)
                row[f"error_{name}"] = e
            rows.append(row)
        # The asymptotic order: fitted over the three finest steps (at the coarsest ones
        # plain Jacobi is not in its asymptotic range: at 20 ms it is unstable).
        orders[method] = {name: fitted_order(steps[-3:], e[-3:]) for name, e in errors.items()}
    return {"rows": rows, "orders": orders, "reference_drift": reference_drift,
            "reference_energy": float(system_energy(reference, forces)[0]), "stop": stop}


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

    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    names = [k for k in rows[0] if k.startswith("error_")]
    for method in METHODS:
        sel = [r for r in rows if r["method"] == method]
        h = np.array([r["step"] for r in sel]) * 1e3
        axes[0].loglog(h, [abs(r["drift_vs_reference"]) for r in sel], "o-", label=method)
        for ax, name in zip(axes[1:], names):
            order = result["orders"][method][name[len("error_"):]]
            ax.loglog(h, [r[name] for r in sel], "o-", label=f"{method} (order {order:.2f})")
    axes[0].set_ylabel(f"|energy drift - reference's| over {result['stop']:g} s [J]")
    ticks = sorted({r["step"] * 1e3 for r in rows})
    for ax, name in zip(axes[1:], names):
        ax.set_ylabel(f"max |{name[len('error_'):]} - reference|")
    for ax in axes:
        ax.set_xlabel("communication step [ms]")
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
        ax.minorticks_off()
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Tower-line coupling at tower f_x = 3 Hz, still air, no damping: "
                 "Jacobi vs input extrapolation")
    fig.tight_layout()
    fig.savefig(out / "coupling_study.png", dpi=110)
    plt.close(fig)


def print_table(result):
    print(f"reference (0.1 ms, extrapolated): energy {result['reference_energy']:.6g} J, "
          f"drift {result['reference_drift']:.3g} J over {result['stop']:g} s")
    print("method        step [ms]  energy drift [J]  vs reference [J]  max err in_plane_2 [m]  "
          "max err F_A_Z [N]")
    for r in result["rows"]:
        print(f"{r['method']:13s} {r['step'] * 1e3:9.2f}  {r['energy_drift']:16.4g}  "
              f"{r['drift_vs_reference']:16.4g}  "
              f"{r['error_span.in_plane_2']:15.3e}  {r['error_span.F_A_Z']:17.3e}")
    for method, orders in result["orders"].items():
        print(f"order {method}: " + ", ".join(f"{n} {o:.2f}" for n, o in orders.items()))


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
