// The Python module's conversions between numpy arrays / Python values and
// the library's types (shared by module.cpp and segment.cpp).
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "cadseg/mesh.h"
#include "cadseg/pipeline.h"
#include "cadseg/progress.h"

namespace cadseg::py_bind {

namespace py = pybind11;

// vertices: float64 or float32, shape (N, 3), finite; faces: any integer
// dtype, shape (M, 3), M >= 1, every entry in [0, N). Throws cadseg::Error
// naming the argument, the offending row and what is expected. Not welded.
Mesh meshFromArrays(const py::handle& vertices, const py::handle& faces);

// Welds as the CLI does (cadseg/weld.h; tolerance 0 = exact position match).
Mesh weldMesh(const Mesh& m, double tolerance);

// (vertices float64 (N, 3), faces uint32 (M, 3)) copies of the mesh.
py::tuple meshToArrays(const Mesh& m);

// Registry key ("section.name") -> Python value (None, bool, int, float,
// str) applied with setParam over the defaults, then validate(). Throws
// cadseg::Error naming an unknown key or a bad value.
PipelineParams paramsFromDict(const py::dict& values);

// A Progress calling `callback(stage, share)` with the GIL held. A return of
// None or a true value goes on; a false one cancels. An exception raised by
// the callback cancels too and is kept in `*raised` so the caller can raise
// it instead of cadseg.Cancelled. A pending signal (Ctrl-C: KeyboardInterrupt)
// cancels the same way; with callback None that is all it does.
Progress progressFrom(const py::object& callback, std::shared_ptr<py::error_already_set>* raised);

// Copies of a vector into a fresh 1-D numpy array.
template <class T>
py::array_t<T> toNumpy(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace cadseg::py_bind
