"""Runs a line-section case as the monolithic LineSection FMU and reports it: the case's
parameter set (`line-section parameters`), an fmpy co-simulation run of LineSection.fmu recording
what `line-section report` reads, then the report (CSV, summary, the layout-and-ellipses figure).

    python examples/line_section/galloping_run.py examples/line_section/galloping_five_span.toml \
        [--fmu out/LineSection.fmu] [--stop 300] [--out out/line_section_galloping] [--last 0.3] \
        [--docs docs/line_section_galloping.png]

The FMU comes from `make fmu-host MODELS=line`, the tool from `cargo build --release --bin
line-section`. Stop time: the case's [run] stop unless --stop is given. --docs also writes the
report's figure as a 64-colour PNG (the README's picture: a third of the size, same pixels
otherwise).
"""
import argparse
import pathlib
import subprocess
import sys
import time
import tomllib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import cosim  # noqa: E402


def recorded(n_spans):
    """The outputs `line-section report` reads, plus the tower-top motion."""
    names = []
    for j in range(1, n_spans + 1):
        names += [f"span{j}.{v}" for v in ("out_of_plane_2", "in_plane_2", "twist_2", "T_total",
                                           "F_A_X", "F_A_Y", "F_B_X", "F_B_Y")]
    for k in range(n_spans + 1):
        names += [f"support{k}.{v}" for v in ("phi_x", "phi_y", "F_x", "F_y", "x", "y")]
    return names


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case", type=pathlib.Path)
    p.add_argument("--fmu", type=pathlib.Path, default=ROOT / "out" / "LineSection.fmu")
    p.add_argument("--tool", type=pathlib.Path, default=ROOT / "target" / "release" / "line-section")
    p.add_argument("--stop", type=float)
    p.add_argument("--interval", type=float, default=0.05, help="output interval [s]")
    p.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "line_section_galloping")
    p.add_argument("--last", type=float, default=0.3, help="fraction of the run reported")
    p.add_argument("--docs", type=pathlib.Path, help="also write the figure here, 64 colours")
    a = p.parse_args()
    from fmpy import simulate_fmu

    case = tomllib.loads(a.case.read_text())
    stop = a.stop if a.stop is not None else case["run"]["stop"]
    a.out.mkdir(parents=True, exist_ok=True)
    ssv = a.out / "parameters.ssv"
    subprocess.run([str(a.tool), "parameters", str(a.case), "--out", str(ssv)], check=True)
    start = {name: value for name, _, value in cosim.read_ssv(ssv)}
    t0 = time.perf_counter()
    res = simulate_fmu(str(a.fmu), stop_time=stop, output_interval=a.interval,
                       start_values=start, output=recorded(case["line"]["n_spans"]))
    wall = time.perf_counter() - t0
    print(f"LineSection: {stop:g} s simulated in {wall:.0f} s of wall time")
    record = {n: np.asarray(res[n]) for n in res.dtype.names}
    csv = a.out / "run.csv"
    cosim.write_csv(record, csv)
    subprocess.run([str(a.tool), "report", str(csv), "--case", str(a.case), "--out", str(a.out),
                    "--last", str(a.last)], check=True)
    if a.docs:
        from PIL import Image

        Image.open(a.out / "line_section.png").convert("RGB").quantize(64).save(a.docs,
                                                                              optimize=True)
        print(f"wrote {a.docs} ({a.docs.stat().st_size // 1024} KB)")


if __name__ == "__main__":
    main()
