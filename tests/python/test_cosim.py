"""The FMUs in masters nobody here wrote: libcosim (libcosimpy) and fmpy's SSP master, on the SSP
examples (examples/tower_cable: wind -> section <-> tower; examples/tower_line: wind -> span <->
towers A and B), compared with each other and with a reference Jacobi master on fmpy's FMU2Slave
using the same wiring (examples/cosim.py)."""
import math
import pathlib
import sys
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.ssp.ssd import read_ssd, validate_tree
from lxml import etree
from conftest import fmu_folder

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import cosim  # noqa: E402

# Simulated time of the agreement runs per example (a few seconds at the examples' 10 ms step).
STOP = {"tower_cable": 10.0, "tower_line": 5.0}
FMUS = ["IcedSection.fmu", "WindSource.fmu", "SupportTower.fmu", "CableSpan.fmu"]


@pytest.fixture(scope="module")
def fmu_dir(fmu_path):
    return fmu_folder(fmu_path, FMUS)


@pytest.fixture(scope="module", params=sorted(STOP))
def example(request):
    return cosim.Example(ROOT / "examples" / request.param)


@pytest.fixture(scope="module")
def ssp(example, fmu_dir, tmp_path_factory):
    return example.build_ssp(fmu_dir, tmp_path_factory.mktemp("ssp") / f"{example.name}.ssp")


@pytest.fixture(scope="module")
def runs(example, fmu_dir, ssp):
    stop = STOP[example.name]
    return {
        "libcosim": example.run_libcosim(ssp, stop=stop),
        "ecos": example.run_ecos(ssp, stop=stop),
        "fmpy_ssp": example.run_fmpy_ssp(ssp, stop=stop),
        "reference_libcosim_init": example.run_reference(fmu_dir, stop=stop, init="libcosim"),
        "reference_zero_init": example.run_reference(fmu_dir, stop=stop, init="zero"),
    }


def signals(example):
    return example.config["compare"] + ["wind.U"]


def test_both_examples_are_found():
    assert cosim.examples() == sorted(STOP)


def test_ssp_package_is_valid(example, ssp):
    with zipfile.ZipFile(ssp) as z:
        names = z.namelist()
        assert len(names) == len(set(names)), "no duplicate archive members"
        expected = {"SystemStructure.ssd"} | {f"resources/{f}" for f, _ in
                                               example.components.values()}
        expected |= {f"resources/{s}" for _, s in example.components.values()}
        assert set(names) == expected
        for ssv in [n for n in names if n.endswith(".ssv")]:
            validate_tree(etree.fromstring(z.read(ssv)), "SystemStructureParameterValues.xsd")
    ssd = read_ssd(ssp)  # validates SystemStructure.ssd against the SSP 1.0 schema
    assert {c.name for c in ssd.system.elements} == set(example.components)


def test_tower_line_wiring_closes_both_loops():
    ex = cosim.Example(ROOT / "examples" / "tower_line")
    wires = {(a, av, b, bv) for a, av, b, bv in ex.connections}
    assert ("wind", "U", "span", "U") in wires
    for end in "AB":
        for d in "XYZ":
            assert ("span", f"F_{end}_{d}", f"tower_{end}", f"F_{d.lower()}") in wires
            assert (f"tower_{end}", d.lower(), "span", f"{d}_{end}") in wires
            assert (f"tower_{end}", f"v{d.lower()}", "span", f"v{d}_{end}") in wires
    assert len(wires) == 2 + 2 * 9  # wind U and psi, per end 3 forces + 6 motions


def test_section_alone_in_libcosim_driven_by_the_manipulator_matches_fmpy(fmu_path):
    start = {"psi": math.radians(42.0), "y0": 0.01}
    ramp = lambda t: 5.0 + t  # noqa: E731
    step, stop = 0.01, 10.0
    lib = cosim.run_libcosim_single(fmu_path, ramp, start, step=step, stop=stop)
    signal = np.array([(0.0, 5.0), (stop, 5.0 + stop)], dtype=[("time", float), ("U", float)])
    ref = simulate_fmu(fmu_path, stop_time=stop, output_interval=step, input=signal,
                       start_values=start, output=["x", "y", "theta"])
    assert len(lib["time"]) == round(stop / step)
    for name in ["x", "y", "theta"]:
        expected = np.interp(lib["time"], ref["time"], ref[name])
        assert np.max(np.abs(lib[name] - expected)) < 1e-12 * np.ptp(expected), name


def test_libcosim_ssp_run_matches_the_reference_master(example, runs):
    # Same Jacobi scheme and initialisation: agreement to round-off (measured <= 2e-13).
    for signal in signals(example):
        d = cosim.max_difference(runs["reference_libcosim_init"], runs["libcosim"], signal)
        assert d < 1e-11, (signal, d)


def test_ecos_applies_the_one_parameter_set_to_every_component(example, runs):
    # A second SSP master (ecos, via ecospy) with parameter_set="default", the one name every SSV
    # has: it agrees with libcosim (same initialisation), measured <= 7e-13 of each signal's range
    # except the tower-line span's in_plane_2 (3.3e-4) and F_A_Z (1.9e-5); an unapplied SSV would differ
    # by 1e-2 to 0.5 (the zero-started run shows such differences).
    for signal in signals(example):
        d = cosim.max_difference(runs["libcosim"], runs["ecos"], signal)
        assert d < 1e-3, (signal, d)


def test_fmpy_ssp_run_matches_the_reference_master(example, runs):
    # fmpy.ssp starts all connectors at 0 (no initialisation transfer); so does this reference.
    for signal in signals(example):
        d = cosim.max_difference(runs["reference_zero_init"], runs["fmpy_ssp"], signal)
        assert d < 1e-11, (signal, d)


