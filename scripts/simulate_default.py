"""Simulates the section FMU with fmpy: the default experiment (FMU start values: 10 m/s normal to
the cable at psi = 0, section released from rest) and a galloping case (U = 15 m/s, psi = 42 deg: the mean angle of attack
psi - theta lies in the Den Hartog-unstable range of the bundled illustrative table; y0 = 1 cm). Writes CSV files and a
plot. Usage: python scripts/simulate_default.py <IcedSection.fmu> <out-dir>
"""
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.util import write_csv  # noqa: E402

OUTPUTS = ["x", "y", "theta", "vx", "vy", "omega", "F_x", "F_y", "M_theta", "alpha", "U_rel", "Re", "E_mech"]
CASES = {
    "default": {},
    "galloping": {"U": 15.0, "psi": math.radians(42.0), "y0": 0.01},
}


def main(fmu: str, out_dir: str) -> int:
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    md = read_model_description(fmu)
    exp = md.defaultExperiment
    results = {}
    for name, start_values in CASES.items():
        r = simulate_fmu(fmu, start_values=start_values, output=OUTPUTS,
                         output_interval=float(exp.stepSize), stop_time=float(exp.stopTime))
        path = out / f"{name}.csv"
        write_csv(str(path), r)
        results[name] = r
        amp = 0.5 * (r["y"][len(r) // 2:].max() - r["y"][len(r) // 2:].min())
        print(f"{name}: {len(r)} samples to t = {r['time'][-1]:g} s -> {path}; "
              f"final x = {r['x'][-1]:.5f} m, y half-amplitude (2nd half) = {amp:.4f} m, "
              f"theta = {math.degrees(r['theta'][-1]):.3f} deg")

    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for name, r in results.items():
        t = r["time"]
        axes[0, 0].plot(t, r["x"], label=name)
        axes[0, 1].plot(t, r["y"], label=name)
        axes[1, 0].plot(t, np.degrees(r["theta"]), label=name)
        axes[1, 1].plot(r["x"], r["y"], lw=0.6, label=name)
    for ax, (xl, yl) in zip(axes.flat, [("t [s]", "x [m]"), ("t [s]", "y [m]"),
                                          ("t [s]", "theta [deg]"), ("x [m]", "y [m]")]):
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[1, 1].set_aspect("equal", adjustable="datalim")
    fig.suptitle("IcedSection FMU (fmpy): default case and galloping at U = 15 m/s, psi = 42 deg")
    fig.tight_layout()
    png = out / "default.png"
    fig.savefig(png, dpi=110)
    print(f"plot -> {png}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print("usage: simulate_default.py <IcedSection.fmu> <out-dir>", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
