"""The SSP example systems (examples/<name>/: SystemStructure.ssd, one SSV per component and
example.json), each run by three masters:

* libcosim (Open Simulation Platform) through libcosimpy, from the SSP package
  (`CosimExecution.from_ssp_file`; libcosim applies the SSD parameter bindings);
* fmpy's SSP master (`fmpy.ssp.simulate_ssp`), which ignores SSD parameter bindings, so the
  component SSVs are merged into one prefixed parameter set and passed explicitly;
* a reference Jacobi master written here on fmpy's FMU2Slave, with the wiring read from the same
  SystemStructure.ssd, initialised either like libcosim (connected outputs propagated to inputs
  during initialisation) or like fmpy.ssp (all connectors start at 0).

example.json names the recorded signals, the stop time and step, the signals whose agreement is
printed, and the plot panels.

Usage: python examples/cosim.py <fmu-dir> <out-dir> [example ...]   (default: every example)
Writes <out-dir>/<example>.ssp, cosim_<example>_<master>.csv and cosim_<example>.png, and prints
how far the masters agree.
"""
from __future__ import annotations

import json
import pathlib
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

EXAMPLES = pathlib.Path(__file__).resolve().parent
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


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


def to_record(rows, signals):
    names = ["time"] + [f"{c}.{v}" for c, v in signals]
    return {name: np.array([r[j] for r in rows]) for j, name in enumerate(names)}


def max_difference(a, b, name):
    """Largest |a - b| of one signal, relative to the signal's range in `a`."""
    scale = np.ptp(a[name]) or 1.0
    return float(np.max(np.abs(a[name] - b[name])) / scale)


