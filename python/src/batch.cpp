// cadseg.batch's compiled side: the library's batch parts (cadseg/batch.h),
// so that `python -m cadseg.batch` runs exactly what `cadseg batch` runs.
#include "convert.h"

#if __has_include("cadseg/batch.h")
#include <pybind11/stl.h>

#include "cadseg/batch.h"
#include "cadseg/params.h"
#endif

namespace cadseg::py_bind {

void bindBatch(py::module_& m) {
#if __has_include("cadseg/batch.h")
  py::class_<BatchPart>(m, "BatchPart", "One part of a batch run (cadseg/batch.h)")
      .def(py::init([](std::string name, std::string mesh_path, std::string gt_path) {
             return BatchPart{std::move(name), std::move(mesh_path), std::move(gt_path)};
           }),
           py::arg("name"), py::arg("mesh_path"), py::arg("gt_path") = "")
      .def_readwrite("name", &BatchPart::name)
      .def_readwrite("mesh_path", &BatchPart::mesh_path)
      .def_readwrite("gt_path", &BatchPart::gt_path)
      .def(py::pickle([](const BatchPart& p) { return py::make_tuple(p.name, p.mesh_path, p.gt_path); },
                      [](const py::tuple& t) {
                        return BatchPart{t[0].cast<std::string>(), t[1].cast<std::string>(), t[2].cast<std::string>()};
                      }))
      .def("__repr__", [](const BatchPart& p) { return "BatchPart(" + p.name + ")"; });
  m.def("_list_batch_parts", &listBatchParts, py::arg("manifest_or_dir"),
        "The parts of a manifest or folder, in `cadseg batch`'s order");
  m.def("_run_batch_part",
        [](const BatchPart& part, const std::string& out_dir, const py::dict& params,
           const std::vector<std::string>& formats, double weld_tolerance, uint64_t max_triangles) {
          BatchOptions opt;
          opt.out_dir = out_dir;
          opt.params = paramsFromDict(params);
          opt.formats = formats;
          opt.weld_tolerance = weld_tolerance;
          opt.max_triangles = max_triangles;
          py::gil_scoped_release nogil;
          return runBatchPart(part, opt);
        },
        py::arg("part"), py::arg("out_dir"), py::arg("params"), py::arg("formats"),
        py::arg("weld_tolerance"), py::arg("max_triangles"),
        "Segments one part, writes its outputs, returns its JSON line");
  m.attr("_have_batch") = true;
#else
  m.attr("_have_batch") = false;
#endif
}

}  // namespace cadseg::py_bind
