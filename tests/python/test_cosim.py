"""The FMUs in masters nobody here wrote: libcosim (libcosimpy) and fmpy's SSP master, on the
tower-cable SSP example (examples/tower_cable), compared with each other and with a reference
Jacobi master on fmpy's FMU2Slave using the same wiring."""
import math
import pathlib
import sys
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.ssp.ssd import read_ssd, validate_tree
from lxml import etree

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "tower_cable"))
import cosim  # noqa: E402

STOP = 10.0


@pytest.fixture(scope="module")
def fmu_dir(fmu_path):
    d = pathlib.Path(fmu_path).parent
    for name in ["IcedSection.fmu", "WindSource.fmu", "SupportTower.fmu"]:
        if not (d / name).exists():
            pytest.fail(f"{d / name} not found: build the FMUs with `make fmu`")
    return d


@pytest.fixture(scope="module")
def ssp(fmu_dir, tmp_path_factory):
    return cosim.build_ssp(fmu_dir, tmp_path_factory.mktemp("ssp") / "tower_cable.ssp")


@pytest.fixture(scope="module")
def runs(fmu_dir, ssp):
    return {
        "libcosim": cosim.run_libcosim_ssp(ssp, stop=STOP),
        "fmpy_ssp": cosim.run_fmpy_ssp(ssp, stop=STOP),
        "reference_libcosim_init": cosim.run_reference(fmu_dir, stop=STOP, init="libcosim"),
        "reference_zero_init": cosim.run_reference(fmu_dir, stop=STOP, init="zero"),
    }


def test_ssp_package_is_valid(ssp):
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
        assert {"SystemStructure.ssd", "resources/IcedSection.fmu", "resources/WindSource.fmu",
                "resources/SupportTower.fmu", "resources/section.ssv"} <= names
        for ssv in [n for n in names if n.endswith(".ssv")]:
            validate_tree(etree.fromstring(z.read(ssv)), "SystemStructureParameterValues.xsd")
    ssd = read_ssd(ssp)  # validates SystemStructure.ssd against the SSP 1.0 schema
    assert {c.name for c in ssd.system.elements} == {"wind", "section", "tower"}


def test_section_alone_in_libcosim_driven_by_the_manipulator_matches_fmpy(fmu_path):
    start = {"psi": math.radians(42.0), "y0": 0.01}
    ramp = lambda t: 5.0 + t  # noqa: E731
    lib = cosim.run_libcosim_single(fmu_path, ramp, start, stop=STOP)
    signal = np.array([(0.0, 5.0), (STOP, 5.0 + STOP)], dtype=[("time", float), ("U", float)])
    ref = simulate_fmu(fmu_path, stop_time=STOP, output_interval=cosim.STEP, input=signal,
                       start_values=start, output=["x", "y", "theta"])
    assert len(lib["time"]) == round(STOP / cosim.STEP)
    for name in ["x", "y", "theta"]:
        expected = np.interp(lib["time"], ref["time"], ref[name])
        assert np.max(np.abs(lib[name] - expected)) < 1e-12 * np.ptp(expected), name


@pytest.mark.parametrize("signal", ["section.y", "section.theta", "tower.y", "wind.U"])
def test_libcosim_ssp_run_matches_the_reference_master(runs, signal):
    # Same Jacobi scheme and initialisation: agreement to round-off.
    assert cosim.max_difference(runs["reference_libcosim_init"], runs["libcosim"], signal) < 1e-9


@pytest.mark.parametrize("signal", ["section.y", "section.theta", "tower.y", "wind.U"])
def test_fmpy_ssp_run_matches_the_reference_master(runs, signal):
    # fmpy.ssp starts all connectors at 0 (no initialisation transfer); so does this reference.
    assert cosim.max_difference(runs["reference_zero_init"], runs["fmpy_ssp"], signal) < 1e-9


@pytest.mark.parametrize("signal,tolerance", [("section.y", 0.05), ("tower.y", 0.05),
                                              ("section.theta", 0.08), ("wind.U", 1e-9)])
def test_libcosim_and_fmpy_ssp_agree_within_the_initialisation_difference(runs, signal, tolerance):
    # The masters differ only in the first step (inputs 0 in fmpy.ssp, propagated in libcosim).
    assert cosim.max_difference(runs["libcosim"], runs["fmpy_ssp"], signal) < tolerance


def test_the_support_moves_and_its_motion_feeds_back_into_the_section(runs, fmu_dir):
    coupled = runs["reference_libcosim_init"]
    rigid = cosim.run_reference(fmu_dir, stop=STOP, init="libcosim", rigid_support=True)
    assert np.ptp(coupled["tower.y"]) > 1e-3  # the tower top moves by millimetres
    # Closing the loop changes the section's motion by more than a few percent of its range.
    assert cosim.max_difference(coupled, rigid, "section.y") > 0.03
    # The wind is the same in both runs: the difference is the support's feedback.
    assert cosim.max_difference(coupled, rigid, "wind.U") == 0.0
