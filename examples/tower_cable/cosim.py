"""The tower-cable example system (wind -> iced section <-> support tower), run by three masters:

* libcosim (Open Simulation Platform) through libcosimpy, from the SSP package
  (`CosimExecution.from_ssp_file`; libcosim applies the SSD parameter bindings);
* fmpy's SSP master (`fmpy.ssp.simulate_ssp`), which ignores SSD parameter bindings, so the
  component SSVs are merged into one prefixed parameter set and passed explicitly;
* a reference Jacobi master written here on fmpy's FMU2Slave, with the wiring read from the same
  SystemStructure.ssd, initialised either like libcosim (connected outputs propagated to inputs
  during initialisation) or like fmpy.ssp (all connectors start at 0).

Usage: python examples/tower_cable/cosim.py <fmu-dir> <out-dir>
Writes <out-dir>/tower_cable.ssp, cosim_<master>.csv and cosim.png, and prints how far the masters
agree.
"""
from __future__ import annotations

import pathlib
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

EXAMPLE = pathlib.Path(__file__).resolve().parent
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
STEP = 0.01
STOP = 30.0
# Signals recorded by every master (component, variable).
RECORD = [("wind", "U"), ("section", "x"), ("section", "y"), ("section", "theta"),
          ("section", "R_y"), ("tower", "x"), ("tower", "y")]


def read_system(ssd_path=EXAMPLE / "SystemStructure.ssd"):
    """Components {name: (fmu file name, ssv file name)} and connections [(a, a_var, b, b_var)]."""
    root = ET.parse(ssd_path).getroot()
    components = {}
    for c in root.iterfind(".//ssd:Component", NS):
        binding = c.find(".//ssd:ParameterBinding", NS)
        components[c.get("name")] = (pathlib.PurePosixPath(c.get("source")).name,
                                     pathlib.PurePosixPath(binding.get("source")).name)
    connections = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
                    c.get("endConnector")) for c in root.iterfind(".//ssd:Connection", NS)]
    return components, connections


def read_ssv(path):
    """[(name, type, value)] of an SSV file."""
    out = []
    for p in ET.parse(path).getroot().iterfind(".//ssv:Parameter", NS):
        (value_el,) = list(p)
        kind = value_el.tag.split("}")[1]
        raw = value_el.get("value")
        value = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true",
                 "String": str}[kind](raw)
        out.append((p.get("name"), kind, value))
    return out


def build_ssp(fmu_dir, out_path):
    """Zips SystemStructure.ssd, the FMUs and the SSVs into an SSP 1.0 archive."""
    components, _ = read_system()
    out_path = pathlib.Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out_path, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(EXAMPLE / "SystemStructure.ssd", "SystemStructure.ssd")
        for fmu, ssv in components.values():
            z.write(pathlib.Path(fmu_dir) / fmu, f"resources/{fmu}")
            z.write(EXAMPLE / ssv, f"resources/{ssv}")
    return str(out_path)


def run_libcosim_ssp(ssp_path, step=STEP, stop=STOP):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ns = int(round(step * 1e9))
    ex = CosimExecution.from_ssp_file(str(ssp_path), step_size=ns)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    refs = {}
    names = {info.name.decode(): info.index for info in ex.slave_infos()}
    for comp, var in RECORD:
        i = names[comp]
        vr = next(v.reference for v in ex.slave_variables(i) if v.name.decode() == var)
        refs[(comp, var)] = (i, vr)
    rows = []
    n = int(round(stop / step))
    for k in range(n):
        ex.step(1)
        rows.append([(k + 1) * step] + [obs.last_real_values(i, [vr])[0]
                                        for (i, vr) in refs.values()])
    return to_record(rows)


def run_libcosim_single(fmu_path, wind_speed, start_values, step=STEP, stop=STOP,
                        outputs=("x", "y", "theta")):
    """The section FMU alone in libcosim, its wind speed set every step by an override
    manipulator from `wind_speed(t)` (the value at the start of each step)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="section")
    i = ex.add_local_slave(slave)
    vrs = {v.name.decode(): v.reference for v in ex.slave_variables(i)}
    for name, value in start_values.items():
        ex.real_initial_value(i, vrs[name], float(value))
    manipulator = CosimManipulator.create_override()
    ex.add_manipulator(manipulator)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rows = []
    n = int(round(stop / step))
    for k in range(n):
        manipulator.slave_real_values(i, [vrs["U"]], [wind_speed(k * step)])
        ex.step(1)
        rows.append([(k + 1) * step] + obs.last_real_values(i, [vrs[o] for o in outputs]))
    names = ["time"] + list(outputs)
    return {name: np.array([r[j] for r in rows]) for j, name in enumerate(names)}


def merged_parameter_set():
    """One parameter set with component-prefixed names, as fmpy's SSP master expects."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    components, _ = read_system()
    ps = ParameterSet()
    ps.parameters = []
    for comp, (_, ssv) in components.items():
        for name, kind, value in read_ssv(EXAMPLE / ssv):
            p = Parameter()
            p.name, p.type, p.value = f"{comp}.{name}", kind, value
            ps.parameters.append(p)
    return ps


