#!/usr/bin/env bash
# Times the 0.1-degree full-turn x 30-speed seed-criterion sweep (108 000 eigenproblems) in Rust
# (release, rayon) and with NumPy on the same state matrices, and prints both times and the ratio.
#   scripts/bench_stability.sh            (PYTHON=/path/to/python to choose the interpreter)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${PYTHON:-}" ]]; then
    if [[ -x .venv/bin/python ]]; then PYTHON=.venv/bin/python; else PYTHON=python3; fi
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "== Rust (cargo bench --bench stability_sweep) =="
cargo bench --quiet --bench stability_sweep -- --export "$work/matrices.bin" ${BENCH_ARGS:-} | tee "$work/rust.txt"
echo "== NumPy ($PYTHON benches/numpy_sweep.py) =="
"$PYTHON" benches/numpy_sweep.py "$work/matrices.bin" | tee "$work/numpy.txt"
rust=$(sed -n 's/^RUST_SWEEP_SECONDS=//p' "$work/rust.txt")
rust1=$(sed -n 's/^RUST_SWEEP_SECONDS_1THREAD=//p' "$work/rust.txt")
numpy=$(sed -n 's/^NUMPY_SWEEP_SECONDS=//p' "$work/numpy.txt")
"$PYTHON" - "$rust" "$rust1" "$numpy" <<'PY'
import sys
rust, rust1, numpy = map(float, sys.argv[1:4])
print(f"== result: Rust {rust:.4f} s (all cores; {rust1:.4f} s on 1 thread), NumPy {numpy:.4f} s; "
      f"NumPy/Rust = {numpy / rust:.1f}x ({numpy / rust1:.1f}x per thread) ==")
PY