def test_the_initialisation_difference_between_libcosim_and_fmpy_ssp_shows(example, runs):
    # fmpy.ssp's zero start is a real difference (the tower-line towers lose the span's weight
    # for one step, the section sees a still support): more than 1 % of each state's range.
    assert cosim.max_difference(runs["libcosim"], runs["fmpy_ssp"], "wind.U") < 1e-11
    for signal in example.config["compare"]:
        assert cosim.max_difference(runs["libcosim"], runs["fmpy_ssp"], signal) > 0.01, signal


def test_the_support_moves_and_its_motion_feeds_back_into_the_section(fmu_dir):
    ex = cosim.Example(ROOT / "examples" / "tower_cable")
    coupled = ex.run_reference(fmu_dir, stop=10.0)
    rigid = ex.run_reference(fmu_dir, stop=10.0, without=[("tower", "section")])
    assert np.ptp(coupled["tower.y"]) > 1e-3  # the tower top moves by millimetres
    # Closing the loop changes the section's motion by more than a few percent of its range.
    assert cosim.max_difference(coupled, rigid, "section.y") > 0.03
    # The wind is the same in both runs: the difference is the support's feedback.
    assert cosim.max_difference(coupled, rigid, "wind.U") == 0.0


def _parameter(example, component, name):
    return next(v for n, _, v in example.parameters(component) if n == name)


def test_tower_tops_carry_half_the_span_weight_at_their_static_deflection(fmu_dir):
    """Still air, no initial galloping perturbation: the towers start at x0, z0 of their SSVs and
    stay there; z0 = -(weight/2)/(M omega_z^2) and the end forces balance the weight."""
    ex = cosim.Example(ROOT / "examples" / "tower_line")
    still = ex.run_reference(fmu_dir, stop=5.0, overrides={  # wind mode 0: constant
        "wind": {"mode": 0, "U_mean": 0.0}, "span": {"q_in1_0": 0.0}})
    from fmpy import read_model_description

    start = {v.name: v.start for v in read_model_description(
        str(fmu_dir / "CableSpan.fmu")).modelVariables}
    weight = float(start["m"]) * float(start["g"]) * float(start["L"])
    total = still["span.F_A_Z"] + still["span.F_B_Z"]
    assert abs(np.mean(total) + weight) < 1e-4 * weight
    for end in "AB":
        tower = f"tower_{end}"
        m, f_z = _parameter(ex, tower, "M"), _parameter(ex, tower, "f_z")
        z_static = -(weight / 2) / (m * (2 * math.pi * f_z) ** 2)
        assert -3e-3 < z_static < -2e-3  # a few millimetres: the towers are stiff
        z = still[f"{tower}.z"]
        assert abs(np.mean(z) - z_static) < 1e-4 * abs(z_static), (end, np.mean(z), z_static)
        assert np.max(np.abs(z - z_static)) < 0.01 * abs(z_static), end
        assert _parameter(ex, tower, "z0") == pytest.approx(z_static, rel=1e-4)
        x0 = _parameter(ex, tower, "x0")
        assert np.max(np.abs(still[f"{tower}.x"] - x0)) < 0.01 * abs(x0), end
    # The towers lean in under the cable's horizontal tension (A towards +X, B towards -X).
    assert _parameter(ex, "tower_A", "x0") > 0 > _parameter(ex, "tower_B", "x0")


def test_the_span_gallops_between_the_towers(fmu_dir, tmp_path):
    ex = cosim.Example(ROOT / "examples" / "tower_line")
    ssp = ex.build_ssp(fmu_dir, tmp_path / "tower_line.ssp")
    run = ex.run_libcosim(ssp, stop=40.0)
    t, q = run["time"], run["span.q_in_1"]

    def amplitude(a, b):
        window = (t >= a) & (t < b)
        return np.ptp(q[window]) / 2

    early, late = amplitude(5.0, 10.0), amplitude(35.0, 40.0)
    assert late > 2.5 * early > 0.1, (early, late)  # growth of the first in-plane mode
    # The towers feel it: the vertical end force swings by more than a third of the static
    # weight share (1766 N) ...
    assert np.ptp(run["span.F_A_Z"][t > 30.0]) > 600.0
    assert np.ptp(run["tower_A.z"][t > 30.0]) > 0.3 * 2.485e-3
    # ... and their motion feeds back: with the towers held still the span moves differently.
    rigid = ex.run_reference(fmu_dir, stop=40.0,
                             without=[("tower_A", "span"), ("tower_B", "span")])
    assert cosim.max_difference(run, rigid, "span.q_in_1") > 0.01


def test_one_parameter_set_name_and_no_unused_namespaces(example):
    # Masters that apply one named parameter set (ecos) must find it in every component's SSV.
    names = {cosim.ET.parse(f).getroot().get("name") for f in example.folder.glob("*.ssv")}
    assert names == {"default"}, names
    text = (example.folder / "SystemStructure.ssd").read_text()
    assert "xmlns:osp" not in text


def test_every_connector_unit_is_defined_in_the_ssd(example):
    # SSP 1.0: a connector's unit must name an ssd:Unit of the file (the XSD does not check it).
    root = cosim.ET.parse(example.folder / "SystemStructure.ssd").getroot()
    defined = {u.get("name") for u in root.iterfind("ssd:Units/ssc:Unit", cosim.NS)}
    used = {r.get("unit") for r in root.iterfind(".//ssd:Connector/ssc:Real", cosim.NS)}
    assert used and used <= defined, used - defined
