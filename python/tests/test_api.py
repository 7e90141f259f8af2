"""cadseg's API: argument checks, parameter names, results, progress, GIL."""

import json
import threading
import time

import numpy as np
import pytest

import cadseg
from conftest import box_mesh


# ---- errors -------------------------------------------------------------

@pytest.mark.parametrize("vertices, faces, message", [
    (np.zeros((4, 2)), np.array([[0, 1, 2]]), "vertices: expected shape (n, 3), got (4, 2)"),
    (np.zeros(12), np.array([[0, 1, 2]]), "vertices: expected shape (n, 3), got (12,)"),
    (np.zeros((4, 3), dtype=np.int32), np.array([[0, 1, 2]]), "vertices: expected dtype float64 or float32"),
    (np.zeros((4, 3), dtype=np.float16), np.array([[0, 1, 2]]), "vertices: expected dtype float64 or float32"),
    (np.zeros((4, 3)), np.array([[0.0, 1.0, 2.0]]), "faces: expected an integer dtype, got float64"),
    (np.zeros((4, 3)), np.array([[0, 1]]), "faces: expected shape (n, 3), got (1, 2)"),
    (np.zeros((4, 3)), np.zeros((0, 3), dtype=np.int64), "faces: the mesh has no triangles"),
    (np.zeros((4, 3)), np.array([[0, 1, 2], [0, 4, 1]]), "faces[1, 1] = 4 is not a vertex index: vertices has 4 rows"),
    (np.zeros((4, 3)), np.array([[0, -1, 2]]), "faces[0, 1] = -1 is not a vertex index"),
    (np.array([[0, 0, 0], [1, 0, np.nan], [0, 1, 0]]), np.array([[0, 1, 2]]), "vertices[1] is not finite"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.array([[0, 1, 2]]), "vertices: expected a numpy array"),
])
def test_bad_arrays_raise_error_saying_what(vertices, faces, message):
    with pytest.raises(cadseg.Error) as e:
        cadseg.segment(vertices, faces)
    assert message in str(e.value)


def test_unknown_parameter_is_named():
    v, f = box_mesh()
    with pytest.raises(cadseg.Error, match="unknown parameter 'split_log_threshold'.*split_log_m_threshold"):
        cadseg.segment(v, f, split_log_threshold=-5)
    with pytest.raises(cadseg.Error, match="unknown parameter 'sparse.nope'"):
        cadseg.segment(v, f, params={"sparse.nope": 1})


def test_parameter_out_of_range_names_key_and_range():
    v, f = box_mesh()
    with pytest.raises(cadseg.Error, match="sparse.alpha_p"):
        cadseg.segment(v, f, sparse_alpha_p=-1.0)
    with pytest.raises(cadseg.Error, match="split.rule"):
        cadseg.segment(v, f, split_rule="fancy")
    with pytest.raises(cadseg.Error, match="parameter sparse.seed: expected None, a bool, a number or a str"):
        cadseg.segment(v, f, sparse_seed=[1])


def test_parameter_given_twice():
    v, f = box_mesh()
    with pytest.raises(cadseg.Error, match="given twice"):
        cadseg.segment(v, f, sparse_seed=2, params={"sparse.seed": 3})


def test_missing_file_error_carries_library_message(tmp_path):
    missing = tmp_path / "nope.stl"
    with pytest.raises(cadseg.Error, match="nope.stl"):
        cadseg.segment_file(missing)
    bad = tmp_path / "bad.stl"
    bad.write_text("solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zz\n")
    with pytest.raises(cadseg.Error, match="bad.stl"):
        cadseg.read_mesh(bad)


def test_cancelled_is_an_error():
    assert issubclass(cadseg.Cancelled, cadseg.Error)
    assert issubclass(cadseg.Error, Exception)


# ---- parameters ----------------------------------------------------------

def test_params_registry():
    reg = cadseg.params()
    keys = [p["key"] for p in reg]
    assert len(keys) == len(set(keys)) > 50
    for p in reg:
        assert p["key"] == f"{p['section']}.{p['name']}"
        assert p["help"] and p["range"]
    d = cadseg.defaults()
    assert d["split.rule"] == "robust"
    assert d["split.log_m_threshold"] is None
    assert d["pipeline.threads"] == 0
    assert isinstance(d["sparse.seed"], int) and isinstance(d["split.no_split"], bool)
    # The keyword form is unambiguous.
    assert len({k.replace(".", "_", 1) for k in keys}) == len(keys)


