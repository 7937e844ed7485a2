import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _built_fmu(env, name):
    path = pathlib.Path(os.environ.get(env, ROOT / "out" / name))
    if not path.exists():
        pytest.fail(f"{path} not found: build it with `make fmu` (or set {env})")
    return str(path)


@pytest.fixture(scope="session")
def fmu_path():
    return _built_fmu("ICEDSECTION_FMU", "IcedSection.fmu")


@pytest.fixture(scope="session")
def wind_fmu():
    return _built_fmu("WINDSOURCE_FMU", "WindSource.fmu")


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
