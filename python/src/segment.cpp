// cadseg.segment / segment_file and their result (the C++ side of
// cadseg.Result; the Python wrapper in cadseg/__init__.py adds the lazy
// per-face type array and the Region objects).
#include <pybind11/stl.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/export.h"
#include "cadseg/io.h"
#include "cadseg/report.h"
#include "convert.h"

namespace cadseg::py_bind {

using namespace pybind11::literals;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One segmentation with what PREFIX.json reports beside it.
struct Result {
  Mesh mesh;  // welded, as segmented
  Segmentation seg;
  PipelineParams params;
  ReportInput input;  // input.info filled on first use (report_json, write)
  bool info_done = false;
  std::vector<std::string> warnings;  // the reader's

  const ReportInput& reportInput() {
    if (!info_done) {
      input.info = meshInfo(mesh, buildAdjacency(mesh));
      info_done = true;
    }
    return input;
  }
};

// Runs the pipeline on r->mesh with the GIL released; raises the progress
// callback's own exception when it raised one.
void run(Result& r, const py::object& progress) {
  std::shared_ptr<py::error_already_set> raised;
  const Progress cb = progressFrom(progress, &raised);
  try {
    py::gil_scoped_release nogil;
    r.seg = segment(r.mesh, r.params, cb);
  } catch (const Cancelled&) {
    if (raised) throw py::error_already_set(*raised);
    throw;
  }
}

std::unique_ptr<Result> segmentArrays(const py::handle& vertices, const py::handle& faces, const py::object& progress,
                                      double weld_tolerance, const py::dict& params) {
  const auto t0 = Clock::now();
  auto r = std::make_unique<Result>();
  r->params = paramsFromDict(params);
  Mesh raw = meshFromArrays(vertices, faces);
  {
    py::gil_scoped_release nogil;
    r->mesh = weldMesh(raw, weld_tolerance);
  }
  r->input.file = "<arrays>";
  r->input.format = "arrays";
  r->input.read_seconds = since(t0);
  r->input.threads = r->params.threads;
  run(*r, progress);
  r->input.total_seconds = since(t0);
  return r;
}

std::unique_ptr<Result> segmentFile(const std::string& path, const py::object& progress, double weld_tolerance,
                                    uint64_t max_triangles, const py::dict& params) {
  const auto t0 = Clock::now();
  auto r = std::make_unique<Result>();
  r->params = paramsFromDict(params);
  {
    py::gil_scoped_release nogil;
    ReadOptions ro;
    ro.max_triangles = max_triangles;
    ReadResult rr = readMesh(path, ro);
    r->mesh = weldMesh(rr.mesh, weld_tolerance);
    r->warnings = std::move(rr.warnings);
    r->input.format = toString(rr.format);
  }
  r->input.file = std::filesystem::path(path).filename().string();
  r->input.read_seconds = since(t0);
  r->input.threads = r->params.threads;
  run(*r, progress);
  r->input.total_seconds = since(t0);
  return r;
}

py::dict statsDict(const PipelineStats& st) {
  py::dict d("f"_a = st.f, "f_d"_a = st.f_d, "r_s"_a = st.r_s, "r_d"_a = st.r_d, "n_f"_a = st.n_f,
               "facet_step_deg"_a = st.facet_step_deg, "alpha_angle_deg"_a = st.alpha_angle_deg);
  py::dict t("T_c"_a = st.T_c, "T_s"_a = st.T_s, "T_u"_a = st.T_u, "T_m"_a = st.T_m, "typing"_a = st.T_typing);
  py::dict passes;
  for (const TypingPassTime& p : st.typing_passes) passes[py::str(p.name)] = p.seconds;
  t["typing_passes"] = passes;
  d["timings"] = t;
  return d;
}

// What `cadseg segment -o PREFIX [--format ...]` writes, in the same order.
void writeOutputs(Result& r, const std::string& prefix, const std::vector<std::string>& format_items) {
  const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw Error("output folder '" + dir.string() + "' does not exist; create it or choose another prefix");
  const std::vector<ExportFormat> formats = parseExportFormats(format_items);
  const std::string pred = encodePredictions(r.seg);
  const std::string report = encodeReport(r.seg, r.params, r.reportInput());
  writeFileAtomic(prefix + ".pred.txt", pred);
  writeFileAtomic(prefix + ".json", report);
  writeFileAtomic(prefix + ".ply", encodeSegmentPly(r.mesh, r.seg));
  for (const ExportFormat f : formats) {
    if (f == ExportFormat::Pred || f == ExportFormat::Json || f == ExportFormat::Ply) continue;
    writeFileAtomic(prefix + exportSuffix(f), encodeExport(f, r.mesh, r.seg));
  }
}

}  // namespace

void bindSegment(py::module_& m) {
  py::class_<Result>(m, "_Result", "The C++ side of cadseg.Result (use cadseg.Result's properties)")
      .def("region", [](const Result& r) { return toNumpy(r.seg.region_of_face); },
           "Per face region id (int32; -1: in no region)")
      .def("region_types",
           [](const Result& r) {
             std::vector<std::string> t;
             for (const Region& g : r.seg.regions) t.emplace_back(toString(g.type));
             return t;
           },
           "Type name of each region, by region id")
      .def("region_faces", [](const Result& r, size_t i) {
             if (i >= r.seg.regions.size()) throw Error("region " + std::to_string(i) + " does not exist");
             return toNumpy(r.seg.regions[i].faces);
           }, "Ascending face ids of region i (uint32)")
      .def("dense", [](const Result& r) { return toNumpy(r.seg.dense).attr("astype")("bool"); },
           "Per face: the §3 split put it on the dense side")
      .def("stats", [](const Result& r) { return statsDict(r.seg.stats); }, "The paper's Tables 1-2 figures")
      .def("pred_text", [](const Result& r) { return encodePredictions(r.seg); }, "PREFIX.pred.txt's text")
      .def("report_json", [](Result& r) { return encodeReport(r.seg, r.params, r.reportInput()); },
           "PREFIX.json's text")
      .def("write", &writeOutputs, py::arg("prefix"), py::arg("formats"),
           "Writes PREFIX.pred.txt, PREFIX.json, PREFIX.ply and the extra formats")
      .def("encode", [](const Result& r, const std::string& format) {
             const std::vector<ExportFormat> f = parseExportFormats({format});
             if (f.size() != 1) throw Error("encode: give one format, not '" + format + "'");
             if (f[0] == ExportFormat::Pred) return py::bytes(encodePredictions(r.seg));
             if (f[0] == ExportFormat::Json) throw Error("encode: use report_json() for the JSON report");
             return py::bytes(encodeExport(f[0], r.mesh, r.seg));
           }, py::arg("format"), "One output's bytes: pred, ply, stl, msh or 3mf")
      .def("mesh", [](const Result& r) { return meshToArrays(r.mesh); }, "(vertices, faces) as segmented (welded)")
      .def_readonly("warnings", &Result::warnings, "The reader's warnings");

  m.def("_segment", &segmentArrays, py::arg("vertices"), py::arg("faces"), py::arg("progress"),
        py::arg("weld_tolerance"), py::arg("params"), "See cadseg.segment");
  m.def("_segment_file", &segmentFile, py::arg("path"), py::arg("progress"), py::arg("weld_tolerance"),
        py::arg("max_triangles"), py::arg("params"), "See cadseg.segment_file");
}

}  // namespace cadseg::py_bind