def test_keyword_and_dict_forms_agree(demo):
    a = cadseg.segment_file(demo, split_no_split=True, sparse_seed=7)
    b = cadseg.segment_file(demo, params={"split.no_split": True, "sparse_seed": 7})
    assert a.pred_text() == b.pred_text()
    assert a.stats["f_d"] == 0 and not a.dense.any()  # the parameter took effect
    assert cadseg.segment_file(demo).stats["f_d"] > 0
    rep = json.loads(a.report_json())
    assert rep["parameters"]["split"]["no_split"] is True and rep["parameters"]["sparse"]["seed"] == 7


# ---- results -------------------------------------------------------------

def test_result_fields(demo):
    r = cadseg.segment_file(demo)
    n = len(r)
    assert r.region.dtype == np.int32 and r.region.shape == (n,)
    lines = r.pred_text().splitlines()
    assert len(lines) == n
    assert [ln.split()[0] for ln in lines] == [str(x) for x in r.region]
    assert [ln.split()[1] for ln in lines] == list(r.type)
    assert r.type.dtype.kind == "U"
    regions = r.regions
    assert [g.id for g in regions] == list(range(len(regions)))
    assert sum(g.faces for g in regions) == int((r.region >= 0).sum())
    for g in regions:
        assert g.faces == len(g.face_ids)
        assert (r.region[g.face_ids] == g.id).all()
        assert (r.type[g.face_ids] == g.type).all()
        assert g.area > 0 and g.rms >= 0
        assert all(0 <= k < len(regions) and k != g.id for k in g.neighbours)
    planes = [g for g in regions if g.type == "plane"]
    assert planes and set(planes[0].params) == {"normal", "d"}
    text = repr(regions[:3])
    assert text.startswith("[Region(id=0, type=") and len(text) < 1200
    st = r.stats
    assert st["f"] == n and {"f_d", "r_s", "r_d", "n_f", "timings"} <= set(st)
    assert {"T_c", "T_s", "T_u", "T_m", "typing"} <= set(st["timings"])
    rep = json.loads(r.report_json())
    assert rep["input"]["file"] == demo.name and rep["stats"]["f"] == n
    assert len(rep["regions"]) == len(regions)


def test_arrays_equal_file_and_float32(demo):
    v, f = cadseg.read_mesh(demo)
    assert v.dtype == np.float64 and v.shape[1] == 3 and f.shape[1] == 3
    assert f.dtype.kind in "iu"
    from_file = cadseg.segment_file(demo)
    assert len(from_file) == len(f)
    ref = from_file.pred_text()
    assert cadseg.segment(v, f).pred_text() == ref
    # STL positions are float32: the float32 copy is exact, the result the same.
    assert cadseg.segment(v.astype(np.float32), f).pred_text() == ref
    for dt in (np.int32, np.uint32, np.int64, np.uint64, np.int16):
        if f.max() <= np.iinfo(dt).max:
            assert cadseg.segment(v, f.astype(dt)).pred_text() == ref
    # Non-contiguous views are read as their values.
    vv = np.asfortranarray(v)
    assert cadseg.segment(vv, np.ascontiguousarray(f[:, :])).pred_text() == ref


def test_unwelded_arrays_are_welded(demo):
    v, f = cadseg.read_mesh(demo)
    soup = v[f.reshape(-1)]  # three vertices per triangle, as an STL stores them
    faces = np.arange(len(soup)).reshape(-1, 3)
    assert cadseg.segment(soup, faces).pred_text() == cadseg.segment_file(demo).pred_text()


def test_write_matches_cli(demo, cli, tmp_path):
    import subprocess
    subprocess.run([cli, "segment", str(demo), "-o", str(tmp_path / "cli"), "--quiet", "--format", "stl,msh,3mf"],
                   check=True)
    r = cadseg.segment_file(demo)
    r.write(tmp_path / "py", formats=["stl", "msh", "3mf"])
    for ext in (".pred.txt", ".ply", ".regions.stl", ".msh", ".3mf"):
        assert (tmp_path / ("py" + ext)).read_bytes() == (tmp_path / ("cli" + ext)).read_bytes(), ext
    assert r.encode("msh") == (tmp_path / "cli.msh").read_bytes()
    assert r.encode("pred") == r.pred_text().encode()
    with pytest.raises(cadseg.Error, match="nope"):
        r.write(tmp_path / "py2", formats=["nope"])
    a = json.loads((tmp_path / "py.json").read_text())
    b = json.loads((tmp_path / "cli.json").read_text())
    a.pop("timings"), b.pop("timings")
    assert a == b
    with pytest.raises(cadseg.Error, match="does not exist"):
        r.write(tmp_path / "no" / "such")


