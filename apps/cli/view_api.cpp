// `cadseg view`'s HTTP routes (beyond the paper; the page re-segments with
// the §3 dividing line moved, paper Fig. 9): the page, the mesh, the
// parameter registry, segmentation through the slot, progress.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <limits>
#include <memory>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/export.h"
#include "cadseg/io.h"
#include "cadseg/params.h"
#include "cadseg/pipeline.h"
#include "cadseg/report.h"
#include "params.h"
#include "view_api.h"
#include "view_split.h"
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

// What a page last received (kept for its export), at most kMaxKept pages.
struct Shown {
  Segmentation seg;
  PipelineParams params;
  double seconds = 0;
};
constexpr size_t kMaxKept = 8;

std::string reportOf(const ViewContext& ctx, const Shown& s) {
  ReportInput ri;
  ri.file = ctx.file;
  ri.format = ctx.format;
  ri.info = ctx.info;
  ri.total_seconds = s.seconds;
  ri.threads = s.params.threads;
  return encodeReport(s.seg, s.params, ri);
}

// The page's view of a segmentation: per face region and side; per region
// the report's entry (cadseg/report.h: type, faces, area and fitted
// parameters in input units, rms) and its colour; the §3 facts.
std::string segmentationJson(const ViewContext& ctx, const Shown& s, SplitCache& split) {
  nlohmann::json j;
  j["stats"] = {{"f", s.seg.stats.f}, {"f_d", s.seg.stats.f_d}};
  j["seconds"] = s.seconds;
  split.addJson(s.params.split, j);
  j["region"] = s.seg.region_of_face;
  j["dense"] = s.seg.dense;
  nlohmann::json regs = nlohmann::json::parse(reportOf(ctx, s)).at("regions");
  for (size_t i = 0; i < regs.size(); ++i) {
    const auto c = regionColor(int64_t(i));
    regs[i]["rgb"] = {c[0], c[1], c[2]};
    regs[i].erase("neighbours");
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

// /api/export?page=ID&what=pred|json|ply: the page's current segmentation
// as `cadseg segment` writes it (cadseg/report.h, cadseg/export.h).
void exportShown(const ViewContext& ctx, const Shown& s, const std::string& what, httplib::Response& res) {
  if (what == "pred") {
    res.set_content(encodePredictions(s.seg), "text/plain");
  } else if (what == "json") {
    res.set_content(reportOf(ctx, s), "application/json");
  } else if (what == "ply") {
    res.set_content(encodeSegmentPly(ctx.mesh, s.seg), "application/octet-stream");
  } else {
    return text(res, 400, "query parameter what: pred, json or ply");
  }
  const std::string stem = std::filesystem::path(ctx.file).stem().string();
  const std::string ext = what == "pred" ? "pred.txt" : what;
  res.set_header("Content-Disposition", fmt::format("attachment; filename=\"{}.{}\"", stem.empty() ? "mesh" : stem, ext));
}

}  // namespace

void addViewRoutes(httplib::Server& srv, const ViewContext& ctx, SegmentSlot& slot) {
  auto blob = std::make_shared<const std::string>(meshBlob(ctx.mesh));
  auto split = std::make_shared<SplitCache>(ctx.mesh);
  auto mu = std::make_shared<std::mutex>();
  auto shown = std::make_shared<std::map<std::string, std::shared_ptr<const Shown>>>();
  srv.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(kViewerHtml, "text/html"); });
  srv.Get("/api/info", [&ctx, split](const httplib::Request&, httplib::Response& res) {
    res.set_content(nlohmann::json{{"file", ctx.file}, {"triangles", ctx.mesh.numFaces()},
                                   {"splits_computed", split->computed()}}.dump(),
                    "application/json");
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
  srv.Get("/api/logm", [&ctx, split](const httplib::Request& req, httplib::Response& res) {
    PipelineParams p = ctx.params;
    try {
      applyQuery(req, p);
      validate(p);
      res.set_content(split->get(p.split)->preview, "application/octet-stream");
    } catch (const std::exception& e) {
      text(res, 400, std::string("split failed: ") + e.what());
    }
  });
  srv.Get("/api/segment", [&ctx, &slot, split, mu, shown](const httplib::Request& req, httplib::Response& res) {
    const std::string page = req.get_param_value("page");
    if (!validPage(page)) return text(res, 400, "query parameter page: at most 64 letters, digits, '-' or '_'");
    PipelineParams p = ctx.params;
    try {
      applyQuery(req, p);
      validate(p);
      std::string body;
      const auto outcome = slot.run(page, [&](const Progress& progress) {
        const auto t0 = std::chrono::steady_clock::now();
        auto s = std::make_shared<Shown>(Shown{segment(ctx.mesh, p, progress), p, 0.0});
        s->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        body = segmentationJson(ctx, *s, *split);
        std::lock_guard<std::mutex> lock(*mu);
        if (shown->size() >= kMaxKept && !shown->count(page)) shown->erase(shown->begin());
        (*shown)[page] = std::move(s);
      });
      if (outcome == SegmentSlot::Outcome::Superseded)
        return text(res, 409, "superseded: a newer re-segment request from this page replaced this one");
      if (outcome == SegmentSlot::Outcome::Busy)
        return text(res, 503, "busy: too many segmentations waiting; try again when the current one is done");
      res.set_content(body, "application/json");
    } catch (const std::exception& e) {
      text(res, 400, std::string("segmentation failed: ") + e.what());
    }
  });
  // The page leaving (navigator.sendBeacon on pagehide): its segmentation stops.
  srv.Post("/api/cancel", [&slot](const httplib::Request& req, httplib::Response& res) {
    slot.cancel(req.get_param_value("page"));
    res.status = 204;
  });
  srv.Get("/api/export", [&ctx, mu, shown](const httplib::Request& req, httplib::Response& res) {
    std::shared_ptr<const Shown> s;
    {
      std::lock_guard<std::mutex> lock(*mu);
      const auto it = shown->find(req.get_param_value("page"));
      if (it != shown->end()) s = it->second;
    }
    if (!s) return text(res, 404, "nothing to export yet: this page has received no segmentation");
    exportShown(ctx, *s, req.get_param_value("what"), res);
  });
}

}  // namespace cadseg::cli
