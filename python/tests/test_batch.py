"""python -m cadseg.batch: the library's batch parts over Dask give the same
JSONL as `cadseg batch` (order and seconds aside)."""

import json
import os
import shutil
import subprocess

import pytest

import cadseg
from cadseg import batch

pytestmark = pytest.mark.skipif(not getattr(cadseg._cadseg, "_have_batch", False),
                                reason="built without cadseg/batch.h")

PARTS = ["synth/s30", "real/mfcad__0-4-9-9-10-23", "genuine/featuretype"]


@pytest.fixture(scope="module")
def inputs(data, tmp_path_factory):
    """3 shared meshes with their ground truth beside them, and one bad file."""
    root = tmp_path_factory.mktemp("batch_in")
    for rel in PARTS:
        (root / os.path.dirname(rel)).mkdir(exist_ok=True)
        for ext in (".stl", ".gt.txt"):
            if (data / (rel + ext)).exists():
                shutil.copyfile(data / (rel + ext), root / (rel + ext))
    (root / "bad.stl").write_text("solid broken\n facet normal 0 0 1\n")
    return root


def normalized(lines):
    rows = [json.loads(ln) for ln in lines]
    for r in rows:
        r.pop("seconds", None)
    return sorted(rows, key=lambda r: r["part"])


def read_jsonl(path):
    return path.read_text().splitlines()


def test_dask_equals_cadseg_batch(inputs, cli, tmp_path):
    distributed = pytest.importorskip("distributed")
    subprocess.run([cli, "batch", str(inputs), "-o", str(tmp_path / "cli"), "--jobs", "2", "--quiet"], check=True)
    want = read_jsonl(tmp_path / "cli" / "batch.jsonl")
    assert len(want) == len(PARTS) + 1
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        got = batch.run_batch(str(inputs), str(tmp_path / "dask"), client=client)
    assert read_jsonl(tmp_path / "dask" / "batch.jsonl") == got
    assert normalized(got) == normalized(want)
    rows = {r["part"]: r for r in normalized(got)}
    assert rows["bad"]["status"] == "error" and rows["bad"]["error"]
    assert sum(r["status"] == "ok" for r in rows.values()) == len(PARTS)
    assert sum(r["scores"] is not None for r in rows.values()) == len(PARTS)  # each has a .gt.txt
    for name in ("synth.s30", "genuine.featuretype"):
        assert (tmp_path / "dask" / f"{name}.pred.txt").read_bytes() == \
            (tmp_path / "cli" / f"{name}.pred.txt").read_bytes()


def test_rerun_skips_done_parts(inputs, tmp_path):
    out = tmp_path / "local"
    first = batch.run_batch(str(inputs), str(out))
    stamps = {p.name: p.stat().st_mtime_ns for p in out.glob("*.line.json")}
    assert len(stamps) == len(PARTS) + 1
    os.remove(out / "synth.s30.line.json")
    again = batch.run_batch(str(inputs), str(out))
    assert normalized(again) == normalized(first)
    for p in out.glob("*.line.json"):
        if p.name != "synth.s30.line.json":
            assert p.stat().st_mtime_ns == stamps[p.name], p.name
    assert batch.main([str(inputs), "-o", str(out), "--quiet"]) == 0


def test_module_cli_local_cluster(inputs, cli, tmp_path):
    """python -m cadseg.batch --local-cluster 2 (the command line itself)."""
    import sys
    subprocess.run([cli, "batch", str(inputs), "-o", str(tmp_path / "cli"), "--jobs", "2", "--quiet"], check=True)
    subprocess.run([sys.executable, "-m", "cadseg.batch", str(inputs), "-o", str(tmp_path / "dask"),
                    "--local-cluster", "2", "--quiet"], check=True, capture_output=True)
    assert normalized(read_jsonl(tmp_path / "dask" / "batch.jsonl")) == \
        normalized(read_jsonl(tmp_path / "cli" / "batch.jsonl"))


def test_cli_errors(inputs, tmp_path):
    assert batch.main([str(tmp_path / "missing"), "-o", str(tmp_path / "o"), "--quiet"]) == 2
    # A bad parameter fails before any part runs.
    assert batch.main([str(inputs), "-o", str(tmp_path / "o2"), "--set", "sparse.alpha_p=-1", "--quiet"]) == 2
    assert not list((tmp_path / "o2").glob("*.line.json"))
    with pytest.raises(cadseg.Error, match="unknown parameter 'sparse.nope'"):
        batch.run_batch(str(inputs), str(tmp_path / "o3"), params={"sparse.nope": 1})
