"""cadseg.segment_file / segment give `cadseg segment`'s pred.txt byte for
byte on the shared data (the CI subset; all meshes with CADSEG_PY_ALL=1)."""

import subprocess

import pytest

import cadseg
from conftest import parity_meshes


@pytest.mark.parametrize("rel", parity_meshes())
def test_pred_equals_cli(rel, data, cli, tmp_path):
    mesh = data / rel
    subprocess.run([cli, "segment", str(mesh), "-o", str(tmp_path / "cli"), "--quiet"], check=True)
    want = (tmp_path / "cli.pred.txt").read_bytes()
    from_file = cadseg.segment_file(mesh)
    assert from_file.pred_text().encode() == want
    v, f = cadseg.read_mesh(mesh)
    assert cadseg.segment(v, f).pred_text() == from_file.pred_text()
