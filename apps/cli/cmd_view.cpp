// `cadseg view MESH`: a live browser viewer on a local web server. The page
// (web/viewer.html, compiled in) shows the mesh coloured by region, type or
// the §3 split, and re-segments with a dragged dividing line (paper Fig. 9).
#include <httplib.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cli.h"
#include "params.h"
#include "viewer_html.h"

namespace cadseg::cli {
namespace {

struct ViewOptions {
  MeshInputOptions in;
  ParamOptions params;
  std::string host = "127.0.0.1";
  int port = 8080;
  double serve_seconds = 0;
  int threads = 0;
} g;

std::string meshBlob(const Mesh& m) {
  std::string s;
  const uint32_t nv = uint32_t(m.numVertices()), nf = uint32_t(m.numFaces());
  s.resize(8 + 12 * size_t(nv) + 12 * size_t(nf));
  char* p = s.data();
  std::memcpy(p, &nv, 4);
  std::memcpy(p + 4, &nf, 4);
  p += 8;
  for (const Vec3& v : m.positions) {
    const float f[3] = {float(v.x), float(v.y), float(v.z)};
    std::memcpy(p, f, 12);
    p += 12;
  }
  for (const Tri& t : m.triangles) {
    std::memcpy(p, t.data(), 12);
    p += 12;
  }
  return s;
}

std::string segmentationJson(const Mesh& mesh, PipelineParams params) {
  const auto t0 = std::chrono::steady_clock::now();
  const Segmentation seg = segment(mesh, params);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The log m curve's range and the dividing value, for the slider.
  const Mesh s = normalized(mesh);
  const SplitResult sp = splitSparseDense(s, buildAdjacency(s), params.split);
  double lo = 0, hi = 0;
  if (!sp.order.empty()) {
    lo = sp.log_m[sp.order.front()];
    hi = sp.log_m[sp.order.back()];
  }
  nlohmann::json j;
  j["stats"] = {{"f", seg.stats.f}, {"f_d", seg.stats.f_d}};
  j["seconds"] = secs;
  j["threshold_log_m"] = sp.threshold_log_m;
  j["log_m_range"] = {lo, hi};
  j["region"] = seg.region_of_face;
  j["dense"] = seg.dense;
  nlohmann::json regs = nlohmann::json::array();
  for (size_t i = 0; i < seg.regions.size(); ++i) {
    const Region& r = seg.regions[i];
    const auto c = regionColor(int64_t(i));
    nlohmann::json o = {{"type", toString(r.type)}, {"faces", r.faces.size()}, {"area", r.area}, {"rgb", {c[0], c[1], c[2]}}};
    if (r.type == SurfaceType::Cylinder || r.type == SurfaceType::Sphere || r.type == SurfaceType::Torus)
      o["radius"] = r.fit.radius;
    regs.push_back(std::move(o));
  }
  j["regions"] = std::move(regs);
  return j.dump();
}

int runView() {
  PipelineParams params = resolveParams(g.params);
  params.threads = g.threads;
  LoadedMesh lm = loadMesh(g.in);
  const std::string blob = meshBlob(lm.mesh);
  const std::string file = std::filesystem::path(g.in.path).filename().string();
  std::mutex mu;  // one segmentation at a time
  httplib::Server srv;
  srv.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(kViewerHtml, "text/html"); });
  srv.Get("/api/info", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(nlohmann::json{{"file", file}, {"triangles", lm.mesh.numFaces()}}.dump(), "application/json");
  });
  srv.Get("/api/params", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(paramsSchema().dump(), "application/json");
  });
  srv.Get("/api/mesh", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(blob, "application/octet-stream");
  });
  srv.Get("/api/segment", [&](const httplib::Request& req, httplib::Response& res) {
    PipelineParams p = params;
    try {
      // Any parameter by key ("sparse.seed=3"), parsed strictly; split_log_m
      // is the page's name for split.log_m_threshold.
      for (const auto& [k, v] : req.params) setParam(p, k == "split_log_m" ? "split.log_m_threshold" : k, v);
      std::lock_guard<std::mutex> lock(mu);
      res.set_content(segmentationJson(lm.mesh, p), "application/json");
    } catch (const std::exception& e) {
      res.status = 400;
      res.set_content(std::string("segmentation failed: ") + e.what(), "text/plain");
    }
  });
  int port = g.port;
  if (port == 0) port = srv.bind_to_any_port(g.host);
  else if (!srv.bind_to_port(g.host, port)) port = -1;
  if (port < 0)
    throw Error(fmt::format("cannot listen on {}:{} (in use?); choose another with --port", g.host, g.port));
  std::cout << fmt::format("cadseg view: {} ({} triangles) at http://{}:{}/  (Ctrl-C to stop)\n", file,
                           lm.mesh.numFaces(), g.host, port)
            << std::flush;
  std::thread stopper;
  if (g.serve_seconds > 0)
    stopper = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::duration<double>(g.serve_seconds));
      srv.stop();
    });
  srv.listen_after_bind();
  if (stopper.joinable()) stopper.join();
  return 0;
}

CommandRegistrar reg{{"view", 60,
                      [](CLI::App& app) {
                        CLI::App* c = app.add_subcommand(
                            "view",
                            "Live browser viewer: serves the mesh coloured by region, type or §3 split on a local "
                            "web server; drag the §3 dividing line and re-segment (paper Fig. 9)");
                        addMeshInput(c, g.in);
                        c->add_option("--host", g.host, "Address to listen on")->capture_default_str();
                        c->add_option("--port", g.port, "Port (0 = any free port)")->capture_default_str()->check(CLI::Range(0, 65535));
                        c->add_option("--serve-seconds", g.serve_seconds, "Stop after this many seconds (0 = until Ctrl-C)")
                            ->check(CLI::NonNegativeNumber);
                        c->add_option("--threads", g.threads, "Worker threads (0 = all cores)")->check(CLI::NonNegativeNumber);
                        addParamOptions(c, g.params);
                        return c;
                      },
                      runView}};

}  // namespace
}  // namespace cadseg::cli