def _fmpy_set_value_with_strings():
    """fmpy 0.3.32's SSP master sets only Real, Integer and Boolean values; the wind source is
    configured by String parameters (mode, spectrum), so add String to its setter."""
    import fmpy.ssp.simulation as sim

    original = sim.set_value
    if getattr(original, "handles_strings", False):
        return

    def set_value(component, name, value):
        if component.variables[name].type == "String":
            component.fmu.setString([component.variables[name].valueReference], [str(value)])
        else:
            original(component, name, value)

    set_value.handles_strings = True
    sim.set_value = set_value


def run_fmpy_ssp(ssp_path, step=STEP, stop=STOP):
    from fmpy.ssp.simulation import simulate_ssp

    _fmpy_set_value_with_strings()
    result = simulate_ssp(str(ssp_path), stop_time=stop, step_size=step,
                          parameter_set=merged_parameter_set())
    # fmpy.ssp labels each row with the step's start time but records the outputs after the step;
    # its loop accumulates time in floating point and may take one extra step.
    n = int(round(stop / step))
    rows = [[(k + 1) * step] + [row[f"{c}.{v}"] for c, v in RECORD]
            for k, row in enumerate(result[:n])]
    return to_record(rows)


def run_reference(fmu_dir, step=STEP, stop=STOP, init="libcosim", rigid_support=False):
    """A plain Jacobi master on fmpy's FMU2Slave with the SSD's wiring and the SSV parameters.
    `rigid_support` leaves out the tower -> section connections (the section's springs then
    attach to ground while the tower still receives the reactions)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    components, connections = read_system()
    if rigid_support:
        connections = [c for c in connections if not (c[0] == "tower" and c[2] == "section")]
    tmp = tempfile.mkdtemp()
    fmus, vrs = {}, {}
    try:
        for comp, (fmu_name, ssv) in components.items():
            path = str(pathlib.Path(fmu_dir) / fmu_name)
            md = read_model_description(path)
            vrs[comp] = {v.name: (v.valueReference, v.type) for v in md.modelVariables}
            fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path, f"{tmp}/{comp}"),
                            modelIdentifier=md.coSimulation.modelIdentifier, instanceName=comp)
            fmu.instantiate()
            fmu.setupExperiment(startTime=0.0)
            for name, kind, value in read_ssv(EXAMPLE / ssv):
                vr = [vrs[comp][name][0]]
                {"Real": fmu.setReal, "Integer": fmu.setInteger, "Boolean": fmu.setBoolean,
                 "String": fmu.setString}[kind](vr, [value])
            fmu.enterInitializationMode()
            fmus[comp] = fmu

        def get(comp, var):
            return fmus[comp].getReal([vrs[comp][var][0]])[0]

        def transfer(values=None):
            for a, av, b, bv in connections:
                value = get(a, av) if values is None else values
                fmus[b].setReal([vrs[b][bv][0]], [value])

        if init == "libcosim":
            for _ in range(len(components)):  # propagate through the chain of connections
                transfer()
        else:
            transfer(0.0)
        for fmu in fmus.values():
            fmu.exitInitializationMode()
        rows = []
        n = int(round(stop / step))
        for k in range(n):
            for fmu in fmus.values():
                fmu.doStep(k * step, step)
            transfer()
            rows.append([(k + 1) * step] + [get(c, v) for c, v in RECORD])
        for fmu in fmus.values():
            fmu.terminate()
            fmu.freeInstance()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return to_record(rows)


def to_record(rows):
    names = ["time"] + [f"{c}.{v}" for c, v in RECORD]
    return {name: np.array([r[j] for r in rows]) for j, name in enumerate(names)}


def max_difference(a, b, name):
    """Largest |a - b| of one signal, relative to the signal's range in `a`."""
    scale = np.ptp(a[name]) or 1.0
    return float(np.max(np.abs(a[name] - b[name])) / scale)


def write_csv(record, path):
    names = list(record)
    data = np.column_stack([record[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.10g")


def main(fmu_dir, out_dir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    ssp = build_ssp(fmu_dir, out / "tower_cable.ssp")
    runs = {
        "libcosim": run_libcosim_ssp(ssp),
        "fmpy_ssp": run_fmpy_ssp(ssp),
        "reference": run_reference(fmu_dir, init="libcosim"),
    }
    for name, rec in runs.items():
        write_csv(rec, out / f"cosim_{name}.csv")
    for name in ["section.y", "tower.y", "section.theta"]:
        print(f"{name}: libcosim vs reference {max_difference(runs['libcosim'], runs['reference'], name):.2e}, "
              f"fmpy.ssp vs libcosim {max_difference(runs['libcosim'], runs['fmpy_ssp'], name):.2e} "
              "(relative to the signal's range)")
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for name, rec in runs.items():
        axes[0].plot(rec["time"], rec["wind.U"], lw=0.8, label=name)
        axes[1].plot(rec["time"], rec["section.y"], lw=0.8, label=f"section y ({name})")
        axes[2].plot(rec["time"], 1e3 * rec["tower.y"], lw=0.8, label=f"tower y ({name})")
    axes[0].set_ylabel("U [m/s]")
    axes[1].set_ylabel("section y [m]")
    axes[2].set_ylabel("tower y [mm]")
    axes[2].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle("Tower-cable SSP: Kaimal turbulence -> iced section <-> support tower")
    fig.tight_layout()
    fig.savefig(out / "cosim.png", dpi=110)
    print(f"wrote {ssp}, {out}/cosim_*.csv and {out}/cosim.png")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print("usage: cosim.py <fmu-dir> <out-dir>", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
