"""cadseg: segment CAD triangle meshes into planes, cylinders, cones, spheres,
tori and freeform regions (the C++ library's Python binding).

    >>> import cadseg
    >>> res = cadseg.segment_file("part.stl")
    >>> res.region          # per-face region id (numpy int32, -1: none)
    >>> res.type            # per-face type name, as in pred.txt
    >>> res.regions[:3]     # Region objects: type, faces, area, params, rms, ...
    >>> res.write("out/part")  # out/part.pred.txt .json .ply, as `cadseg segment`

Parameters are the library's registry (``cadseg.params()``, the same list as
``cadseg params``). Each key ``section.name`` is given either as a keyword
argument with the first '.' written '_' (``split_log_m_threshold=-6.0`` for
``split.log_m_threshold``, ``sparse_seed=3`` for ``sparse.seed``) or in a
dict under its own name (``params={"split.log_m_threshold": -6.0}``). An
unknown name raises ``cadseg.Error`` naming it. Values: bool, int, float,
str (a choice's word, e.g. ``split_rule="paper"``) or None (an optional value
unset).

Every call that segments releases the GIL while the library works. Errors
are ``cadseg.Error`` with the library's message (``cadseg.Cancelled``, its
subclass, when a progress callback cancelled).
"""

from __future__ import annotations

import difflib
import json
import os
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _cadseg
from ._cadseg import Cancelled, Error

__version__: str = _cadseg.__version__

__all__ = [
    "Cancelled",
    "Error",
    "Region",
    "Result",
    "__version__",
    "defaults",
    "evaluate",
    "params",
    "read_mesh",
    "segment",
    "segment_file",
    "split",
]

#: The default of ``max_triangles`` (the CLI's ``--max-triangles``).
MAX_TRIANGLES = 100_000_000

Progress = Callable[[str, float], Optional[bool]]

_REGISTRY: List[Dict[str, Any]] = _cadseg._params()
_KEYS = {p["key"] for p in _REGISTRY}
# Keyword form -> registry key: the first '.' written '_'.
_KWARG_KEYS = {k.replace(".", "_", 1): k for k in _KEYS}


def params() -> List[Dict[str, Any]]:
    """The parameter registry, in ``cadseg params``'s order.

    One dict per parameter: ``key`` ("section.name"), ``section``, ``name``,
    ``flag`` (the CLI option, "" if none), ``symbol`` (the paper's, "" if
    none), ``type`` ("bool", "int", "real", "optional real", "choice"),
    ``default``, ``min``, ``max``, ``min_open``, ``choices``, ``range`` (as
    text, e.g. "[0, 180] degrees"), ``unit``, ``help`` and ``in_files``
    (False: an execution setting such as threads, never in parameter files).
    """
    return [dict(p) for p in _REGISTRY]


def defaults() -> Dict[str, Any]:
    """Registry key -> default value (None for an optional value unset)."""
    return {p["key"]: p["default"] for p in _REGISTRY}