# ---- progress and cancel -------------------------------------------------

def test_progress_reports_stages_in_order(demo):
    seen = []
    cadseg.segment_file(demo, progress=lambda s, x: seen.append((s, x)))
    assert seen and seen[0][0] == "split" and seen[-1] == ("done", 1.0)
    shares = [x for _, x in seen]
    assert shares == sorted(shares)
    assert {"split", "sparse", "typing", "done"} <= {s for s, _ in seen}


def test_progress_false_cancels(demo):
    calls = []

    def cb(stage, share):
        calls.append(stage)
        return stage != "sparse"

    with pytest.raises(cadseg.Cancelled, match="during stage 'sparse'"):
        cadseg.segment_file(demo, progress=cb)
    assert calls[-1] == "sparse" and "done" not in calls


def test_progress_exception_propagates(demo):
    def cb(stage, share):
        if stage == "sparse":
            raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        cadseg.segment_file(demo, progress=cb)


def test_ctrl_c_interrupts_segment(data):
    import _thread
    v, f = cadseg.read_mesh(data / "synth" / "s58.stl")  # about 0.3 s a call
    timer = threading.Timer(0.05, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        for _ in range(20):  # far longer than the timer, were it not interrupted
            cadseg.segment(v, f, threads=1)
    timer.join()
    assert time.perf_counter() - start < 3


# ---- GIL -----------------------------------------------------------------

def test_gil_released_during_segment(data):
    mesh = data / "synth" / "s58.stl"  # about 0.3 s a call
    v, f = cadseg.read_mesh(mesh)
    ticks = []
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    # Enough work that the call lasts well beyond a thread switch interval.
    t = threading.Thread(target=spin)
    t.start()
    time.sleep(0.02)
    start = time.perf_counter()
    for _ in range(2):
        cadseg.segment(v, f, threads=1)
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # Held GIL: the thread cannot tick inside the calls (a few ticks between
    # them at most); released, it ticks about every millisecond throughout.
    ideal = (end - start) / 0.001
    assert end - start > 0.05
    assert len(during) > 0.1 * ideal, (len(during), end - start)


# ---- split and evaluate --------------------------------------------------

def test_split_matches_cli(demo, cli, tmp_path):
    import subprocess
    subprocess.run([cli, "split", str(demo), "-o", str(tmp_path / "s")], check=True, capture_output=True)
    want = (tmp_path / "s.split.txt").read_text().split()
    v, f = cadseg.read_mesh(demo)
    s = cadseg.split(v, f)
    assert ["dense" if d else "sparse" for d in s["dense"]] == want
    assert s["dense_count"] == int(s["dense"].sum())
    assert s["log_m"].shape == (len(f),) and np.isfinite(s["threshold"])
    assert not cadseg.split(v, f, split_no_split=True)["dense"].any()


def test_evaluate_matches_cli(demo, cli, tmp_path):
    import subprocess
    gt = demo.with_suffix("").with_suffix(".gt.txt")
    assert gt.exists()
    r = cadseg.segment_file(demo)
    r.write(tmp_path / "p")
    out = subprocess.run([cli, "eval", str(gt), str(tmp_path / "p.pred.txt"), str(demo), "--json", "--by-type"],
                         check=True, capture_output=True, text=True).stdout
    want = json.loads(out)
    assert cadseg.evaluate(gt, tmp_path / "p.pred.txt", demo) == want
    assert cadseg.evaluate(gt, r, cadseg.read_mesh(demo)) == want
    ids, types = cadseg._cadseg._read_labels(str(gt), 2)
    perfect = cadseg.evaluate((ids, types), (ids, types), demo)
    assert perfect["seg_miou"] == 1.0 and perfect["type_acc"] == pytest.approx(1.0, abs=1e-12)


def test_version():
    assert cadseg.__version__.count(".") == 2