def write_csv(record, path):
    names = list(record)
    data = np.column_stack([record[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.10g")


class Example:
    """One example system: its folder, its SSD wiring, SSV parameters and example.json."""

    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        self.name = self.folder.name
        self.config = json.loads((self.folder / "example.json").read_text())
        self.step = self.config["step"]
        self.stop = self.config["stop"]
        self.record = [tuple(s.split(".")) for s in self.config["record"]]
        root = ET.parse(self.folder / "SystemStructure.ssd").getroot()
        # {name: (fmu file name, ssv file name)} and [(a, a_var, b, b_var)]
        self.components = {}
        for c in root.iterfind(".//ssd:Component", NS):
            binding = c.find(".//ssd:ParameterBinding", NS)
            self.components[c.get("name")] = (pathlib.PurePosixPath(c.get("source")).name,
                                              pathlib.PurePosixPath(binding.get("source")).name)
        self.connections = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
                             c.get("endConnector")) for c in root.iterfind(".//ssd:Connection", NS)]

    def parameters(self, component):
        return read_ssv(self.folder / self.components[component][1])

    def build_ssp(self, fmu_dir, out_path):
        """Zips SystemStructure.ssd, the FMUs and the SSVs into an SSP 1.0 archive."""
        out_path = pathlib.Path(out_path)
        out_path.parent.mkdir(parents=True, exist_ok=True)
        with zipfile.ZipFile(out_path, "w", zipfile.ZIP_DEFLATED) as z:
            z.write(self.folder / "SystemStructure.ssd", "SystemStructure.ssd")
            fmus, ssvs = (sorted(set(files)) for files in zip(*self.components.values()))
            for fmu in fmus:
                z.write(pathlib.Path(fmu_dir) / fmu, f"resources/{fmu}")
            for ssv in ssvs:
                z.write(self.folder / ssv, f"resources/{ssv}")
        return str(out_path)

    def run_libcosim(self, ssp_path, stop=None):
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimObserver import CosimObserver

        stop = self.stop if stop is None else stop
        log_output_level(CosimLogLevel.ERROR)
        ex = CosimExecution.from_ssp_file(str(ssp_path), step_size=int(round(self.step * 1e9)))
        obs = CosimObserver.create_last_value()
        ex.add_observer(obs)
        names = {info.name.decode(): info.index for info in ex.slave_infos()}
        refs = []
        for comp, var in self.record:
            i = names[comp]
            vr = next(v.reference for v in ex.slave_variables(i) if v.name.decode() == var)
            refs.append((i, vr))
        rows = []
        for k in range(int(round(stop / self.step))):
            ex.step(1)
            rows.append([(k + 1) * self.step] + [obs.last_real_values(i, [vr])[0]
                                                 for (i, vr) in refs])
        return to_record(rows, self.record)

    def run_ecos(self, ssp_path, stop=None):
        """Runs the SSP archive in ecos (ecospy) with the one parameter set 'default' that every
        SSV names."""
        from ecospy import EcosLib, EcosSimulation

        stop = self.stop if stop is None else stop
        EcosLib.set_log_level("warn")
        sim = EcosSimulation(ssp_path=str(ssp_path), step_size=self.step)
        if not sim.init(parameter_set="default"):
            raise RuntimeError(f"ecos could not initialise {ssp_path}")
        rows = []
        for k in range(int(round(stop / self.step))):
            sim.step()
            rows.append([(k + 1) * self.step] + [sim.get_real(f"{c}::{v}")
                                                 for (c, v) in self.record])
        sim.terminate()
        sim.free()
        return to_record(rows, self.record)

    def merged_parameter_set(self):
        """One parameter set with component-prefixed names, as fmpy's SSP master expects."""
        from fmpy.ssp.ssd import Parameter, ParameterSet

        ps = ParameterSet()
        ps.parameters = []
        for comp in self.components:
            for name, kind, value in self.parameters(comp):
                p = Parameter()
                p.name, p.type, p.value = f"{comp}.{name}", kind, value
                ps.parameters.append(p)
        return ps

    def run_fmpy_ssp(self, ssp_path, stop=None):
        from fmpy.ssp.simulation import simulate_ssp

        stop = self.stop if stop is None else stop
        _fmpy_set_value_with_strings()
        result = simulate_ssp(str(ssp_path), stop_time=stop, step_size=self.step,
                              parameter_set=self.merged_parameter_set())
        # fmpy.ssp labels each row with the step's start time but records the outputs after the
        # step; its loop accumulates time in floating point and may take one extra step.
        n = int(round(stop / self.step))
        rows = [[(k + 1) * self.step] + [row[f"{c}.{v}"] for c, v in self.record]
                for k, row in enumerate(result[:n])]
        return to_record(rows, self.record)

    def run_reference(self, fmu_dir, stop=None, init="libcosim", without=(), overrides=None,
                      step=None, extrapolate=False, record=None, after_exchange=None):
        """A plain Jacobi master on fmpy's FMU2Slave with the SSD's wiring and the SSV parameters:
        every component steps, then every connected output is read and then written to its input
        (outputs are recorded right after the steps, as libcosim and fmpy.ssp do). `without`
        leaves out the connections from component a to component b for each (a, b) in it;
        `overrides` = {component: {name: value}} replaces or adds parameter values; `step` and
        `record` ([(component, variable)]) replace the example's.

        `extrapolate`: after each exchange (and after initialisation) the master also reads the
        first time derivative of every connected output whose FMU declares
        maxOutputDerivativeOrder >= 1 (fmi2GetRealOutputDerivatives) and sets it on the input
        (fmi2SetRealInputDerivatives, where canInterpolateInputs), so that each input moves
        linearly over the next step instead of being held: u(t) = u + du/dt (t - t_k).

        `after_exchange(fmus, vr_of)`: called after initialisation and after every exchange, with
        the FMU2Slave per component and vr_of(component, variable) -> value reference, for a
        master's own coupling on top of the wiring (examples/coupling_study.py solves the span's
        end accelerations with it)."""
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        stop = self.stop if stop is None else stop
        step = self.step if step is None else step
        signals = self.record if record is None else list(record)
        overrides = overrides or {}
        connections = [c for c in self.connections if (c[0], c[2]) not in set(without)]
        tmp = tempfile.mkdtemp()
        fmus, vrs, derivative_order, interpolates = {}, {}, {}, {}
        try:
            for comp, (fmu_name, _) in self.components.items():
                path = str(pathlib.Path(fmu_dir) / fmu_name)
                md = read_model_description(path)
                vrs[comp] = {v.name: (v.valueReference, v.type) for v in md.modelVariables}
                derivative_order[comp] = md.coSimulation.maxOutputDerivativeOrder or 0
                interpolates[comp] = bool(md.coSimulation.canInterpolateInputs)
                fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path, f"{tmp}/{comp}"),
                                modelIdentifier=md.coSimulation.modelIdentifier,
                                instanceName=comp)
                fmu.instantiate()
                fmu.setupExperiment(startTime=0.0)
                values = {name: value for name, _, value in self.parameters(comp)}
                values.update(overrides.get(comp, {}))
                for name, value in values.items():
                    vr, kind = vrs[comp][name]
                    {"Real": fmu.setReal, "Integer": fmu.setInteger, "Enumeration": fmu.setInteger,
                     "Boolean": fmu.setBoolean, "String": fmu.setString}[kind]([vr], [value])
                fmu.enterInitializationMode()
                fmus[comp] = fmu

            def vr_of(comp, var):
                return vrs[comp][var][0]

            # Per source component its connected outputs, per target its inputs (one call each).
            sources, targets = {}, {}
            for j, (a, av, b, bv) in enumerate(connections):
                sources.setdefault(a, []).append((j, vr_of(a, av)))
                targets.setdefault(b, []).append((j, vr_of(b, bv)))
            extrapolated = [j for j, (a, _, b, _) in enumerate(connections)
                            if derivative_order[a] >= 1 and interpolates[b]]

            def exchange(read, write, zero=False, only=None):
                values = [0.0] * len(connections)
                for comp, outs in sources.items():
                    outs = [(j, vr) for j, vr in outs if only is None or j in only]
                    if outs and not zero:
                        got = read(fmus[comp], [vr for _, vr in outs])
                        for (j, _), v in zip(outs, got):
                            values[j] = v
                for comp, ins in targets.items():
                    ins = [(j, vr) for j, vr in ins if only is None or j in only]
                    if ins:
                        write(fmus[comp], [vr for _, vr in ins], [values[j] for j, _ in ins])

            def transfer(zero=False):
                exchange(lambda f, v: f.getReal(v), lambda f, v, x: f.setReal(v, x), zero)
                if extrapolate and fmus_stepping[0]:
                    exchange(lambda f, v: f.getRealOutputDerivatives(v, [1] * len(v)),
                             lambda f, v, x: f.setRealInputDerivatives(v, [1] * len(v), x),
                             only=set(extrapolated))

            fmus_stepping = [False]
            if init == "libcosim":
                for _ in range(len(self.components)):  # propagate through the connections
                    transfer()
            else:
                transfer(zero=True)
            for fmu in fmus.values():
                fmu.exitInitializationMode()
            fmus_stepping[0] = True
            if extrapolate:  # the derivatives at the start (output derivatives need Step Mode)
                transfer()
            if after_exchange:
                after_exchange(fmus, vr_of)
            rows = []
            record_vrs = [(c, vr_of(c, v)) for c, v in signals]
            for k in range(int(round(stop / step))):
                for fmu in fmus.values():
                    fmu.doStep(k * step, step)
                rows.append([(k + 1) * step] + [fmus[c].getReal([vr])[0] for c, vr in record_vrs])
                transfer()
                if after_exchange:
                    after_exchange(fmus, vr_of)
            for fmu in fmus.values():
                fmu.terminate()
                fmu.freeInstance()
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        return to_record(rows, signals)

    def plot(self, runs, path):
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        panels = self.config["panels"]
        fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.4 * len(panels) + 1),
                                 sharex=True)
        for ax, panel in zip(axes, panels):
            for master, rec in runs.items():
                for signal in panel["signals"]:
                    ax.plot(rec["time"], panel.get("scale", 1.0) * rec[signal], lw=0.8,
                            label=f"{signal} ({master})")
            ax.set_ylabel(panel["ylabel"])
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7, loc="upper right", ncol=len(panel["signals"]))
        axes[-1].set_xlabel("t [s]")
        fig.suptitle(self.config["title"])
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)


