import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def registered_models():
    """(key, model identifier) of every registered model, from `fmu-pack list` (the registry,
    crates/models/src/registry.rs; scripts/build_fmus.sh builds fmu-pack)."""
    import subprocess

    tool = ROOT / "target" / "release" / "fmu-pack"
    if not tool.exists():
        pytest.fail(f"{tool} not found: build the FMUs with `make fmu`")
    out = subprocess.run([str(tool), "list"], capture_output=True, text=True, check=True).stdout
    return [tuple(line.split("\t")) for line in out.splitlines()]


# The WindSource's Enumerations, item name -> value (fmpy and the FMI setters take the value;
# test_wind_fmu.py checks these against the modelDescription).
WIND_ITEMS = {"mode": {"constant": 0, "ramp": 1, "steps": 2, "table": 3, "turbulence": 4},
              "spectrum": {"kaimal": 0, "vonkarman": 1}}


def wind_values(values):
    """`values` with the WindSource's Enumeration items given by name replaced by their values."""
    return {k: WIND_ITEMS[k][v] if k in WIND_ITEMS and isinstance(v, str) else v
            for k, v in values.items()}


def enumeration_items(model_description, name):
    """{item name: value} of the Enumeration variable `name`."""
    (v,) = [v for v in model_description.modelVariables if v.name == name]
    assert v.type == "Enumeration", (name, v.type)
    return {i.name: int(i.value) for i in v.declaredType.items}


def fmu_from_env(env, filename):
    """Path of a built FMU: $env, else out/<filename>; fails the test when it does not exist."""
    path = pathlib.Path(os.environ.get(env, ROOT / "out" / filename))
    if not path.exists():
        pytest.fail(f"{path} not found: build it with `make fmu` (or set {env})")
    return str(path.resolve())


def fmu_folder(fmu_path, names):
    """The folder of `fmu_path` (out/), which must hold every FMU of `names`; fails the test
    naming the first one missing."""
    d = pathlib.Path(fmu_path).parent
    for name in names:
        if not (d / name).exists():
            pytest.fail(f"{d / name} not found: build the FMUs with `make fmu-host`")
    return d


@pytest.fixture(scope="session")
def fmu_path():
    return fmu_from_env("ICEDSECTION_FMU", "IcedSection.fmu")


@pytest.fixture(scope="session")
def wind_fmu():
    return fmu_from_env("WINDSOURCE_FMU", "WindSource.fmu")


def write_table(path, cd, cl, cm=lambda a: 0.0, step_deg=1.0):
    """Full-turn coefficient table from functions of alpha [rad]."""
    import math

    lines = ["# test table", "alpha_deg,CD,CL,CM"]
    n = int(round(360 / step_deg))
    for i in range(n):
        a = math.radians(i * step_deg)
        lines.append(f"{i * step_deg},{cd(a):.15e},{cl(a):.15e},{cm(a):.15e}")
    pathlib.Path(path).write_text("\n".join(lines) + "\n")
    return str(path)


class Recorder:
    """Collects log messages through an fmi2CallbackLogger (no vararg formatting: the FMUs pass
    each message as its own format string)."""

    def __init__(self):
        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        # allocateMemory/freeMemory stay NULL: canNotUseMemoryManagementFunctions="true".

    def _log(self, env, name, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))


def slave(fmu_path, unzip_dir, recorder=None, logging=False, instance_name="instance"):
    """An instantiated fmpy FMU2Slave and the {name: value reference} map of its variables."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu_path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=instance_name)
    fmu.instantiate(callbacks=recorder.callbacks if recorder else None, loggingOn=logging)
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


@pytest.fixture(scope="session")
def rotorcraft_fmu_path():
    return fmu_from_env("ROTORCRAFT_FMU", "TetheredRotorcraft.fmu")


def step_and_read(fmu, t, h, n, outs, before_step=lambda i: None):
    """n steps of h from t; before_step(i) runs before step i; the values of `outs` after each."""
    rows = []
    for i in range(n):
        before_step(i)
        fmu.doStep(t, h)
        t += h
        rows.append(fmu.getReal(outs))
    return rows


def assert_rollback_replays(fmu, advance):
    """Takes the FMU state now; `advance()` from it twice and once from its serialized copy must
    give identical results."""
    state = fmu.getFMUstate()
    serialized = fmu.serializeFMUstate(state)
    first = advance()
    fmu.setFMUstate(state)
    assert advance() == first
    restored = fmu.deSerializeFMUstate(serialized)
    fmu.setFMUstate(restored)
    assert advance() == first
    fmu.freeFMUstate(state)
    fmu.freeFMUstate(restored)


# Start values that move every model away from rest (the section moves anyway), for the runs
# that compare two masters on the same archive (test_fmusim.py, test_platforms.py).
MOVING_START = {
    "CableSpan": {"q_in1_0": 0.1, "q_out1_0": 0.05},
    "SupportTower": {"x0": 0.01, "vy0": 0.02},
    "TetheredRotorcraft": {"theta_start": 0.01},
    "SuspensionPoint": {"phi_x0": 0.1, "phi_y0": 0.05},
}


# A column that moves less than this in its own unit is compared against it rather than its
# range: CableSpan's mode amplitudes that symmetry keeps at rounding level (|q| ~ 1e-17, moved by
# the last bits of a different summation order) would otherwise read as a 3 % difference.
ROUNDING_FLOOR = 1e-6


def max_relative_difference(ours, theirs, floor=ROUNDING_FLOOR):
    """Per column of two (rows x columns) arrays: max |ours - theirs| over the rows relative to
    the column's range in `theirs` (its largest magnitude, or 1, for a constant column), or to
    `floor` when the range is below it."""
    import numpy as np

    ranges = np.ptp(theirs, axis=0)
    scale = np.where(ranges > 0, ranges, np.maximum(np.abs(theirs).max(axis=0), 1.0))
    scale = np.maximum(scale, floor)
    return (np.abs(ours - theirs) / scale).max(axis=0)
