import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_path():
    path = pathlib.Path(os.environ.get("ICEDSECTION_FMU", ROOT / "out" / "IcedSection.fmu"))
    if not path.exists():
        pytest.fail(f"{path} not found: build it with `make fmu` (or set ICEDSECTION_FMU)")
    return str(path)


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
