// Paper §3: dense and sparse region clustering.
//
// m = s_a * t_l (triangle area times longest/shortest edge ratio) on the
// mesh scaled so that the bounding box's longest edge is 1. The faces are
// sorted by log m and divided into a lower (dense) and an upper (sparse)
// part by one of the rules below; faces left out of the clustering (area
// below tiny_area, or degenerate) then take the side of their neighbours.
//
// This file is the driver: checks, the metric, the line (split_rules.h:
// paper_rule.cpp, robust_rule.cpp), the left-out faces, the robust rule's
// flat and doubly-curved corrections.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cadseg/error.h"
#include "cadseg/split.h"
#include "cluster/split_rules.h"

namespace cadseg {

namespace {

// Threshold between sorted positions k-1 and k: dense iff log m < threshold.
double thresholdAt(const std::vector<double>& sorted, size_t k) {
  if (sorted.empty()) return 0.0;
  if (k == 0) return sorted.front();
  if (k >= sorted.size()) return std::nextafter(sorted.back(), std::numeric_limits<double>::infinity());
  return 0.5 * (sorted[k - 1] + sorted[k]);
}

void checkParams(const SplitParams& p) {
  if (!(p.tiny_area >= 0) || !std::isfinite(p.tiny_area))
    throw Error("split: tiny_area must be a finite number >= 0 (paper: 1e-5)");
  if (p.log_m_threshold && !std::isfinite(*p.log_m_threshold))
    throw Error("split: the manual dividing value of log m must be finite");
  if (!(p.doubly_curved_ratio >= 0) || !std::isfinite(p.doubly_curved_ratio))
    throw Error("split: doubly_curved_ratio must be a finite number >= 0 (0 = off; 0.02 measured)");
  if (!(p.doubly_curved_min_deg >= 0 && p.doubly_curved_min_deg < 90) ||
      !(p.doubly_curved_smooth_deg > 0 && p.doubly_curved_smooth_deg <= 180))
    throw Error("split: doubly_curved_min_deg must be in [0, 90) and doubly_curved_smooth_deg in (0, 180] degrees");
  if (!(p.doubly_curved_plane_deg >= 0 && p.doubly_curved_plane_deg < 90))
    throw Error("split: doubly_curved_plane_deg must be in [0, 90) degrees (0.02 measured)");
}

// The dividing line over the clustered faces (r.order, their sorted log m
// in `sorted`): r.threshold_log_m and r.threshold_index. Returns the flat
// faces of the robust rule (empty otherwise).
std::vector<uint32_t> drawLine(const FaceMetrics& fm, const Adjacency& adj, const SplitParams& p,
                               const std::vector<double>& sorted, SplitResult& r) {
  std::vector<uint32_t> flat;
  if (p.rule == SplitRule::Paper) {
    r.threshold_log_m = p.log_m_threshold ? *p.log_m_threshold : thresholdAt(sorted, paperDividingIndex(sorted));
  } else {
    // Faces with a flat neighbourhood are planes whatever their m; the
    // line is drawn among the others (curved strips against blends).
    std::vector<double> curved;
    if (p.flat_deg > 0) {
      flat = detail::flatFaces(fm.normal, adj, p);
      std::vector<uint8_t> is_flat(fm.size(), 0);
      for (uint32_t f : flat) is_flat[f] = 1;
      for (size_t i = 0; i < sorted.size(); ++i)
        if (!is_flat[r.order[i]]) curved.push_back(sorted[i]);
    }
    // A manual value moves the Otsu line only: the flat and doubly-curved
    // tests stay, so the automatic value given by hand gives the automatic split.
    const std::vector<double>& v = curved.size() >= 2 ? curved : sorted;
    r.threshold_log_m = p.log_m_threshold ? *p.log_m_threshold : thresholdAt(v, detail::robustDividingIndex(v, {}));
  }
  r.threshold_index =
      static_cast<size_t>(std::lower_bound(sorted.begin(), sorted.end(), r.threshold_log_m) - sorted.begin());
  return flat;
}

// Left-out faces: by default, a tiny face goes by its own log m against the
// dividing value (it only stays out of the clustering, which it would
// distort; see SplitParams::tiny_by_neighbours), a degenerate face by its
// neighbours as below. With tiny_by_neighbours they take the side of their
// decided neighbours, weighted by shared edge length (count when all shared
// edges have zero length), in waves: a wave decides every left-out face
// with a decided neighbour from the faces decided before it, so the result
// is independent of face order. A tie, or a face with no decided face in
// its component, goes by its own log m against the threshold.
void sideOfLeftOut(const FaceMetrics& fm, const Adjacency& adj, const SplitParams& p, SplitResult& r) {
  const size_t nf = fm.size();
  std::vector<uint8_t> decided(nf, 1);
  for (uint32_t f : r.tiny) decided[f] = 0;
  std::vector<uint32_t> pending = r.tiny;
  std::vector<std::pair<uint32_t, uint8_t>> wave;
  if (!p.tiny_by_neighbours) {
    // Only the degenerate faces (no meaningful m) go by their neighbours.
    std::vector<uint8_t> is_deg(nf, 0);
    for (uint32_t f : r.degenerate) is_deg[f] = 1;
    pending.clear();
    for (uint32_t f : r.tiny) {
      if (is_deg[f]) pending.push_back(f);
      else { r.dense[f] = r.log_m[f] < r.threshold_log_m; decided[f] = 1; }
    }
  }
  while (!pending.empty()) {
    wave.clear();
    std::vector<uint32_t> rest;
    for (uint32_t f : pending) {
      double wd = 0, ws = 0;
      int cd = 0, cs = 0;
      adj.forEachNeighbour(f, [&](uint32_t g, uint32_t he_f, uint32_t) {
        if (!decided[g]) return;
        const double len = std::sqrt(fm.edge2(f, he_f % 3));  // the shared edge
        if (r.dense[g]) { wd += len; ++cd; } else { ws += len; ++cs; }
      });
      if (cd + cs == 0) { rest.push_back(f); continue; }
      uint8_t side;
      if (wd + ws > 0 && wd != ws) side = wd > ws;
      else if (wd + ws == 0 && cd != cs) side = cd > cs;
      else side = r.log_m[f] < r.threshold_log_m;
      wave.push_back({f, side});
    }
    if (wave.empty()) {
      for (uint32_t f : rest) r.dense[f] = r.log_m[f] < r.threshold_log_m;
      break;
    }
    for (auto [f, side] : wave) { r.dense[f] = side; decided[f] = 1; }
    pending.swap(rest);
  }
}

}  // namespace

SplitResult splitSparseDense(const Mesh& scaled, const Adjacency& adj, const SplitParams& p) {
  return splitSparseDense(scaled, adj, faceMetrics(scaled), p);
}

SplitResult splitSparseDense(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& fm, const SplitParams& p) {
  checkParams(p);
  const size_t nf = scaled.numFaces();
  if (adj.pair.size() != 3 * nf)
    throw Error("split: the adjacency does not belong to this mesh (rebuild it with buildAdjacency)");
  if (fm.size() != nf || fm.area.size() != nf || (nf > 0 && !fm.triangles))
    throw Error("split: the face metrics do not belong to this mesh (rebuild them with faceMetrics)");
  SplitResult r;
  detail::logMetricFromMetrics(fm, r.log_m, &r.degenerate);
  r.dense.assign(nf, 0);

  // Faces in the clustering: not degenerate and not tiny (paper's pre-processing).
  std::vector<uint8_t> left_out(nf, 0);
  for (uint32_t f : r.degenerate) left_out[f] = 1;
  for (size_t f = 0; f < nf; ++f)
    if (fm.area[f] < p.tiny_area) left_out[f] = 1;
  for (size_t f = 0; f < nf; ++f)
    if (left_out[f]) r.tiny.push_back(static_cast<uint32_t>(f));
  r.order = detail::sortByLogM(r.log_m, &left_out);  // by (log m, face id)

  if (p.no_split) {
    r.threshold_log_m = -std::numeric_limits<double>::infinity();
    r.threshold_index = 0;
    r.dense_count = 0;
    return r;
  }

  std::vector<double> sorted(r.order.size());
  for (size_t i = 0; i < sorted.size(); ++i) sorted[i] = r.log_m[r.order[i]];
  const std::vector<uint32_t> flat = drawLine(fm, adj, p, sorted, r);  // robust rule: flat faces (sparse)
  for (size_t i = 0; i < r.threshold_index; ++i) r.dense[r.order[i]] = 1;
  sideOfLeftOut(fm, adj, p, r);
  for (uint32_t f : flat) {
    r.flat_sparse += r.dense[f];
    r.dense[f] = 0;
  }
  // The doubly-curved test: a curved face the line put on the sparse side
  // whose neighbourhood on that side is not developable is a blend meshed
  // with large triangles. The walk stays on the sparse side so that a
  // cylinder strip ending at a (dense) fillet torus keeps its own circle.
  // Candidates: the clustered faces above the line, less the flat ones.
  if (p.rule == SplitRule::Robust && p.doubly_curved_ratio > 0) {
    std::vector<uint8_t> sparse_curved(nf, 0);
    for (size_t i = r.threshold_index; i < r.order.size(); ++i) sparse_curved[r.order[i]] = 1;
    for (uint32_t f : flat) sparse_curved[f] = 0;
    r.doubly_curved = detail::doublyCurvedFaces(fm.normal, adj, p, sparse_curved);
    for (uint32_t f : r.doubly_curved) r.dense[f] = 1;
  }
  r.dense_count = static_cast<size_t>(std::count(r.dense.begin(), r.dense.end(), uint8_t{1}));
  return r;
}

}  // namespace cadseg
