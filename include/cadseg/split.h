// Paper §3: sparse / dense split of the faces by clustering log m,
// m = s_a * t_l (area x longest/shortest edge ratio) on the scaled mesh.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"

namespace cadseg {

enum class SplitRule {
  Paper,   // §3 exactly: agglomerative clustering of the sorted list to two clusters
  Robust,  // cadseg default: Otsu two-class split of the sorted log m (src/cluster/split.cpp)
};

struct SplitParams {
  SplitRule rule = SplitRule::Robust;
  // Paper §3 pre-processing: faces with area below this (scaled mesh, where
  // the bounding box's longest edge is 1) stay out of the clustering and
  // then take the side of their neighbours.
  double tiny_area = 1e-5;
  // Side of the faces left out (tiny or degenerate). false (default): their
  // own log m against the dividing value (degenerate faces: their
  // neighbours' side). true: the side of their
  // neighbours, by shared edge length, in waves from the clustered faces.
  // Measured on the shared data (bench/split_quality.cpp), neighbours put
  // whole small blends on the sparse side: a blend made of tiny faces is
  // bordered by sparse plane and cylinder faces, so it floods from them.
  bool tiny_by_neighbours = false;
  // Manual dividing line (paper Fig. 9): natural log of m in the scaled
  // mesh; faces with log m below it are dense. Overrides the rule.
  std::optional<double> log_m_threshold;
  // Skip the split: every face is sparse (paper Fig. 10, Algorithm 1 alone).
  bool no_split = false;
};

struct SplitResult {
  std::vector<uint8_t> dense;      // per face: 1 dense, 0 sparse
  std::vector<double> log_m;       // per face natural log of m (finite; see degenerate)
  std::vector<uint32_t> order;     // clustered faces sorted by (log m, face id)
  double threshold_log_m = 0;      // dividing value: dense iff log m < threshold
  size_t threshold_index = 0;      // number of faces of `order` on the dense side
  std::vector<uint32_t> tiny;      // faces left out of the clustering (area < tiny_area)
  std::vector<uint32_t> degenerate;// faces with a zero-length edge or zero area
  size_t dense_count = 0;
};

// mesh must be in the scaled frame (normalized()). Deterministic.
SplitResult splitSparseDense(const Mesh& scaled, const Adjacency& adj, const SplitParams& params = {});

// The metric alone: m per face and its log (degenerate faces get
// log m = kDegenerateLogM, far below every real face, and are flagged).
inline constexpr double kDegenerateLogM = -1000.0;
std::vector<double> logMetric(const Mesh& scaled, std::vector<uint32_t>* degenerate = nullptr);

// Index k (0..values.size()) dividing the ascending `values` per the paper's
// agglomerative rule: values[0..k) form the lower cluster. O(n log n).
size_t paperDividingIndex(const std::vector<double>& sorted_log_m);

}  // namespace cadseg
