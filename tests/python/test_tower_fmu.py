"""External checks of the packaged SupportTower FMU with fmpy: the three-direction support."""
import math
import pathlib

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import Recorder, slave


@pytest.fixture(scope="module")
def tower_fmu(fmu_path):
    path = pathlib.Path(fmu_path).parent / "SupportTower.fmu"
    if not path.exists():
        pytest.fail(f"{path} not found: build it with `make fmu`")
    return str(path)


def test_validate_fmu_and_outputs_are_states(tower_fmu):
    assert validate_fmu(tower_fmu) == []
    md = read_model_description(tower_fmu)
    deps = {u.variable.name: [v.name for v in u.dependencies] for u in md.outputs}
    # Each output is a continuous state (providesDirectionalDerivative: the state is listed),
    # and the energy a function of the states alone: no direct feedthrough from the inputs.
    states = ["x", "y", "vx", "vy", "z", "vz"]
    assert deps == {**{name: [name] for name in states}, "E_mech": states}
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    assert inputs == ["R_x", "R_y", "F_x", "F_y", "F_z"]


def test_vertical_force_settles_at_the_static_deflection(tower_fmu):
    m, f_z, force = 2000.0, 3.0, -1765.8
    r = simulate_fmu(tower_fmu, stop_time=10.0, output_interval=0.01,
                     start_values={"M": m, "f_z": f_z, "zeta_z": 0.5, "F_z": force},
                     output=["x", "y", "z", "vz"])
    z_static = force / (m * (2 * math.pi * f_z) ** 2)
    assert r["z"][-1] == pytest.approx(z_static, rel=1e-9)
    assert max(abs(r["x"])) == 0.0 and max(abs(r["y"])) == 0.0


def test_bad_vertical_parameter_is_rejected_with_its_name(tower_fmu, tmp_path):
    rec = Recorder()
    fmu, vrs = slave(tower_fmu, extract(tower_fmu, unzipdir=str(tmp_path / "x")), recorder=rec)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setReal([vrs["f_z"]], [-1.0])
    assert any("f_z = -1 is invalid" in msg for _, _, msg in rec.messages), rec.messages
    fmu.freeInstance()
