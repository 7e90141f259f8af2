// Paper §5.2: mean shift on the mean-curvature field x = (P, c) in R^4 with
// the flat kernel g (1 inside both windows |P − P_i| <= h_g and
// |c − c_i| <= h_c, 0 outside), y ← mean of the points in the window until
// the shift is below tolerance. Points whose modes coincide (within
// mode_merge · bandwidth, transitively) form one cluster.
//
// Cost: h_g = 0.3 l_m windows hold a large part of a strip, so a naive sum is
// O(n) per step. The window sum comes from a k-d tree with per-node sums
// (WindowSumTree, its nodes shaped like the h_g × h_c window): exact for
// the paper's kernel. The number of trajectories
// is capped (MeanShiftParams::max_seeds, binning documented there); below
// the cap every point runs its own trajectory as in the paper.
#include "mesh/union_find.h"
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "cadseg/dense.h"
#include "cadseg/error.h"
#include "cadseg/progress.h"
#include "dense/kdtree.h"

namespace cadseg {

namespace {

// Seeds: every point, or (above the cap) the means of occupied bins;
// seed_of: per point, the seed whose mode it takes.
std::vector<std::array<double, 4>> seedPoints(const std::vector<Vec3>& P, const std::vector<double>& c, double h_g,
                                              double h_c, const MeanShiftParams& params,
                                              std::vector<uint32_t>& seed_of) {
  const size_t n = P.size();
  std::vector<std::array<double, 4>> seeds;
  seed_of.resize(n);
  if (n <= std::max<size_t>(1, params.max_seeds)) {
    seeds.resize(n);
    for (size_t i = 0; i < n; ++i) { seeds[i] = {P[i].x, P[i].y, P[i].z, c[i]}; seed_of[i] = static_cast<uint32_t>(i); }
  } else {
    double cell = std::max(params.seed_cell, 1e-6);
    for (;;) {
      std::map<std::array<int64_t, 4>, uint32_t> bins;
      std::vector<std::array<double, 5>> acc;
      bool too_many = false;
      for (size_t i = 0; i < n && !too_many; ++i) {
        const std::array<int64_t, 4> key = {
            static_cast<int64_t>(std::floor(P[i].x / (cell * h_g))), static_cast<int64_t>(std::floor(P[i].y / (cell * h_g))),
            static_cast<int64_t>(std::floor(P[i].z / (cell * h_g))), static_cast<int64_t>(std::floor(c[i] / (cell * h_c)))};
        auto [it, fresh] = bins.try_emplace(key, static_cast<uint32_t>(acc.size()));
        if (fresh) {
          acc.push_back({0, 0, 0, 0, 0});
          if (acc.size() > params.max_seeds) too_many = true;
        }
        auto& a = acc[it->second];
        a[0] += P[i].x; a[1] += P[i].y; a[2] += P[i].z; a[3] += c[i]; a[4] += 1;
        seed_of[i] = it->second;
      }
      if (too_many) { cell *= 2; continue; }
      seeds.resize(acc.size());
      for (size_t s = 0; s < acc.size(); ++s)
        seeds[s] = {acc[s][0] / acc[s][4], acc[s][1] / acc[s][4], acc[s][2] / acc[s][4], acc[s][3] / acc[s][4]};
      break;
    }
  }
  return seeds;
}

// Replaces pts by its distinct values (ascending); index_of[i]: the
// position of the original pts[i] among them.
void distinctModes(std::vector<std::array<double, 4>>& pts, std::vector<uint32_t>& index_of) {
  std::vector<uint32_t> order(pts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<uint32_t>(i);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return pts[a] < pts[b] || (pts[a] == pts[b] && a < b); });
  std::vector<std::array<double, 4>> out;
  index_of.resize(pts.size());
  for (uint32_t i : order) {
    if (out.empty() || !(out.back() == pts[i])) out.push_back(pts[i]);
    index_of[i] = static_cast<uint32_t>(out.size() - 1);
  }
  pts = std::move(out);
}

}  // namespace

