// numpy arrays and Python values <-> cadseg types (convert.h).
#include "convert.h"

#include <cmath>
#include <memory>

#include "cadseg/error.h"
#include "cadseg/params.h"
#include "cadseg/weld.h"

namespace cadseg::py_bind {

namespace {

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtypeText(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

py::array asArray(const py::handle& h, const char* what) {
  if (!py::isinstance<py::array>(h))
    throw Error(std::string(what) + ": expected a numpy array (numpy.asarray(...)), got " +
                py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>());
  return py::reinterpret_borrow<py::array>(h);
}

void requireRows3(const py::array& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw Error(std::string(what) + ": expected shape (n, 3), got " + shapeText(a));
}

}  // namespace

Mesh meshFromArrays(const py::handle& vertices_h, const py::handle& faces_h) {
  const py::array v = asArray(vertices_h, "vertices");
  const py::array f = asArray(faces_h, "faces");
  requireRows3(v, "vertices");
  requireRows3(f, "faces");
  const char vk = v.dtype().kind();
  if (vk != 'f' || (v.itemsize() != 4 && v.itemsize() != 8))
    throw Error("vertices: expected dtype float64 or float32, got " + dtypeText(v));
  const char fk = f.dtype().kind();
  if (fk != 'i' && fk != 'u') throw Error("faces: expected an integer dtype, got " + dtypeText(f));
  if (f.shape(0) == 0) throw Error("faces: the mesh has no triangles (shape " + shapeText(f) + ")");
  constexpr int Dense = py::array::c_style;
  const auto vd = py::array_t<double, Dense | py::array::forcecast>::ensure(v);
  const auto fd = py::array_t<int64_t, Dense | py::array::forcecast>::ensure(f);
  if (!vd || !fd) throw py::error_already_set();
  const size_t n = static_cast<size_t>(v.shape(0)), m = static_cast<size_t>(f.shape(0));
  Mesh mesh;
  mesh.positions.resize(n);
  const double* pv = vd.data();
  for (size_t i = 0; i < n; ++i) {
    const double x = pv[3 * i], y = pv[3 * i + 1], z = pv[3 * i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Error("vertices[" + std::to_string(i) + "] is not finite; every coordinate must be a finite number");
    mesh.positions[i] = Vec3(x, y, z);
  }
  mesh.triangles.resize(m);
  const int64_t* pf = fd.data();
  for (size_t t = 0; t < m; ++t)
    for (int c = 0; c < 3; ++c) {
      const int64_t id = pf[3 * t + c];
      if (id < 0 || static_cast<uint64_t>(id) >= n)
        throw Error("faces[" + std::to_string(t) + ", " + std::to_string(c) + "] = " + std::to_string(id) +
                    " is not a vertex index: vertices has " + std::to_string(n) + " rows (0.." +
                    std::to_string(static_cast<int64_t>(n) - 1) + ")");
      mesh.triangles[t][c] = static_cast<uint32_t>(id);
    }
  return mesh;
}

Mesh weldMesh(const Mesh& m, double tolerance) {
  WeldParams wp;
  wp.tolerance = tolerance;
  return weld(m, wp).mesh;
}

py::tuple meshToArrays(const Mesh& m) {
  py::array_t<double> v({static_cast<py::ssize_t>(m.numVertices()), py::ssize_t(3)});
  double* pv = v.mutable_data();
  for (size_t i = 0; i < m.numVertices(); ++i) {
    pv[3 * i] = m.positions[i].x;
    pv[3 * i + 1] = m.positions[i].y;
    pv[3 * i + 2] = m.positions[i].z;
  }
  py::array_t<uint32_t> f({static_cast<py::ssize_t>(m.numFaces()), py::ssize_t(3)});
  uint32_t* pf = f.mutable_data();
  for (size_t t = 0; t < m.numFaces(); ++t)
    for (int c = 0; c < 3; ++c) pf[3 * t + c] = m.triangles[t][c];
  return py::make_tuple(v, f);
}

namespace {

// A Python value as the text setParam reads.
std::string paramText(const std::string& key, const py::handle& v) {
  if (v.is_none()) return "none";
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  // numpy scalars too: anything with __index__ is an integer, __float__ a real.
  if (py::hasattr(v, "__index__")) return py::str(py::int_(py::reinterpret_borrow<py::object>(v)));
  if (py::hasattr(v, "__float__")) return py::repr(py::float_(py::reinterpret_borrow<py::object>(v)));
  throw Error("parameter " + key + ": expected None, a bool, a number or a str, got " +
              py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>());
}

}  // namespace

PipelineParams paramsFromDict(const py::dict& values) {
  PipelineParams p;
  for (const auto& [k, v] : values) {
    const std::string key = py::str(k).cast<std::string>();
    findParam(key);  // unknown keys: an Error naming them
    setParam(p, key, paramText(key, v));
  }
  validate(p);
  return p;
}

Progress progressFrom(const py::object& callback, std::shared_ptr<py::error_already_set>* raised) {
  // The callable is kept alive by the caller's frame for the whole call.
  PyObject* cb = callback.is_none() ? nullptr : callback.ptr();
  return [cb, raised](std::string_view stage, double share) -> bool {
    py::gil_scoped_acquire gil;
    if (*raised) return false;
    try {
      // Ctrl-C (on the main thread; elsewhere this does nothing) cancels too.
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!cb) return true;
      const py::object r = py::reinterpret_borrow<py::object>(cb)(py::str(stage.data(), stage.size()), share);
      if (r.is_none()) return true;
      const int go = PyObject_IsTrue(r.ptr());
      if (go < 0) throw py::error_already_set();
      return go != 0;
    } catch (py::error_already_set& e) {
      *raised = std::make_shared<py::error_already_set>(std::move(e));
      return false;
    }
  };
}

}  // namespace cadseg::py_bind
