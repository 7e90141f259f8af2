// `cadseg segment MESH -o PREFIX`: the whole method (paper §3 -> §4 -> §5 and
// typing). Writes PREFIX.pred.txt, PREFIX.json, PREFIX.ply [, PREFIX.obj]
// [, --format: PREFIX.regions.stl, PREFIX.msh, PREFIX.3mf].
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/export.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/report.h"
#include "cli.h"
#include "params.h"
#include "progress.h"

namespace cadseg::cli {
namespace {

struct SegmentOptions {
  MeshInputOptions in;
  std::string prefix;
  ParamOptions params;
  int threads = 0;
  bool quiet = false;
  bool obj = false;
  std::vector<std::string> formats;
} g;

int runSegment() {
  const auto t_start = std::chrono::steady_clock::now();
  PipelineParams params = resolveParams(g.params);
  params.threads = g.threads;
  namespace fs = std::filesystem;
  requireOutputFolder(g.prefix);
  const std::vector<ExportFormat> formats = parseExportFormats(g.formats);

  LoadedMesh lm = loadMesh(g.in);
  const double t_read = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  // The mesh facts of the report; their adjacency is freed before segment()
  // builds its own (36 bytes per triangle less at the peak).
  const MeshInfo info = [&] { return meshInfo(lm.mesh, buildAdjacency(lm.mesh)); }();

  ProgressBar bar(!g.quiet && lm.mesh.numFaces() > 20000);
  const Segmentation seg = segment(lm.mesh, params, [&](std::string_view s, double f) { return bar.update(s, f); });
  bar.finish();

  // Compose the predictions and the report first (the report's total
  // includes them); each output is written atomically, the predictions
  // freed before the PLY is composed (13 MB at 1M triangles).
  std::string pred = encodePredictions(seg);
  ReportInput ri;
  ri.file = fs::path(g.in.path).filename().string();
  ri.format = lm.format;
  ri.info = info;
  ri.read_seconds = t_read;
  ri.threads = g.threads;
  const PipelineStats& st = seg.stats;
  std::map<std::string, size_t> per_type;
  for (const Region& r : seg.regions) per_type[toString(r.type)]++;
  ri.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const std::string report = encodeReport(seg, params, ri);
  const double total = ri.total_seconds;

  writeFileAtomic(g.prefix + ".pred.txt", pred);
  std::string().swap(pred);
  writeFileAtomic(g.prefix + ".json", report);
  writeFileAtomic(g.prefix + ".ply", encodeSegmentPly(lm.mesh, seg));
  std::string extra;
  for (const ExportFormat f : formats) {
    if (f == ExportFormat::Pred || f == ExportFormat::Json || f == ExportFormat::Ply) continue;
    writeFileAtomic(g.prefix + exportSuffix(f), encodeExport(f, lm.mesh, seg));
    extra += fmt::format(" {}{}", g.prefix, exportSuffix(f));
  }
  if (g.obj) {
    std::vector<std::string> names;
    for (size_t i = 0; i < seg.regions.size(); ++i) names.push_back(fmt::format("r{}_{}", i, toString(seg.regions[i].type)));
    writeObjGroups(g.prefix + ".obj", lm.mesh, seg.region_of_face, names);
  }
  if (!g.quiet) {
    std::cout << fmt::format("{}: {} triangles ({} dense), {} regions:", g.in.path, st.f, st.f_d, seg.regions.size());
    for (auto& [t, n] : per_type) std::cout << fmt::format(" {} {}", n, t);
    std::cout << fmt::format("\n  wrote {0}.pred.txt {0}.json {0}.ply{1}{2}  ({3:.3f} s)\n", g.prefix,
                             g.obj ? fmt::format(" {}.obj", g.prefix) : "", extra, total);
  }
  return 0;
}

CommandRegistrar reg{{"segment", 30,
                      [](CLI::App& app) {
                        CLI::App* c = app.add_subcommand(
                            "segment",
                            "Segment a CAD mesh into planes, cylinders, cones, spheres, tori and freeform regions "
                            "(paper §3 -> §4 -> §5, then typing); writes PREFIX.pred.txt (one '<region> <type>' line "
                            "per triangle), PREFIX.json (parameters, statistics as the paper's Tables 1-2, regions "
                            "with fitted parameters), PREFIX.ply (faces coloured by region, with int region and uchar type face properties: 0 plane, 1 cylinder, "
                            "2 cone, 3 sphere, 4 torus, 5 freeform); --format adds solver-ready files");
                        addMeshInput(c, g.in);
                        c->add_option("-o,--output", g.prefix, "Output prefix (its folder must exist)")->required();
                        c->add_option("--threads", g.threads, "Worker threads (0 = all cores); the output is identical for any count")
                            ->capture_default_str()
                            ->check(CLI::NonNegativeNumber);
                        c->add_flag("--quiet", g.quiet, "No summary on stdout and no progress bar");
                        c->add_flag("--obj", g.obj, "Also write PREFIX.obj with one group per region");
                        c->add_option("--format", g.formats,
                                      "Extra outputs, comma-separated, repeatable: stl (PREFIX.regions.stl, ASCII, one "
                                      "'solid region_<id>_<type>' per region), msh (PREFIX.msh, Gmsh 4.1, one physical "
                                      "surface per region, tag id+1, element tag = face index+1), 3mf (PREFIX.3mf, one "
                                      "base material per region); pred, json, ply are always written")
                            ->delimiter(',');
                        addParamOptions(c, g.params);
                        return c;
                      },
                      runSegment}};

}  // namespace
}  // namespace cadseg::cli
