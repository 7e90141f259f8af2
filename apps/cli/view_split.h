// `cadseg view`'s §3 facts for the page (paper Figs. 3 and 9), computed once
// per split parameter set: the scaled mesh, its adjacency and face table once
// per run, then per parameter set one splitSparseDense giving the line, the
// sorted log m curve and the per-face preview the page recolours from while
// the line is dragged.
#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"
#include "cadseg/split.h"

namespace cadseg::cli {

class SplitCache {
 public:
  // mesh: welded, input units; must outlive the cache.
  explicit SplitCache(const Mesh& mesh);
  struct Info {
    double threshold_log_m = 0;
    std::vector<double> curve;  // kCurvePoints quantiles of the sorted log m
    std::string preview;        // float32 per face, see previewBlob in view_split.cpp
  };
  // The split of p, computed on first use (at most kMaxEntries kept).
  std::shared_ptr<const Info> get(const SplitParams& p);
  // Adds threshold_log_m, log_m_range, log_m_curve, auto_log_m (the rule's
  // own line: the manual value cleared) and paper_log_m (the paper's rule).
  void addJson(const SplitParams& p, nlohmann::json& j);
  static constexpr size_t kCurvePoints = 512, kMaxEntries = 16;
  // Splits computed so far (tests: a repeated request computes none).
  size_t computed() const;

 private:
  Mesh scaled_;
  Adjacency adj_;
  FaceMetrics fm_;
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<const Info>> cache_;
  size_t computed_ = 0;
};

}  // namespace cadseg::cli
