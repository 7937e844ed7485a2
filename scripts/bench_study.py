#!/usr/bin/env python3
"""Benchmark of gallop-study (a script, not a test): runs per second serially and on a 2-worker
LocalCluster, the speed-up, and the per-run overhead against the bare run time.

    .venv/bin/python scripts/bench_study.py out/IcedSection.fmu [--runs 256] [--rounds 3]
        [--stop-time 60]

* bare run: ``runner.run_one`` in this process on a warm instance, min of 15 (reset, set
  parameters, 6000 x doStep + getReal through ctypes, extract the metrics): one run's cost;
* fmpy.simulate_fmu: the same case through fmpy's own driver (extracts and instantiates per
  call), for comparison;
* serial study: ``execute(serial=True)``, including the Parquet parts;
* 2 plain processes: the same runs split over a multiprocessing pool (no Dask, no Parquet), the
  parallel ceiling this shared 2-core machine offers under its current load;
* 2 Dask workers: a LocalCluster (processes, 1 thread each, started before the clock) with
  batch sizes 1, 8 and 32; then the cluster's start-up time.
The serial, plain and Dask measurements alternate over ``--rounds`` rounds (the machine is shared
and its load drifts); each line gives the median and every round.
Per-run overhead = workers / (runs per second) - bare run time. The CPU time per run (the study
process, plus the worker processes for Dask) is less sensitive to other load than wall time.
"""
import argparse
import math
import multiprocessing
import pathlib
import statistics
import tempfile
import time

import psutil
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


def process_cpu():
    """CPU seconds (user + system) this process has used, all its threads."""
    t = psutil.Process().cpu_times()
    return t.user + t.system


def report_cpu(label, per_run, bare_cpu, part=False):
    ms = statistics.median(per_run) * 1e3
    ratio = f"{ms / 1e3 / bare_cpu:.0%} of" if part else f"{ms / 1e3 / bare_cpu - 1:+.0%} over"
    print(f"{label:34s} {ms:6.2f} ms CPU/run ({ratio} a bare run)")


def report(label, rates, serial, bare, workers):
    rate = statistics.median(rates)
    over = workers / rate - bare
    line = f"{label:22s} {rate:6.1f} runs/s (rounds: {', '.join(f'{r:.1f}' for r in rates)})"
    if serial is not None:
        line += f", speed-up {rate / serial:4.2f}x"
    print(line + f", overhead {over * 1e3:6.2f} ms/run ({over / bare:+.0%} of a bare run)")
    return rate


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fmu")
    ap.add_argument("--runs", type=int, default=256)
    ap.add_argument("--stop-time", type=float, default=60.0)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    fmu = pathlib.Path(args.fmu).resolve()
    from distributed import Client, LocalCluster

    with tempfile.TemporaryDirectory() as tmp:
        s = load(study_file(tmp, fmu, args.runs, args.stop_time, 8))
        n = len(s.runs)
        cfg = execute.config(s)
        case = s.runs[n // 2].params
        bare, bare_median = runner.bare_run_seconds(cfg, case, repeat=15)
        c0 = time.process_time()
        for _ in range(15):
            runner.run_one(cfg, case)
        bare_cpu = (time.process_time() - c0) / 15
        sim = statistics.median(timed(lambda: simulate_fmu(
            str(fmu), stop_time=args.stop_time, output_interval=0.01,
            start_values={"U": case["U"], "psi": case["psi"], "y0": 0.01},
            output=["y", "theta", "R_y"]))[0] for _ in range(5))
        print(f"{n} runs of {args.stop_time:g} s simulated, output interval 10 ms "
              f"({int(round(args.stop_time / 0.01))} communication steps per run), "
              f"{args.rounds} rounds, median")
        print(f"bare run (warm instance, metrics): {bare * 1e3:6.1f} ms (min of 15; median "
              f"{bare_median * 1e3:.1f} ms) = {1 / bare:5.1f} runs/s per core")
        print(f"fmpy.simulate_fmu, same case:      {sim * 1e3:6.1f} ms")
        print(f"bare run, CPU time:                {bare_cpu * 1e3:6.1f} ms (mean of 15)")

        rates = {k: [] for k in ("serial", "plain", 1, 8, 32)}
        cpu = {k: [] for k in ("serial", 1, 8, 32)}      # CPU s per run: workers + client
        client_cpu = {k: [] for k in (1, 8, 32)}         # of which the client and scheduler
        ctx = multiprocessing.get_context("spawn")
        params = [r.params for r in s.runs]
        t0 = time.perf_counter()
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=":0") as cluster, Client(cluster) as client, \
                ctx.Pool(2) as pool:
            startup = time.perf_counter() - t0
            pool.map(_half, [(cfg, [case])] * 2)              # start-up and FMU extraction
            # first contact: plugin registration and FMU extraction on the workers
            execute.execute(load(study_file(tmp, fmu, 8, 2.0, 8)), client=client, progress=False)
            for _ in range(args.rounds):
                ss = load(study_file(tmp, fmu, args.runs, args.stop_time, 8))
                c0 = process_cpu()
                wall, _ = timed(lambda: execute.execute(ss, serial=True, progress=False))
                rates["serial"].append(n / wall)
                cpu["serial"].append((process_cpu() - c0) / n)
                wall, _ = timed(lambda: pool.map(_half, [(cfg, params[0::2]),
                                                         (cfg, params[1::2])]))
                rates["plain"].append(n / wall)
                for batch in (1, 8, 32):
                    sb = load(study_file(tmp, fmu, args.runs, args.stop_time, batch))
                    w0, c0 = sum(client.run(process_cpu).values()), process_cpu()
                    wall, _ = timed(lambda: execute.execute(sb, client=client, progress=False))
                    rates[batch].append(n / wall)
                    dc = process_cpu() - c0
                    cpu[batch].append((sum(client.run(process_cpu).values()) - w0 + dc) / n)
                    client_cpu[batch].append(dc / n)
        serial = report("serial study", rates["serial"], None, bare, 1)
        report("2 plain processes", rates["plain"], serial, bare, 2)
        for batch in (1, 8, 32):
            report(f"2 Dask workers, batch {batch}", rates[batch], serial, bare, 2)
        print("(2 plain processes: the same runs split over a multiprocessing pool, no Dask, no "
              "Parquet: the parallel ceiling of this machine under its current load)")
        print("CPU time per run (insensitive to other load on the machine):")
        report_cpu("serial study", cpu["serial"], bare_cpu)
        for batch in (1, 8, 32):
            report_cpu(f"2 Dask workers, batch {batch}, all", cpu[batch], bare_cpu)
            report_cpu("   of which client + scheduler", client_cpu[batch], bare_cpu, part=True)
        print(f"LocalCluster start-up (2 worker processes): {startup:.2f} s "
              f"(= {math.ceil(startup * serial)} serial runs)")


if __name__ == "__main__":
    main()
