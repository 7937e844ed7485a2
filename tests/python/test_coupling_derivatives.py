"""The built FMUs' input and output derivatives through fmpy (FMI 2.0 FMU2Slave, FMI 3.0
FMU3Slave): the capabilities declared, a force ramp given as an input derivative, the output
derivatives of the tower's states equal to their rates (d z/dt = v_z, d v_z/dt from its equation
of motion) in both FMI versions, and the wind source refusing them (maxOutputDerivativeOrder 0)."""
import math
import pathlib

import pytest
from conftest import fmu_from_env, slave
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException

MASS, F_Z, FORCE, RATE = 2000.0, 3.0, -1000.0, 4000.0


@pytest.fixture(scope="module")
def tower():
    return fmu_from_env("TOWER_FMU", "SupportTower.fmu")


def start(fmu, r, set_real):
    set_real([r["M"], r["f_z"], r["zeta_z"], r["F_z"]], [MASS, F_Z, 0.0, FORCE])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def acceleration(z, force):
    return force / MASS - (2 * math.pi * F_Z) ** 2 * z


def test_capabilities_in_both_model_descriptions(tower):
    md = read_model_description(tower)
    assert md.coSimulation.canInterpolateInputs
    assert md.coSimulation.maxOutputDerivativeOrder == 1
    md3 = read_model_description(str(pathlib.Path(tower).with_name("SupportTower-fmi3.fmu")))
    assert md3.coSimulation.maxOutputDerivativeOrder == 1
    wind = read_model_description(fmu_from_env("WINDSOURCE_FMU", "WindSource.fmu"))
    assert wind.coSimulation.maxOutputDerivativeOrder == 0


def test_fmi2_input_ramp_and_output_derivatives(tower, tmp_path):
    fmu, r = slave(tower, extract(tower, str(tmp_path)))
    start(fmu, r, fmu.setReal)
    fmu.setRealInputDerivatives([r["F_z"]], [1], [RATE])
    h = 0.05
    fmu.doStep(0.0, h)
    force = fmu.getReal([r["F_z"]])[0]
    assert force == pytest.approx(FORCE + RATE * h, rel=1e-14)
    z, vz = fmu.getReal([r["z"], r["vz"]])
    dz, dvz = fmu.getRealOutputDerivatives([r["z"], r["vz"]], [1, 1])
    assert dz == vz
    assert dvz == pytest.approx(acceleration(z, force), rel=1e-12)
    with pytest.raises(FMICallException):
        fmu.setRealInputDerivatives([r["F_z"]], [2], [1.0])
    with pytest.raises(FMICallException):
        fmu.getRealOutputDerivatives([r["z"]], [2])
    fmu.terminate()
    fmu.freeInstance()


def test_fmi3_output_derivatives(tower, tmp_path):
    from fmpy.fmi3 import FMU3Slave

    path = str(pathlib.Path(tower).with_name("SupportTower-fmi3.fmu"))
    md = read_model_description(path)
    fmu = FMU3Slave(guid=md.instantiationToken, unzipDirectory=extract(path, str(tmp_path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="t")
    fmu.instantiate()
    r = {v.name: v.valueReference for v in md.modelVariables}
    start(fmu, r, fmu.setFloat64)
    fmu.doStep(0.0, 0.05)
    z, vz = fmu.getFloat64([r["z"], r["vz"]])
    dz, dvz = fmu.getOutputDerivatives([r["z"], r["vz"]], [1, 1])
    assert dz == vz
    assert dvz == pytest.approx(acceleration(z, FORCE), rel=1e-12)
    fmu.terminate()
    fmu.freeInstance()


def test_the_wind_source_refuses_output_derivatives(tmp_path):
    path = fmu_from_env("WINDSOURCE_FMU", "WindSource.fmu")
    fmu, r = slave(path, extract(path, str(tmp_path)))
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.1)
    with pytest.raises(FMICallException):
        fmu.getRealOutputDerivatives([r["U"]], [1])
    fmu.terminate()
    fmu.freeInstance()