def _resolve_params(kwargs: Mapping[str, Any], extra: Optional[Mapping[str, Any]],
                    threads: Optional[int] = None) -> Dict[str, Any]:
    """Keyword arguments and the params dict -> {registry key: value}."""
    out: Dict[str, Any] = {}

    def key_of(name: str) -> str:
        if name in _KEYS:
            return name
        if name in _KWARG_KEYS:
            return _KWARG_KEYS[name]
        close = difflib.get_close_matches(name, sorted(_KEYS) + sorted(_KWARG_KEYS), n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise Error(f"unknown parameter '{name}': give a registry key as section_name=value "
                    f"(split_log_m_threshold for split.log_m_threshold) or in params={{'section.name': value}}; "
                    f"cadseg.params() lists them{hint}")

    for name, value in (extra or {}).items():
        out[key_of(str(name))] = value
    for name, value in kwargs.items():
        key = key_of(name)
        if key in out:
            raise Error(f"parameter {key} given twice (as {name}= and in params)")
        out[key] = value
    if threads is not None and "pipeline.threads" not in out:
        out["pipeline.threads"] = threads
    elif threads:
        raise Error("parameter pipeline.threads given twice (threads= and pipeline_threads= or params)")
    return out


def _region_repr_value(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, list):
        return "[" + ", ".join(_region_repr_value(x) for x in v) + "]"
    return repr(v)


@dataclass(frozen=True)
class Region:
    """One region of a segmentation: the entries of PREFIX.json's "regions".

    ``id`` (the value in ``Result.region``), ``type`` (plane, cylinder, cone,
    sphere, torus or freeform), ``faces`` (how many), ``face_ids`` (ascending
    face indices, numpy uint32), ``area`` (input units squared), ``params``
    (the fitted surface in input units, as in the JSON: plane normal, d;
    cylinder axis_point, axis_dir, radius; cone apex, axis_dir, half_angle;
    sphere center, radius; torus center, axis_dir, major, minor; {} for
    freeform), ``rms`` (RMS distance of its vertices to the fit) and
    ``neighbours`` (ids of the adjacent regions).
    """

    id: int
    type: str
    faces: int
    area: float
    params: Dict[str, Any]
    rms: float
    neighbours: List[int]
    face_ids: np.ndarray = field(repr=False, compare=False)

    def __repr__(self) -> str:
        p = ", ".join(f"{k}={_region_repr_value(v)}" for k, v in self.params.items())
        nb = self.neighbours if len(self.neighbours) <= 6 else self.neighbours[:6] + ["..."]
        return (f"Region(id={self.id}, type={self.type!r}, faces={self.faces}, area={self.area:.6g}, "
                f"rms={self.rms:.3g}, params={{{p}}}, neighbours={nb})")


class Result:
    """A segmentation (returned by ``segment`` and ``segment_file``).

    ``region``: per face region id (numpy int32; -1 = in no region).
    ``type``: per face type name (numpy str array), the second column of pred.txt.
    ``regions``: list of ``Region`` by id. ``stats``: the paper's Tables 1-2
    figures (f, f_d, r_s, r_d, n_f) and ``timings`` (T_c, T_s, T_u, T_m,
    typing, typing_passes; seconds). ``dense``: per face bool, the §3 split.
    ``warnings``: the reader's warnings (segment_file).
    """

    def __init__(self, core: Any) -> None:
        self._core = core
        self._region: Optional[np.ndarray] = None
        self._type: Optional[np.ndarray] = None
        self._regions: Optional[List[Region]] = None

    @property
    def region(self) -> np.ndarray:
        """Per face region id (int32; -1: in no region)."""
        if self._region is None:
            self._region = self._core.region()
            self._region.flags.writeable = False
        return self._region

    @property
    def type(self) -> np.ndarray:
        """Per face type name (numpy str array; "freeform" for a face in no region)."""
        if self._type is None:
            names = np.array(self._core.region_types() + ["freeform"])
            self._type = names[self.region]  # -1 picks the final "freeform"
            self._type.flags.writeable = False
        return self._type

    @property
    def regions(self) -> List[Region]:
        """The regions by id, as PREFIX.json's "regions" (with their face ids)."""
        if self._regions is None:
            rep = json.loads(self._core.report_json())
            self._regions = [Region(id=r["id"], type=r["type"], faces=r["faces"], area=r["area"],
                                    params=r["params"], rms=r["rms"], neighbours=r["neighbours"],
                                    face_ids=self._core.region_faces(r["id"])) for r in rep["regions"]]
        return self._regions

    @property
    def stats(self) -> Dict[str, Any]:
        """f, f_d, r_s, r_d, n_f (paper Tables 1-2) and timings (seconds)."""
        return self._core.stats()

    @property
    def dense(self) -> np.ndarray:
        """Per face: the §3 split put it on the dense side (bool)."""
        return self._core.dense()

    @property
    def warnings(self) -> List[str]:
        """The mesh reader's warnings (empty for segment())."""
        return list(self._core.warnings)

    def mesh(self) -> Tuple[np.ndarray, np.ndarray]:
        """(vertices float64 (N, 3), faces uint32 (M, 3)): the welded mesh segmented."""
        return self._core.mesh()

    def pred_text(self) -> str:
        """PREFIX.pred.txt's text: one "<region> <type>" line per face, as `cadseg segment` writes it."""
        return self._core.pred_text()

    def report_json(self) -> str:
        """PREFIX.json's text, as `cadseg segment` writes it (only "timings" differ between runs)."""
        return self._core.report_json()

    def write(self, prefix: Union[str, os.PathLike], formats: Sequence[str] = ()) -> None:
        """Writes PREFIX.pred.txt, PREFIX.json and PREFIX.ply (faces coloured by
        region, with int region and uchar type properties) exactly as `cadseg
        segment -o PREFIX --format F,...` does, each atomically; formats adds
        "stl" (PREFIX.regions.stl, one solid per region), "msh" (Gmsh 4.1, one
        physical surface per region) and "3mf". The folder of PREFIX must exist."""
        self._core.write(os.fspath(prefix), list(formats))

    def encode(self, format: str) -> bytes:
        """One output's bytes as `write` would write them: "pred", "ply", "stl", "msh" or "3mf"."""
        return self._core.encode(format)

    def __len__(self) -> int:
        return len(self.region)

    def __repr__(self) -> str:
        st = self._core.stats()
        return f"<cadseg.Result: {st['f']} faces ({st['f_d']} dense), {len(self._core.region_types())} regions>"


def segment(vertices: np.ndarray, faces: np.ndarray, *, progress: Optional[Progress] = None,
            threads: int = 0, weld_tolerance: float = 0.0, params: Optional[Mapping[str, Any]] = None,
            **kwargs: Any) -> Result:
    """Segments a triangle mesh given as arrays (paper §3 -> §4 -> §5, then typing).

    vertices: float64 or float32, shape (N, 3), finite. faces: any integer
    dtype, shape (M, 3), indices into vertices. The mesh is welded first as
    `cadseg segment` welds a file (weld_tolerance 0: vertices at exactly the
    same position are one; > 0: closer than that fraction of the bounding
    box's longest edge), so ``segment(*read_mesh(p))`` equals
    ``segment_file(p)``. Face order is kept: every per-face array is indexed
    by the row of ``faces``.

    progress: None or a callable ``progress(stage, share)`` (stage: "split",
    "sparse", "curvature", "meanshift", "typing", "done"; share of the whole
    run, 0..1, never decreasing), called with the GIL held, possibly from a
    worker thread. Returning False (any false value but None) cancels: the
    call raises cadseg.Cancelled. An exception it raises cancels and is raised.
    Ctrl-C (KeyboardInterrupt) stops the call at its next progress point too,
    with or without a callback.

    threads: worker threads (0 = all cores); the result is the same for any count.
    params / keyword arguments: registry parameters (see the module's doc).
    Raises cadseg.Error on bad arrays or parameters.
    """
    p = _resolve_params(kwargs, params, threads)
    return Result(_cadseg._segment(vertices, faces, progress, float(weld_tolerance), p))


def segment_file(path: Union[str, os.PathLike], *, progress: Optional[Progress] = None, threads: int = 0,
                 weld_tolerance: float = 0.0, max_triangles: int = MAX_TRIANGLES,
                 params: Optional[Mapping[str, Any]] = None, **kwargs: Any) -> Result:
    """Reads a mesh (STL binary or ASCII, OBJ, PLY, OFF) with the library's
    reader and segments it exactly as `cadseg segment PATH` does: the same
    pred.txt byte for byte. Arguments as segment(); max_triangles refuses
    larger inputs (the CLI's --max-triangles). Raises cadseg.Error on an
    unreadable file (the reader's message names the file and the line)."""
    p = _resolve_params(kwargs, params, threads)
    return Result(_cadseg._segment_file(os.fspath(path), progress, float(weld_tolerance), int(max_triangles), p))


def read_mesh(path: Union[str, os.PathLike], *, weld_tolerance: float = 0.0,
              max_triangles: int = MAX_TRIANGLES) -> Tuple[np.ndarray, np.ndarray]:
    """Reads a mesh with the library's reader and welds it as the CLI does.

    Returns (vertices float64 (N, 3), faces uint32 (M, 3)), faces in the
    file's order. The reader's warnings go to Python's warnings module."""
    v, f, warns = _cadseg._read_mesh(os.fspath(path), float(weld_tolerance), int(max_triangles))
    if warns:
        import warnings
        for w in warns:
            warnings.warn(f"cadseg: {w}", stacklevel=2)
    return v, f


def split(vertices: np.ndarray, faces: np.ndarray, *, weld_tolerance: float = 0.0,
          params: Optional[Mapping[str, Any]] = None, **kwargs: Any) -> Dict[str, Any]:
    """The paper's §3 sparse/dense split alone (what `cadseg split` computes).

    Arrays and welding as segment(); only split.* parameters matter (others
    are accepted and checked). Returns a dict: ``dense`` (per face bool),
    ``log_m`` (per face natural log of m = area x edge ratio on the scaled
    mesh; degenerate faces -1000), ``threshold`` (dense iff log m below it),
    ``dense_count``, ``flat_sparse`` (faces the flat-neighbourhood test made
    sparse), ``tiny``, ``degenerate`` and ``doubly_curved`` (face ids)."""
    p = _resolve_params(kwargs, params)
    return _cadseg._split(vertices, faces, float(weld_tolerance), p)


Labels = Union[str, os.PathLike, Tuple[Sequence[int], Sequence[str]], Result]
MeshArg = Union[str, os.PathLike, Tuple[np.ndarray, np.ndarray]]


def _labels(x: Labels, min_columns: int, what: str) -> Tuple[np.ndarray, List[str]]:
    if isinstance(x, Result):
        return x.region.astype(np.int64), [str(t) for t in x.type]
    if isinstance(x, (str, os.PathLike)):
        return _cadseg._read_labels(os.fspath(x), min_columns)
    if isinstance(x, tuple) and len(x) == 2:
        ids, types = x
        return np.asarray(ids, dtype=np.int64), [str(t) for t in types]
    raise Error(f"evaluate: {what} must be a label file path, an (ids, types) pair"
                f"{' or a cadseg.Result' if what == 'pred' else ''}")


def evaluate(gt: Labels, pred: Labels, mesh: MeshArg, *,
             max_triangles: int = MAX_TRIANGLES) -> Dict[str, Any]:
    """The scores of `cadseg eval GT PRED MESH --json --by-type`
    (../shared/data/README.md; the same figures as tools/score.py).

    gt: a NAME.gt.txt path or (segment ids, type names). pred: a pred.txt
    path, (region ids, type names) or a cadseg.Result. mesh: the mesh path
    (areas from the corners as read) or (vertices, faces) arrays. Returns
    seg_miou, recall80, precision80, type_acc, rand_index, n_gt, n_pred,
    seg_miou_area, unassigned_area, total_area, triangles and by_type
    ({type: {segments, best_iou_sum, mean_best_iou}})."""
    gt_ids, gt_types = _labels(gt, 2, "gt")
    pred_ids, pred_types = _labels(pred, 1, "pred")
    if isinstance(mesh, (str, os.PathLike)):
        areas = _cadseg._scorer_areas_file(os.fspath(mesh), int(max_triangles))
    elif isinstance(mesh, tuple) and len(mesh) == 2:
        areas = _cadseg._scorer_areas(mesh[0], mesh[1])
    else:
        raise Error("evaluate: mesh must be a mesh file path or a (vertices, faces) pair")
    return _cadseg._score(gt_ids, gt_types, pred_ids, pred_types, areas)