def _fmpy_set_value_with_strings():
    """fmpy 0.3.32's SSP master sets only Real, Integer (and Enumeration) and Boolean values:
    add String to its setter, for an SSV that gives a String parameter (a data file's path)."""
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


def run_libcosim_single(fmu_path, wind_speed, start_values, step, stop,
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
    for k in range(int(round(stop / step))):
        manipulator.slave_real_values(i, [vrs["U"]], [wind_speed(k * step)])
        ex.step(1)
        rows.append([(k + 1) * step] + obs.last_real_values(i, [vrs[o] for o in outputs]))
    names = ["time"] + list(outputs)
    return {name: np.array([r[j] for r in rows]) for j, name in enumerate(names)}


def examples():
    return sorted(p.parent.name for p in EXAMPLES.glob("*/example.json"))


def main(fmu_dir, out_dir, names):
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name in names or examples():
        ex = Example(EXAMPLES / name)
        ssp = ex.build_ssp(fmu_dir, out / f"{name}.ssp")
        runs = {
            "libcosim": ex.run_libcosim(ssp),
            "fmpy_ssp": ex.run_fmpy_ssp(ssp),
            "reference": ex.run_reference(fmu_dir, init="libcosim"),
            "reference_zero_init": ex.run_reference(fmu_dir, init="zero"),
        }
        for master, rec in runs.items():
            write_csv(rec, out / f"cosim_{name}_{master}.csv")
        print(f"{name} ({ex.stop:g} s, step {ex.step:g} s), max |difference| / signal range:")
        for signal in ex.config["compare"]:
            print(f"  {signal:14s} libcosim vs reference "
                  f"{max_difference(runs['reference'], runs['libcosim'], signal):.1e}, "
                  "fmpy.ssp vs reference started at 0 "
                  f"{max_difference(runs['reference_zero_init'], runs['fmpy_ssp'], signal):.1e}, "
                  f"fmpy.ssp vs libcosim "
                  f"{max_difference(runs['libcosim'], runs['fmpy_ssp'], signal):.1e}")
        del runs["reference_zero_init"]
        ex.plot(runs, out / f"cosim_{name}.png")
        print(f"  wrote {ssp}, {out}/cosim_{name}_*.csv and {out}/cosim_{name}.png")
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 3:
        print("usage: cosim.py <fmu-dir> <out-dir> [example ...]", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3:]))
