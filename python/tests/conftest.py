"""Fixtures of the cadseg pytest suite.

Run from the build tree by ctest (PYTHONPATH=BUILD/python, CADSEG_BINARY =
the built `cadseg`, CADSEG_SHARED_DIR = the folder holding data/), or by
hand: PYTHONPATH=build/python python3 -m pytest -q python/tests.
CADSEG_PY_ALL=1 compares all the shared meshes with the CLI instead of the
CI subset.
"""

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]

# The CI subset: small meshes from each folder of the shared data.
CI_MESHES = [
    "synth/s30.stl",
    "real/mfcad__0-4-9-9-10-23.stl",
    "real/occt__bug33569.stl",
    "real/odri__motor_antigravity_4004_custom_shaft.stl",
    "genuine/featuretype.stl",
    "stl/trimesh__round.stl",
]


def shared_data() -> Path:
    env = os.environ.get("CADSEG_SHARED_DIR")
    for base in ([Path(env)] if env else []) + [REPO.parent / "shared"]:
        if (base / "data").is_dir():
            return base / "data"
    pytest.skip("shared data not found: set CADSEG_SHARED_DIR to the folder holding data/")


def cli_binary() -> str:
    b = os.environ.get("CADSEG_BINARY")
    if b and os.access(b, os.X_OK):
        return b
    for cand in (REPO / "build" / "cadseg", shutil.which("cadseg")):
        if cand and os.access(str(cand), os.X_OK):
            return str(cand)
    pytest.skip("the cadseg binary was not found: set CADSEG_BINARY")


def all_meshes(data: Path):
    return sorted(str(p.relative_to(data)) for p in data.rglob("*") if p.suffix.lower() == ".stl")


def parity_meshes():
    """Relative paths under data/ compared with the CLI."""
    if os.environ.get("CADSEG_PY_ALL") == "1":
        env = os.environ.get("CADSEG_SHARED_DIR")
        base = Path(env) / "data" if env else REPO.parent / "shared" / "data"
        if base.is_dir():
            return all_meshes(base)
    return CI_MESHES


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([cli_binary(), *args], check=True, capture_output=True, text=True)


@pytest.fixture(scope="session")
def data() -> Path:
    return shared_data()


@pytest.fixture(scope="session")
def cli() -> str:
    return cli_binary()


@pytest.fixture(scope="session")
def demo(tmp_path_factory) -> Path:
    """`cadseg demo --out DIR`: the built-in part and its exact ground truth."""
    out = tmp_path_factory.mktemp("demo")
    run_cli("demo", "--out", str(out))
    stls = sorted(out.glob("*.stl"))
    assert stls, "cadseg demo wrote no STL"
    return stls[0]


def box_mesh():
    """A unit cube: 8 vertices, 12 triangles, outward."""
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    f = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5],
                  [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
    return v, f
