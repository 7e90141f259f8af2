// `cadseg info MESH [--json]`: mesh facts after welding.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>

#include "cadseg/adjacency.h"
#include "cli.h"

namespace cadseg::cli {
namespace {

struct InfoOptions {
  MeshInputOptions in;
  bool json = false;
  double sliver_deg = 0.01;
} g_opt;

int runInfo() {
  LoadedMesh lm = loadMesh(g_opt.in);
  const Adjacency adj = buildAdjacency(lm.mesh);
  const MeshInfo m = meshInfo(lm.mesh, adj, g_opt.sliver_deg);
  if (g_opt.json) {
    nlohmann::ordered_json j;
    j["file"] = g_opt.in.path;
    j["format"] = lm.format;
    j["triangles"] = m.triangles;
    j["vertices"] = m.vertices;
    j["edges"] = m.edges;
    j["boundary_edges"] = m.boundary_edges;
    j["non_manifold_edges"] = m.non_manifold_edges;
    j["degenerate_triangles"] = m.degenerate_triangles;
    j["sliver_triangles"] = m.sliver_triangles;
    j["components"] = m.components;
    j["inconsistent_pairs"] = m.inconsistent_pairs;
    j["total_area"] = m.total_area;
    j["bbox"] = {{"min", {m.box.min.x, m.box.min.y, m.box.min.z}},
                 {"max", {m.box.max.x, m.box.max.y, m.box.max.z}},
                 {"diagonal", m.box.diagonal()}};
    j["warnings"] = lm.warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("file                  {}\n", g_opt.in.path)
            << fmt::format("format                {}\n", lm.format)
            << fmt::format("triangles             {}\n", m.triangles)
            << fmt::format("vertices (welded)     {}\n", m.vertices)
            << fmt::format("edges                 {}\n", m.edges)
            << fmt::format("boundary edges        {}\n", m.boundary_edges)
            << fmt::format("non-manifold edges    {}\n", m.non_manifold_edges)
            << fmt::format("degenerate triangles  {}\n", m.degenerate_triangles)
            << fmt::format("sliver triangles      {}  (smallest angle < {} deg)\n", m.sliver_triangles, g_opt.sliver_deg)
            << fmt::format("components            {}\n", m.components)
            << fmt::format("inconsistent pairs    {}  (neighbours with opposite orientation)\n", m.inconsistent_pairs)
            << fmt::format("surface area          {:.6g}\n", m.total_area)
            << fmt::format("bounding box          [{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]  diagonal {:.6g}\n",
                           m.box.min.x, m.box.min.y, m.box.min.z, m.box.max.x, m.box.max.y, m.box.max.z,
                           m.box.diagonal());
  return 0;
}

CommandRegistrar reg{{"info", 10,
                      [](CLI::App& app) {
                        CLI::App* c = app.add_subcommand("info", "Mesh facts: triangles, welded vertices, boundary and "
                                                                 "non-manifold edges, degenerate and sliver triangles, "
                                                                 "components, orientation, bounding box");
                        addMeshInput(c, g_opt.in);
                        c->add_flag("--json", g_opt.json, "Print one JSON object instead of a table");
                        c->add_option("--sliver-angle", g_opt.sliver_deg,
                                      "Smallest angle (degrees) below which a triangle counts as a sliver")
                            ->capture_default_str()
                            ->check(CLI::PositiveNumber);
                        return c;
                      },
                      runInfo}};

}  // namespace
}  // namespace cadseg::cli
