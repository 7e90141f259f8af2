// `cadseg view`'s HTTP routes (beyond the paper; the page re-segments with
// the §3 dividing line moved, paper Fig. 9): the page, the mesh, the
// parameter registry, segmentation through the slot, progress.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cctype>
#include <cstring>
#include <limits>
#include <memory>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/params.h"
#include "cadseg/pipeline.h"
#include "params.h"
#include "view_api.h"
#include "viewer_html.h"

namespace cadseg::cli {

namespace {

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

// The §3 line for the page (paper Figs. 3 and 9): the sorted log m curve
// (kCurvePoints quantiles) and its range, the line used, the rule's own line
// (the manual value cleared: "Automatic") and the paper rule's line.
constexpr size_t kCurvePoints = 512;

SplitResult splitOnly(const Mesh& mesh, const SplitParams& p) {
  const Mesh s = normalized(mesh);
  return splitSparseDense(s, buildAdjacency(s), p);
}

void splitInfo(const Mesh& mesh, const PipelineParams& params, nlohmann::json& j) {
  const Mesh s = normalized(mesh);
  const Adjacency adj = buildAdjacency(s);
  const FaceMetrics fm = faceMetrics(s);
  const SplitResult sp = splitSparseDense(s, adj, fm, params.split);
  std::vector<double> curve;
  const size_t n = sp.order.size();
  for (size_t i = 0; n > 0 && i < kCurvePoints; ++i) curve.push_back(sp.log_m[sp.order[i * (n - 1) / (kCurvePoints - 1)]]);
  j["threshold_log_m"] = sp.threshold_log_m;
  j["log_m_range"] = {curve.empty() ? 0.0 : curve.front(), curve.empty() ? 0.0 : curve.back()};
  j["log_m_curve"] = std::move(curve);
  SplitParams a = params.split;
  a.log_m_threshold.reset();
  j["auto_log_m"] = params.split.log_m_threshold ? splitSparseDense(s, adj, fm, a).threshold_log_m : sp.threshold_log_m;
  a.rule = SplitRule::Paper;
  j["paper_log_m"] = splitSparseDense(s, adj, fm, a).threshold_log_m;
}

// Per face, float32, for the page to recolour the split while the line is
// dragged: dense iff the value is below the line. A face the split did not
// put by its own log m (flat, doubly curved, left out) keeps its side:
// -inf dense, +inf sparse.
std::string previewBlob(const Mesh& mesh, const PipelineParams& params) {
  const SplitResult sp = splitOnly(mesh, params.split);
  std::string s(4 * sp.log_m.size(), '\0');
  for (size_t f = 0; f < sp.log_m.size(); ++f) {
    float v = float(sp.log_m[f]);
    if (bool(sp.dense[f]) != (sp.log_m[f] < sp.threshold_log_m))
      v = sp.dense[f] ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
    std::memcpy(s.data() + 4 * f, &v, 4);
  }
  return s;
}

std::string segmentationJson(const Mesh& mesh, const PipelineParams& params, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const Segmentation seg = segment(mesh, params, progress);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j;
  j["stats"] = {{"f", seg.stats.f}, {"f_d", seg.stats.f_d}};
  j["seconds"] = secs;
  splitInfo(mesh, params, j);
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

void text(httplib::Response& res, int status, const std::string& msg) {
  res.status = status;
  res.set_content(msg, "text/plain");
}

// The page's id: short, plain (it keys the slot); empty is the default page.
bool validPage(const std::string& p) {
  if (p.size() > 64) return false;
  for (char c : p)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  return true;
}

// Query parameters onto p, strictly (cadseg/params.h); split_log_m is the
// page's name for split.log_m_threshold ("none": the rule's own line).
// Throws cadseg::Error naming the query parameter.
void applyQuery(const httplib::Request& req, PipelineParams& p) {
  for (const auto& [k, v] : req.params) {
    if (k == "token" || k == "page") continue;
    const std::string key = k == "split_log_m" ? "split.log_m_threshold" : k;
    try {
      setParam(p, key, v);
    } catch (const Error& e) {
      throw Error(fmt::format("query parameter {}={}: {}", k, v, e.what()));
    }
  }
}

}  // namespace

void addViewRoutes(httplib::Server& srv, const ViewContext& ctx, SegmentSlot& slot) {
  auto blob = std::make_shared<const std::string>(meshBlob(ctx.mesh));
  srv.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(kViewerHtml, "text/html"); });
  srv.Get("/api/info", [&ctx](const httplib::Request&, httplib::Response& res) {
    res.set_content(nlohmann::json{{"file", ctx.file}, {"triangles", ctx.mesh.numFaces()}}.dump(), "application/json");
  });
  srv.Get("/api/params", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(paramsSchema().dump(), "application/json");
  });
  srv.Get("/api/mesh", [blob](const httplib::Request&, httplib::Response& res) {
    res.set_content(*blob, "application/octet-stream");
  });
  srv.Get("/api/progress", [&slot](const httplib::Request& req, httplib::Response& res) {
    const SegmentSlot::State s = slot.state(req.get_param_value("page"));
    res.set_content(nlohmann::json{{"running", s.running}, {"mine", s.mine}, {"stage", s.stage}, {"share", s.share}}.dump(),
                    "application/json");
  });
  srv.Get("/api/logm", [&ctx](const httplib::Request& req, httplib::Response& res) {
    PipelineParams p = ctx.params;
    try {
      applyQuery(req, p);
      validate(p);
      res.set_content(previewBlob(ctx.mesh, p), "application/octet-stream");
    } catch (const std::exception& e) {
      text(res, 400, std::string("split failed: ") + e.what());
    }
  });
  srv.Get("/api/segment", [&ctx, &slot](const httplib::Request& req, httplib::Response& res) {
    const std::string page = req.get_param_value("page");
    if (!validPage(page)) return text(res, 400, "query parameter page: at most 64 letters, digits, '-' or '_'");
    PipelineParams p = ctx.params;
    try {
      applyQuery(req, p);
      validate(p);
      std::string body;
      const auto outcome = slot.run(page, [&](const Progress& progress) { body = segmentationJson(ctx.mesh, p, progress); });
      if (outcome == SegmentSlot::Outcome::Superseded)
        return text(res, 409, "superseded: a newer re-segment request from this page replaced this one");
      if (outcome == SegmentSlot::Outcome::Busy)
        return text(res, 503, "busy: too many segmentations waiting; try again when the current one is done");
      res.set_content(body, "application/json");
    } catch (const std::exception& e) {
      text(res, 400, std::string("segmentation failed: ") + e.what());
    }
  });
}

}  // namespace cadseg::cli
