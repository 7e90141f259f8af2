# Type stubs of the package cadseg (see __init__.py for the documentation).
import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
MAX_TRIANGLES: int

Progress = Callable[[str, float], Optional[bool]]
PathLike = Union[str, os.PathLike[str]]
ParamValue = Union[None, bool, int, float, str]

class Error(Exception):
    """A cadseg error; str(e) is the library's message."""

class Cancelled(Error):
    """The progress callback returned False."""

class Region:
    # Fields as in PREFIX.json's "regions", plus the face ids.
    id: int
    type: str
    faces: int
    face_ids: npt.NDArray[np.uint32]
    area: float
    rms: float
    params: Dict[str, Any]
    neighbours: List[int]
    def __init__(self, id: int, type: str, faces: int, area: float, params: Dict[str, Any], rms: float,
                 neighbours: List[int], face_ids: npt.NDArray[np.uint32]) -> None: ...

class Result:
    @property
    def region(self) -> npt.NDArray[np.int32]: ...
    @property
    def type(self) -> npt.NDArray[np.str_]: ...
    @property
    def regions(self) -> List[Region]: ...
    @property
    def stats(self) -> Dict[str, Any]: ...
    @property
    def dense(self) -> npt.NDArray[np.bool_]: ...
    @property
    def warnings(self) -> List[str]: ...
    def mesh(self) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.uint32]]: ...
    def pred_text(self) -> str: ...
    def report_json(self) -> str: ...
    def write(self, prefix: PathLike, formats: Sequence[str] = ...) -> None: ...
    def encode(self, format: str) -> bytes: ...
    def __len__(self) -> int: ...

def params() -> List[Dict[str, Any]]: ...
def defaults() -> Dict[str, ParamValue]: ...
def segment(vertices: npt.ArrayLike, faces: npt.ArrayLike, *, progress: Optional[Progress] = ..., threads: int = ...,
            weld_tolerance: float = ..., params: Optional[Mapping[str, ParamValue]] = ...,
            **kwargs: ParamValue) -> Result: ...
def segment_file(path: PathLike, *, progress: Optional[Progress] = ..., threads: int = ...,
                 weld_tolerance: float = ..., max_triangles: int = ...,
                 params: Optional[Mapping[str, ParamValue]] = ..., **kwargs: ParamValue) -> Result: ...
def read_mesh(path: PathLike, *, weld_tolerance: float = ...,
              max_triangles: int = ...) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.uint32]]: ...
def split(vertices: npt.ArrayLike, faces: npt.ArrayLike, *, weld_tolerance: float = ...,
          params: Optional[Mapping[str, ParamValue]] = ..., **kwargs: ParamValue) -> Dict[str, Any]: ...

Labels = Union[PathLike, Tuple[Sequence[int], Sequence[str]], Result]
MeshArg = Union[PathLike, Tuple[npt.ArrayLike, npt.ArrayLike]]

def evaluate(gt: Labels, pred: Labels, mesh: MeshArg, *, max_triangles: int = ...) -> Dict[str, Any]: ...
def _resolve_params(kwargs: Mapping[str, Any], extra: Optional[Mapping[str, Any]],
                    threads: Optional[int] = ...) -> Dict[str, Any]: ...