MeanShiftResult meanShift(const std::vector<Vec3>& P, const std::vector<double>& c, double h_g, double h_c,
                          const MeanShiftParams& params) {
  if (P.size() != c.size()) throw Error("meanShift: positions and curvatures differ in length");
  if (!(h_g > 0) || !(h_c > 0) || !std::isfinite(h_g) || !std::isfinite(h_c))
    throw Error("meanShift: bandwidths h_g and h_c must be positive and finite (check beta_g, beta_c)");
  if (!(params.tolerance > 0) || params.max_iterations < 1 || !(params.mode_merge >= 0))
    throw Error("meanShift: tolerance must be > 0, max_iterations >= 1, mode_merge >= 0");
  const size_t n = P.size();
  MeanShiftResult res;
  res.cluster.assign(n, -1);
  if (n == 0) return res;
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(c[i]) || !std::isfinite(P[i].x) || !std::isfinite(P[i].y) || !std::isfinite(P[i].z))
      throw Error("meanShift: non-finite input point");

  std::vector<uint32_t> seed_of;
  const std::vector<std::array<double, 4>> seeds = seedPoints(P, c, h_g, h_c, params, seed_of);
  res.seeds = seeds.size();

  const dense::WindowSumTree tree(P, c, h_g / h_c);
  std::vector<std::array<double, 4>> modes(seeds.size());
  std::vector<int> iters(seeds.size(), 0);
  const double tg = params.tolerance * h_g, tc = params.tolerance * h_c;
  // The trajectories run in lockstep, one iteration per round; where two
  // reach the same state (bit for bit: the flat kernel's windows often hold
  // the same points) in the same round, their futures are the same, so
  // only the first (by seed index) goes on and the other takes its mode.
  // The modes are those of every trajectory run on its own.
  std::vector<std::array<double, 4>> state = seeds;
  std::vector<uint32_t> alias(seeds.size());  // seed -> the seed whose trajectory it took over (itself: own)
  std::vector<uint32_t> active(seeds.size());
  for (size_t s = 0; s < seeds.size(); ++s) alias[s] = active[s] = static_cast<uint32_t>(s);
  std::vector<uint8_t> finished(seeds.size(), 0);
  const int threads = params.threads > 0 ? params.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  auto byState = [&](uint32_t a, uint32_t b) { return state[a] < state[b] || (state[a] == state[b] && a < b); };
  for (int it = 1; it <= params.max_iterations && !active.empty(); ++it) {
    auto step = [&](const tbb::blocked_range<size_t>& range) {
      if (params.monitor) params.monitor->poll();  // may throw Cancelled
      for (size_t i = range.begin(); i < range.end(); ++i) {
        const uint32_t s = active[i];
        const Vec3 y{state[s][0], state[s][1], state[s][2]};
        const double yc = state[s][3];
        const auto w = tree.window(y, yc, h_g, h_c);
        iters[s] = it;
        if (!(w.count > 0)) { finished[s] = 1; continue; }  // empty window: stay (cannot happen for a point seed)
        const Vec3 ny = w.p / w.count;
        const double nc = w.c / w.count;
        finished[s] = norm(ny - y) <= tg && std::abs(nc - yc) <= tc;
        state[s] = {ny.x, ny.y, ny.z, nc};
      }
    };
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<size_t>(0, active.size(), 64), step); });
    res.windows += active.size();
    std::erase_if(active, [&](uint32_t s) { return finished[s] != 0; });
    std::sort(active.begin(), active.end(), byState);
    size_t kept = 0;
    for (size_t i = 0; i < active.size(); ++i) {
      if (kept > 0 && state[active[i]] == state[active[kept - 1]]) {
        alias[active[i]] = active[kept - 1];
        continue;
      }
      active[kept++] = active[i];
    }
    active.resize(kept);
    std::sort(active.begin(), active.end());
  }
  for (size_t s = 0; s < seeds.size(); ++s) {
    uint32_t r = static_cast<uint32_t>(s);
    while (alias[r] != r) r = alias[r];
    modes[s] = state[r];
    iters[s] = iters[r];
  }
  res.iterations = *std::max_element(iters.begin(), iters.end());

  // Group coinciding modes: scaled so both tolerances become mode_merge.
  // Trajectories mostly end on bit-identical modes (thousands of seeds, tens
  // of distinct modes); identical modes are linked at distance 0, so the
  // neighbour queries run on the distinct ones only: same components.
  std::vector<std::array<double, 4>> scaled(modes.size());
  for (size_t s = 0; s < modes.size(); ++s)
    scaled[s] = {modes[s][0] / h_g, modes[s][1] / h_g, modes[s][2] / h_g, modes[s][3] / h_c};
  // (mode_merge 0 links nothing, not even identical modes: kept as it was.)
  std::vector<uint32_t> distinct_of(scaled.size());  // per seed: its mode's index in scaled
  for (size_t s = 0; s < scaled.size(); ++s) distinct_of[s] = static_cast<uint32_t>(s);
  if (params.mode_merge > 0) distinctModes(scaled, distinct_of);
  UnionFind uf(scaled.size());
  {
    const dense::PointIndex<4> index(scaled);
    const double m = params.mode_merge;
    // Neighbour queries in parallel (each mode's list by index); the unions
    // after, in mode order. (The components do not depend on that order.)
    std::vector<std::vector<uint32_t>> links(scaled.size());
    auto query = [&](const tbb::blocked_range<size_t>& range) {
      std::vector<uint32_t> hits;
      for (size_t s = range.begin(); s < range.end(); ++s) {
        index.radius(scaled[s], m * std::sqrt(2.0), hits);
        for (uint32_t t : hits) {
          if (t == s) continue;
          const double dg = std::sqrt((scaled[s][0] - scaled[t][0]) * (scaled[s][0] - scaled[t][0]) +
                                      (scaled[s][1] - scaled[t][1]) * (scaled[s][1] - scaled[t][1]) +
                                      (scaled[s][2] - scaled[t][2]) * (scaled[s][2] - scaled[t][2]));
          if (dg <= m && std::abs(scaled[s][3] - scaled[t][3]) <= m) links[s].push_back(t);
        }
      }
    };
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<size_t>(0, scaled.size(), 256), query); });
    for (size_t s = 0; s < scaled.size(); ++s)
      for (uint32_t t : links[s]) uf.unite(static_cast<uint32_t>(s), t);
  }
  // Number clusters by first point.
  std::vector<int32_t> label_of_root(scaled.size(), -1);
  int32_t next = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t root = uf.find(distinct_of[seed_of[i]]);
    if (label_of_root[root] < 0) label_of_root[root] = next++;
    res.cluster[i] = label_of_root[root];
  }
  res.num_clusters = static_cast<size_t>(next);
  return res;
}

}  // namespace cadseg
