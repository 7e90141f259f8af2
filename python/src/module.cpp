// The compiled part of the Python package `cadseg` (cadseg._cadseg). The
// public API, its docstrings and the parameter-name rule live in
// python/cadseg/__init__.py; this file binds the library and nothing more.
#include <pybind11/stl.h>

#include <cmath>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/eval.h"
#include "cadseg/io.h"
#include "cadseg/params.h"
#include "cadseg/split.h"
#include "cadseg/version.h"
#include "convert.h"

namespace cadseg::py_bind {

using namespace pybind11::literals;

void bindSegment(py::module_& m);
void bindBatch(py::module_& m);

namespace {

const char* typeName(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Real: return "real";
    case ParamType::OptionalReal: return "optional real";
    case ParamType::Choice: return "choice";
  }
  return "?";
}

// A registry value as Python: bool, int, float, None (unset) or the word.
py::object paramObject(const PipelineParams& p, const ParamInfo& i) {
  const double v = paramValue(p, i);
  switch (i.type) {
    case ParamType::Bool: return py::bool_(v != 0);
    case ParamType::Int: return py::int_(static_cast<long long>(v));
    case ParamType::OptionalReal: return std::isnan(v) ? py::object(py::none()) : py::object(py::float_(v));
    case ParamType::Choice: return py::str(paramText(p, i));
    case ParamType::Real: break;
  }
  return py::float_(v);
}

py::list registry() {
  const PipelineParams defaults;
  py::list out;
  for (const ParamInfo& i : paramRegistry()) {
    py::dict d("key"_a = i.key(), "section"_a = std::string(i.section), "name"_a = std::string(i.name),
                "flag"_a = std::string(i.flag), "symbol"_a = std::string(i.symbol),
                "type"_a = typeName(i.type), "default"_a = paramObject(defaults, i), "min"_a = i.min,
                "max"_a = i.max, "min_open"_a = i.min_open);
    py::list choices;
    for (auto c : i.choices) choices.append(std::string(c));
    d["choices"] = choices;
    d["range"] = i.range();
    d["unit"] = std::string(i.unit);
    d["help"] = std::string(i.help);
    d["in_files"] = i.in_files;
    out.append(d);
  }
  return out;
}

py::tuple readMeshArrays(const std::string& path, double weld_tolerance, uint64_t max_triangles) {
  Mesh welded;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release nogil;
    ReadOptions ro;
    ro.max_triangles = max_triangles;
    ReadResult rr = readMesh(path, ro);
    welded = weldMesh(rr.mesh, weld_tolerance);
    warnings = std::move(rr.warnings);
  }
  py::tuple arrays = meshToArrays(welded);
  return py::make_tuple(arrays[0], arrays[1], warnings);
}

py::dict splitArrays(const py::handle& vertices, const py::handle& faces, double weld_tolerance,
                     const py::dict& params) {
  const PipelineParams p = paramsFromDict(params);
  const Mesh raw = meshFromArrays(vertices, faces);
  SplitResult r;
  {
    py::gil_scoped_release nogil;
    const Mesh mesh = weldMesh(raw, weld_tolerance);
    const Mesh scaled = normalized(mesh);
    r = splitSparseDense(scaled, buildAdjacency(scaled), p.split);
  }
  py::dict d("dense"_a = toNumpy(r.dense).attr("astype")("bool"), "log_m"_a = toNumpy(r.log_m),
              "threshold"_a = r.threshold_log_m, "dense_count"_a = r.dense_count,
              "flat_sparse"_a = r.flat_sparse, "tiny"_a = toNumpy(r.tiny),
              "degenerate"_a = toNumpy(r.degenerate), "doubly_curved"_a = toNumpy(r.doubly_curved));
  return d;
}

py::dict scoreDict(const Scores& s) {
  py::dict d("seg_miou"_a = s.seg_miou, "recall80"_a = s.recall80, "precision80"_a = s.precision80,
              "type_acc"_a = s.type_acc, "rand_index"_a = s.rand_index, "n_gt"_a = s.n_gt,
              "n_pred"_a = s.n_pred, "seg_miou_area"_a = s.seg_miou_area,
              "unassigned_area"_a = s.unassigned_area, "total_area"_a = s.total_area,
              "triangles"_a = s.triangles);
  py::dict bt;
  for (const auto& [type, tt] : s.by_type) {
    py::dict e("segments"_a = tt.segments, "best_iou_sum"_a = tt.best_iou_sum,
                "mean_best_iou"_a = tt.best_iou_sum / double(tt.segments));
    bt[py::str(type)] = e;
  }
  d["by_type"] = bt;
  return d;
}

}  // namespace

}  // namespace cadseg::py_bind

PYBIND11_MODULE(_cadseg, m) {
  namespace py = pybind11;
  using namespace cadseg::py_bind;
  m.doc() = "cadseg's compiled core; use the package cadseg";
  static py::exception<cadseg::Error> error(m, "Error");
  error.doc() = "A cadseg error; its message (str(e)) is the library's: what is wrong and what to do";
  // Registered after Error: pybind11 tries the newest translator first.
  static py::exception<cadseg::Cancelled> cancelled(m, "Cancelled", error.ptr());
  cancelled.doc() = "segment() was cancelled: the progress callback returned False";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cadseg::Cancelled& e) {
      cancelled(e.what());
    } catch (const cadseg::Error& e) {
      error(e.what());
    }
  });
  m.attr("__version__") = cadseg::version();
  m.def("_params", &registry, "The parameter registry");
  m.def("_check_params", [](const py::dict& p) { paramsFromDict(p); }, py::arg("params"),
        "Raises cadseg.Error when a parameter is unknown or out of range");
  m.def("_read_mesh", &readMeshArrays, py::arg("path"), py::arg("weld_tolerance"), py::arg("max_triangles"));
  m.def("_split", &splitArrays, py::arg("vertices"), py::arg("faces"), py::arg("weld_tolerance"), py::arg("params"));
  m.def("_read_labels", [](const std::string& path, int min_columns) {
    const cadseg::Labels l = cadseg::readLabels(path, min_columns);
    return py::make_tuple(toNumpy(l.ids), l.types);
  }, py::arg("path"), py::arg("min_columns"));
  m.def("_scorer_areas_file", [](const std::string& path, uint64_t max_triangles) {
    cadseg::ReadOptions ro;
    ro.max_triangles = max_triangles;
    return toNumpy(cadseg::scorerAreas(cadseg::readMesh(path, ro).mesh));
  }, py::arg("path"), py::arg("max_triangles"));
  m.def("_scorer_areas", [](const py::handle& v, const py::handle& f) {
    return toNumpy(cadseg::scorerAreas(meshFromArrays(v, f)));
  }, py::arg("vertices"), py::arg("faces"));
  m.def("_score", [](const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& gt_ids,
                     const std::vector<std::string>& gt_types,
                     const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& pred_ids,
                     const std::vector<std::string>& pred_types,
                     const py::array_t<double, py::array::c_style | py::array::forcecast>& areas) {
    auto vec = [](const auto& a) { return std::vector(a.data(), a.data() + a.size()); };
    return scoreDict(cadseg::score(vec(gt_ids), gt_types, vec(pred_ids), pred_types, vec(areas)));
  }, py::arg("gt_ids"), py::arg("gt_types"), py::arg("pred_ids"), py::arg("pred_types"), py::arg("areas"));
  bindSegment(m);
  bindBatch(m);
}
