#!/usr/bin/env python3
"""Benchmark of gallop-study (a script, not a test): runs per second serially and on a 2-worker
LocalCluster, the speed-up, and the per-run overhead against the bare run time.

    .venv/bin/python scripts/bench_study.py out/IcedSection.fmu [--runs 384] [--stop-time 60]

* bare run: ``runner.run_one`` in this process on a warm instance (min of 15) (reset, set parameters, step
  the FMU through fmpy's ctypes calls, extract the metrics) — what one run costs anywhere;
* fmpy.simulate_fmu: the same case through fmpy's own driver (extracts and instantiates per
  call), for comparison;
* serial study: ``execute(serial=True)``, including the Parquet parts;
* ceiling: the same runs split over 2 plain processes (multiprocessing, no Dask, no Parquet), the
  parallel speed-up this shared 2-core machine offers at that moment;
* Dask: a 2-worker LocalCluster (processes, 1 thread each) started before the clock, with
  batch sizes 1 and 8, then the cluster start-up itself.
Per-run overhead = wall time per run x workers - bare run time.
"""
import argparse
import math
import multiprocessing
import pathlib
import statistics
import tempfile
import time

from fmpy import simulate_fmu

from gallop_study import execute, runner
from gallop_study.study import load


def study_file(tmp, fmu, runs, stop_time, batch):
    n_u = max(1, runs // 8)
    path = pathlib.Path(tmp) / f"bench_{batch}.toml"
    path.write_text(f"""name = "bench"
fmu = "{fmu}"
results = "{tmp}/res_{batch}_{time.monotonic_ns()}"
stop_time = {stop_time}
output_interval = 0.01
batch_size = {batch}
[fixed]
y0 = 0.01
[vary]
U = {{ grid = [6.0, 24.0, {n_u}] }}
psi = {{ grid = [20.0, 55.0, 8], unit = "deg" }}
""")
    return path


def _half(args):
    cfg, params = args
    for p in params:
        runner.run_one(cfg, p)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fmu")
    ap.add_argument("--runs", type=int, default=384)
    ap.add_argument("--stop-time", type=float, default=60.0)
    args = ap.parse_args()
    fmu = pathlib.Path(args.fmu).resolve()
    from distributed import Client, LocalCluster

    with tempfile.TemporaryDirectory() as tmp:
        s = load(study_file(tmp, fmu, args.runs, args.stop_time, 8))
        n = len(s.runs)
        cfg = execute.config(s)
        case = s.runs[n // 2].params
        bare, bare_median = runner.bare_run_seconds(cfg, case, repeat=15)
        sim = statistics.median(timed(lambda: simulate_fmu(
            str(fmu), stop_time=args.stop_time, output_interval=0.01,
            start_values={"U": case["U"], "psi": case["psi"], "y0": 0.01},
            output=["y", "theta", "R_y"]))[0] for _ in range(5))
        print(f"{n} runs of {args.stop_time:g} s simulated, output interval 10 ms "
              f"({int(round(args.stop_time / 0.01))} communication steps per run)")
        print(f"bare run (warm instance, metrics): {bare * 1e3:8.1f} ms (min of 15; median "
              f"{bare_median * 1e3:.1f} ms) = {1 / bare:6.1f} runs/s per core")
        print(f"fmpy.simulate_fmu, same case:      {sim * 1e3:8.1f} ms")

        wall, _ = timed(lambda: execute.execute(s, serial=True, progress=False))
        serial_rate = n / wall
        print(f"serial study:       {serial_rate:6.1f} runs/s, overhead "
              f"{(wall / n - bare) * 1e3:6.2f} ms/run ({(wall / n - bare) / bare:+.1%} of a run)")

        ctx = multiprocessing.get_context("spawn")
        with ctx.Pool(2) as pool:
            pool.map(_half, [(cfg, [case])] * 2)              # start-up and FMU extraction
            params = [r.params for r in s.runs]
            wall, _ = timed(lambda: pool.map(_half, [(cfg, params[0::2]), (cfg, params[1::2])]))
        print(f"2 plain processes:  {n / wall:6.1f} runs/s, speed-up {n / wall / serial_rate:4.2f}x "
              "over serial (the machine's ceiling now)")

        t0 = time.perf_counter()
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=":0") as cluster, Client(cluster) as client:
            startup = time.perf_counter() - t0
            for batch in (1, 8, 32):
                sb = load(study_file(tmp, fmu, args.runs, args.stop_time, batch))
                # first contact: plugin registration and FMU extraction on the workers
                execute.execute(load(study_file(tmp, fmu, 8, 2.0, batch)), client=client,
                                progress=False)
                wall, _ = timed(lambda: execute.execute(sb, client=client, progress=False))
                rate = n / wall
                over = wall * 2 / n - bare
                print(f"2 workers, batch {batch}: {rate:6.1f} runs/s, speed-up "
                      f"{rate / serial_rate:4.2f}x over serial, overhead {over * 1e3:6.2f} "
                      f"ms/run ({over / bare:+.1%} of a run)")
        print(f"LocalCluster start-up (2 worker processes): {startup:.2f} s "
              f"(= {math.ceil(startup * serial_rate)} serial runs)")


if __name__ == "__main__":
    main()
