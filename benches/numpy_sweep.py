#!/usr/bin/env python3
"""NumPy counterpart of benches/stability_sweep.rs (seed Eqs. 14-24 sweep).

Reads the N physical 6x6 state matrices exported by the Rust benchmark (``--export FILE``),
times ``numpy.linalg.eigvals`` over the whole stack plus the least modal damping ratio
min(-Re(lambda)/|lambda|) per matrix, i.e. the same eigenproblems and reduction as the Rust
kernel (the Rust time also includes building the matrices), and checks that both give the same
least damping ratios.

Usage: numpy_sweep.py FILE [--reps N]
"""
import sys
import time

import numpy as np


def least_damping(mats):
    lam = np.linalg.eigvals(mats)
    mod = np.abs(lam)
    zeta = np.where(mod > 0.0, -lam.real / np.where(mod > 0.0, mod, 1.0), 0.0)
    return zeta.min(axis=1)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    path = sys.argv[1]
    reps = 3
    if "--reps" in sys.argv:
        reps = max(1, int(sys.argv[sys.argv.index("--reps") + 1]))
    mats = np.fromfile(path, dtype="<f8").reshape(-1, 6, 6)
    rust = np.fromfile(path + ".zeta", dtype="<f8")
    n = mats.shape[0]
    times = []
    zeta = None
    for _ in range(reps):
        t0 = time.perf_counter()
        zeta = least_damping(mats)
        times.append(time.perf_counter() - t0)
    times.sort()
    diff = np.max(np.abs(zeta - rust))
    agree = np.count_nonzero((zeta < 0.0) == (rust < 0.0))
    print(f"numpy {np.__version__}: min {times[0]:.4f} s, median {times[len(times) // 2]:.4f} s "
          f"over {reps} runs for {n} matrices; max |zeta_numpy - zeta_rust| = {diff:.2e}; "
          f"stability verdict agrees at {agree}/{n} points")
    print(f"NUMPY_SWEEP_SECONDS={times[0]:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
