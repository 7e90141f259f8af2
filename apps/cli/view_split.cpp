// `cadseg view`'s §3 facts per split parameter set (see view_split.h).
#include "view_split.h"

#include <cstring>
#include <limits>

#include "cadseg/params.h"
#include "cadseg/pipeline.h"

namespace cadseg::cli {

namespace {

std::string key(const SplitParams& p) {
  PipelineParams q;
  q.split = p;
  return paramsToJson(q, -1);
}

// Per face, float32, for the page to recolour the split while the line is
// dragged: dense iff the value is below the line. A face the split did not
// put by its own log m (flat, doubly curved, left out) keeps its side:
// -inf dense, +inf sparse.
std::string previewBlob(const SplitResult& sp) {
  std::string s(4 * sp.log_m.size(), '\0');
  for (size_t f = 0; f < sp.log_m.size(); ++f) {
    float v = float(sp.log_m[f]);
    if (bool(sp.dense[f]) != (sp.log_m[f] < sp.threshold_log_m))
      v = sp.dense[f] ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
    std::memcpy(s.data() + 4 * f, &v, 4);
  }
  return s;
}

}  // namespace

SplitCache::SplitCache(const Mesh& mesh) : scaled_(normalized(mesh)), adj_(buildAdjacency(scaled_)), fm_(faceMetrics(scaled_)) {}

std::shared_ptr<const SplitCache::Info> SplitCache::get(const SplitParams& p) {
  const std::string k = key(p);
  std::lock_guard<std::mutex> lock(mu_);
  if (const auto it = cache_.find(k); it != cache_.end()) return it->second;
  const SplitResult sp = splitSparseDense(scaled_, adj_, fm_, p);
  ++computed_;
  auto info = std::make_shared<Info>();
  info->threshold_log_m = sp.threshold_log_m;
  const size_t n = sp.order.size();
  for (size_t i = 0; n > 0 && i < kCurvePoints; ++i)
    info->curve.push_back(sp.log_m[sp.order[i * (n - 1) / (kCurvePoints - 1)]]);
  info->preview = previewBlob(sp);
  if (cache_.size() >= kMaxEntries) cache_.clear();
  cache_[k] = info;
  return info;
}

void SplitCache::addJson(const SplitParams& p, nlohmann::json& j) {
  const auto sp = get(p);
  SplitParams a = p;
  a.log_m_threshold.reset();
  const auto automatic = get(a);
  a.rule = SplitRule::Paper;
  const auto paper = get(a);
  // The curve of the rule's own split: the line moves on it, the curve stays.
  const std::vector<double>& curve = automatic->curve;
  j["threshold_log_m"] = sp->threshold_log_m;
  j["log_m_range"] = {curve.empty() ? 0.0 : curve.front(), curve.empty() ? 0.0 : curve.back()};
  j["log_m_curve"] = curve;
  j["auto_log_m"] = automatic->threshold_log_m;
  j["paper_log_m"] = paper->threshold_log_m;
}

size_t SplitCache::computed() const {
  std::lock_guard<std::mutex> lock(mu_);
  return computed_;
}

}  // namespace cadseg::cli
