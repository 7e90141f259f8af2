// `cadseg segment MESH -o PREFIX`: the whole method (paper §3 -> §4 -> §5 and
// typing). Writes PREFIX.pred.txt, PREFIX.json, PREFIX.ply [, PREFIX.obj].
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/version.h"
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
} g;

nlohmann::ordered_json vec(const Vec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }

nlohmann::ordered_json fitJson(const Region& r) {
  nlohmann::ordered_json j;
  const Primitive& p = r.fit;
  switch (r.type) {
    case SurfaceType::Plane: j = {{"normal", vec(p.axis)}, {"d", p.offset}}; break;
    case SurfaceType::Cylinder: j = {{"axis_point", vec(p.point)}, {"axis_dir", vec(p.axis)}, {"radius", p.radius}}; break;
    case SurfaceType::Cone: j = {{"apex", vec(p.point)}, {"axis_dir", vec(p.axis)}, {"half_angle", p.angle}}; break;
    case SurfaceType::Sphere: j = {{"center", vec(p.point)}, {"radius", p.radius}}; break;
    case SurfaceType::Torus:
      j = {{"center", vec(p.point)}, {"axis_dir", vec(p.axis)}, {"major", p.radius}, {"minor", p.radius2}};
      break;
    default: j = nlohmann::ordered_json::object(); break;
  }
  return j;
}

int runSegment() {
  const auto t_start = std::chrono::steady_clock::now();
  PipelineParams params = resolveParams(g.params);
  params.threads = g.threads;
  namespace fs = std::filesystem;
  requireOutputFolder(g.prefix);

  LoadedMesh lm = loadMesh(g.in);
  const double t_read = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const Adjacency adj = buildAdjacency(lm.mesh);
  const MeshInfo info = meshInfo(lm.mesh, adj);

  ProgressBar bar(!g.quiet && lm.mesh.numFaces() > 20000);
  const Segmentation seg = segment(lm.mesh, params, [&](std::string_view s, double f) { return bar.update(s, f); });
  bar.finish();

  // Compose every output in memory first; each is then written atomically.
  std::string pred;
  pred.reserve(lm.mesh.numFaces() * 12);
  for (size_t f = 0; f < lm.mesh.numFaces(); ++f) {
    const int32_t r = seg.region_of_face[f];
    pred += std::to_string(r);
    pred += ' ';
    pred += r >= 0 ? toString(seg.regions[r].type) : "freeform";
    pred += '\n';
  }
  std::vector<uint8_t> rgb(3 * lm.mesh.numFaces());
  for (size_t f = 0; f < lm.mesh.numFaces(); ++f) {
    const auto c = regionColor(seg.region_of_face[f]);
    std::copy(c.begin(), c.end(), rgb.begin() + 3 * f);
  }
  nlohmann::ordered_json j;
  j["cadseg_version"] = version();
  j["input"] = {{"file", fs::path(g.in.path).filename().string()},
                {"format", lm.format},
                {"triangles", info.triangles},
                {"vertices", info.vertices},
                {"boundary_edges", info.boundary_edges},
                {"non_manifold_edges", info.non_manifold_edges},
                {"degenerate_triangles", info.degenerate_triangles},
                {"components", info.components},
                {"total_area", info.total_area},
                {"bbox", {{"min", vec(info.box.min)}, {"max", vec(info.box.max)}}}};
  j["parameters"] = paramsJson(params);
  const PipelineStats& st = seg.stats;
  std::map<std::string, size_t> per_type;
  for (const Region& r : seg.regions) per_type[toString(r.type)]++;
  j["stats"] = {{"f", st.f}, {"f_d", st.f_d}, {"r_s", st.r_s}, {"r_d", st.r_d}, {"n_f", st.n_f},
                {"regions", seg.regions.size()}, {"regions_by_type", per_type}};
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (size_t i = 0; i < seg.regions.size(); ++i) {
    const Region& r = seg.regions[i];
    regions.push_back({{"id", i},
                       {"type", toString(r.type)},
                       {"faces", r.faces.size()},
                       {"area", r.area},
                       {"params", fitJson(r)},
                       {"rms", r.rms},
                       {"neighbours", seg.neighbours[i]}});
  }
  j["regions"] = std::move(regions);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  j["timings"] = {{"read", t_read}, {"T_c", st.T_c}, {"T_s", st.T_s}, {"T_u", st.T_u},
                  {"T_m", st.T_m}, {"typing", st.T_typing}, {"total", total}, {"threads", g.threads}};
  for (const TypingPassTime& t : st.typing_passes) j["timings"]["typing_passes"][t.name] = t.seconds;

  writeFileAtomic(g.prefix + ".pred.txt", pred);
  writeFileAtomic(g.prefix + ".json", j.dump(2) + "\n");
  writePly(g.prefix + ".ply", lm.mesh, rgb);
  if (g.obj) {
    std::vector<std::string> names;
    for (size_t i = 0; i < seg.regions.size(); ++i) names.push_back(fmt::format("r{}_{}", i, toString(seg.regions[i].type)));
    writeObjGroups(g.prefix + ".obj", lm.mesh, seg.region_of_face, names);
  }
  if (!g.quiet) {
    std::cout << fmt::format("{}: {} triangles ({} dense), {} regions:", g.in.path, st.f, st.f_d, seg.regions.size());
    for (auto& [t, n] : per_type) std::cout << fmt::format(" {} {}", n, t);
    std::cout << fmt::format("\n  wrote {0}.pred.txt {0}.json {0}.ply{1}  ({2:.3f} s)\n", g.prefix,
                             g.obj ? fmt::format(" {}.obj", g.prefix) : "", total);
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
                            "with fitted parameters), PREFIX.ply (faces coloured by region)");
                        addMeshInput(c, g.in);
                        c->add_option("-o,--output", g.prefix, "Output prefix (its folder must exist)")->required();
                        c->add_option("--threads", g.threads, "Worker threads (0 = all cores); the output is identical for any count")
                            ->capture_default_str()
                            ->check(CLI::NonNegativeNumber);
                        c->add_flag("--quiet", g.quiet, "No summary on stdout and no progress bar");
                        c->add_flag("--obj", g.obj, "Also write PREFIX.obj with one group per region");
                        addParamOptions(c, g.params);
                        return c;
                      },
                      runSegment}};

}  // namespace
}  // namespace cadseg::cli
