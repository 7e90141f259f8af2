// Beyond the paper: one part of a batch run (cadseg/batch.h): read, weld, segment, write the
// outputs `cadseg segment` writes (cadseg/report.h, cadseg/export.h), score against the ground
// truth beside the mesh (cadseg/eval.h, as `cadseg eval`), then the part's JSON line.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <new>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cadseg/adjacency.h"
#include "cadseg/batch.h"
#include "cadseg/error.h"
#include "cadseg/eval.h"
#include "cadseg/export.h"
#include "cadseg/io.h"
#include "cadseg/report.h"
#include "cadseg/weld.h"

namespace cadseg {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Json head(const BatchPart& part, const char* status) {
  Json j;
  j["part"] = part.name;
  j["group"] = part.group;
  j["mesh"] = part.mesh_path;
  j["status"] = status;
  return j;
}

Json scoresJson(const Scores& s) {
  return {{"seg_miou", s.seg_miou},       {"recall80", s.recall80},     {"precision80", s.precision80},
          {"type_acc", s.type_acc},       {"rand_index", s.rand_index}, {"n_gt", s.n_gt},
          {"n_pred", s.n_pred}};
}

// Segments and writes the outputs; returns the "ok" line.
Json runPart(const BatchPart& part, const BatchOptions& opt, Clock::time_point t0) {
  namespace fs = std::filesystem;
  const std::vector<ExportFormat> formats = parseExportFormats(opt.formats);
  ReadOptions ro;
  ro.max_triangles = opt.max_triangles;
  const ReadResult rr = readMesh(part.mesh_path, ro);
  WeldParams wp;
  wp.tolerance = opt.weld_tolerance;
  const Mesh mesh = weld(rr.mesh, wp).mesh;
  const double t_read = since(t0);
  const Adjacency adj = buildAdjacency(mesh);
  const Segmentation seg = segment(mesh, opt.params);

  const std::string prefix = (fs::path(opt.out_dir) / part.name).string();
  ReportInput ri;
  ri.file = fs::path(part.mesh_path).filename().string();
  ri.format = toString(rr.format);
  ri.info = meshInfo(mesh, adj);
  ri.read_seconds = t_read;
  ri.threads = opt.params.threads;
  ri.total_seconds = since(t0);
  writeFileAtomic(prefix + ".pred.txt", encodePredictions(seg));
  writeFileAtomic(prefix + ".json", encodeReport(seg, opt.params, ri));
  writeFileAtomic(prefix + ".ply", encodeSegmentPly(mesh, seg));
  for (const ExportFormat f : formats)
    if (f != ExportFormat::Pred && f != ExportFormat::Json && f != ExportFormat::Ply)
      writeFileAtomic(prefix + exportSuffix(f), encodeExport(f, mesh, seg));

  Json j = head(part, "ok");
  j["triangles"] = mesh.numFaces();
  j["regions"] = seg.regions.size();
  Json scores = nullptr;
  if (!part.gt_path.empty()) {
    const Labels gt = readLabels(part.gt_path, 2);
    std::vector<int64_t> ids(seg.region_of_face.begin(), seg.region_of_face.end());
    std::vector<std::string> types(ids.size());
    for (size_t f = 0; f < ids.size(); ++f) types[f] = ids[f] >= 0 ? toString(seg.regions[ids[f]].type) : "freeform";
    scores = scoresJson(score(gt.ids, gt.types, ids, types, scorerAreas(rr.mesh)));
  }
  j["seconds"] = since(t0);
  j["scores"] = scores;
  return j;
}

}  // namespace

std::string batchLinePath(const BatchPart& part, const BatchOptions& opt) {
  return (std::filesystem::path(opt.out_dir) / (part.name + ".line.json")).string();
}

std::string batchErrorLine(const BatchPart& part, const std::string& message, double seconds) {
  Json j = head(part, "error");
  j["triangles"] = nullptr;
  j["regions"] = nullptr;
  j["seconds"] = seconds;
  j["scores"] = nullptr;
  j["error"] = message;
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string batchDoneLine(const BatchPart& part, const BatchOptions& opt) {
  std::ifstream in(batchLinePath(part, opt), std::ios::binary);
  if (!in) return "";
  std::string line;
  std::getline(in, line);
  // Done with other --format items than asked: not done (the rerun adds them).
  if (line.find("\"status\":\"ok\"") != std::string::npos) {
    const std::string prefix = (std::filesystem::path(opt.out_dir) / part.name).string();
    std::vector<ExportFormat> formats;
    try {
      formats = parseExportFormats(opt.formats);
    } catch (const Error&) {
      return line;  // runBatchPart reports the bad item
    }
    for (const ExportFormat f : formats)
      if (!std::filesystem::exists(prefix + exportSuffix(f))) return "";
  }
  return line;
}

std::string runBatchPart(const BatchPart& part, const BatchOptions& opt) {
  const auto t0 = Clock::now();
  std::string line;
  try {
    line = runPart(part, opt, t0).dump(-1, ' ', false, Json::error_handler_t::replace);
  } catch (const std::bad_alloc&) {
    line = batchErrorLine(part, "out of memory", since(t0));
  } catch (const std::exception& e) {
    line = batchErrorLine(part, e.what(), since(t0));
  }
  try {
    writeFileAtomic(batchLinePath(part, opt), line + "\n");
  } catch (const std::exception&) {
    // The part stays "not done"; the caller still gets its line.
  }
  return line;
}

}  // namespace cadseg
