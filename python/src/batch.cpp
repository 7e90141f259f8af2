// cadseg.batch's compiled side: the library's batch parts (cadseg/batch.h),
// so that `python -m cadseg.batch` runs exactly what `cadseg batch` runs.
#include <pybind11/stl.h>

#include "cadseg/batch.h"
#include "cadseg/params.h"
#include "convert.h"

namespace cadseg::py_bind {

namespace {

BatchOptions options(const std::string& out_dir, const py::dict& params, const std::vector<std::string>& formats,
                     double weld_tolerance, uint64_t max_triangles) {
  BatchOptions opt;
  opt.out_dir = out_dir;
  opt.params = paramsFromDict(params);
  opt.formats = formats;
  opt.weld_tolerance = weld_tolerance;
  opt.max_triangles = max_triangles;
  return opt;
}

}  // namespace

void bindBatch(py::module_& m) {
  py::class_<BatchPart>(m, "BatchPart", "One part of a batch run (cadseg/batch.h): name, mesh_path, gt_path, group")
      .def(py::init([](std::string name, std::string mesh_path, std::string gt_path, std::string group) {
             return BatchPart{std::move(name), std::move(mesh_path), std::move(gt_path), std::move(group)};
           }),
           py::arg("name"), py::arg("mesh_path"), py::arg("gt_path") = "", py::arg("group") = "")
      .def_readwrite("name", &BatchPart::name)
      .def_readwrite("mesh_path", &BatchPart::mesh_path)
      .def_readwrite("gt_path", &BatchPart::gt_path)
      .def_readwrite("group", &BatchPart::group)
      .def(py::pickle([](const BatchPart& p) { return py::make_tuple(p.name, p.mesh_path, p.gt_path, p.group); },
                      [](const py::tuple& t) {
                        return BatchPart{t[0].cast<std::string>(), t[1].cast<std::string>(),
                                         t[2].cast<std::string>(), t[3].cast<std::string>()};
                      }))
      .def("__repr__", [](const BatchPart& p) { return "BatchPart('" + p.name + "')"; });
  m.def("_list_batch_parts", &listBatchParts, py::arg("manifest_or_dir"),
        "The parts of a manifest or folder, in `cadseg batch`'s order");
  m.def("_run_batch_part",
        [](const BatchPart& part, const std::string& out_dir, const py::dict& params,
           const std::vector<std::string>& formats, double weld_tolerance, uint64_t max_triangles) {
          const BatchOptions opt = options(out_dir, params, formats, weld_tolerance, max_triangles);
          py::gil_scoped_release nogil;
          return runBatchPart(part, opt);
        },
        py::arg("part"), py::arg("out_dir"), py::arg("params"), py::arg("formats"), py::arg("weld_tolerance"),
        py::arg("max_triangles"), "Segments one part, writes its outputs, returns its JSON line");
  m.def("_batch_done_line",
        [](const BatchPart& part, const std::string& out_dir, const std::vector<std::string>& formats) {
          return batchDoneLine(part, options(out_dir, py::dict(), formats, 0.0, 0));
        },
        py::arg("part"), py::arg("out_dir"), py::arg("formats"), "The line of a done part, or \"\"");
  m.def("_batch_line_path",
        [](const BatchPart& part, const std::string& out_dir) {
          return batchLinePath(part, options(out_dir, py::dict(), {}, 0.0, 0));
        },
        py::arg("part"), py::arg("out_dir"), "OUTDIR/NAME.line.json");
  m.def("_batch_error_line", &batchErrorLine, py::arg("part"), py::arg("message"), py::arg("seconds"),
        "The line of a part that failed outside runBatchPart");
  m.attr("_have_batch") = true;
}

}  // namespace cadseg::py_bind
