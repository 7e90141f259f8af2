// Paper §3: dense and sparse region clustering.
//
// m = s_a * t_l (triangle area times longest/shortest edge ratio) on the
// mesh scaled so that the bounding box's longest edge is 1. The faces are
// sorted by log m and divided into a lower (dense) and an upper (sparse)
// part by one of the rules below; faces left out of the clustering (area
// below tiny_area, or degenerate) then take the side of their neighbours.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <string>

#include "cadseg/error.h"
#include "cadseg/split.h"
#include "cluster/split_rules.h"

namespace cadseg {

namespace detail {

double logAddExp(double a, double b) {
  if (a < b) std::swap(a, b);
  if (b == -std::numeric_limits<double>::infinity()) return a;
  return a + std::log1p(std::exp(b - a));
}

double clusterDistance(double log_sum1, size_t n1, double log_sum2, size_t n2) {
  const double v1 = log_sum1 - std::log(static_cast<double>(n1));
  const double v2 = log_sum2 - std::log(static_cast<double>(n2));
  return std::fabs(v1 - v2);
}

static void checkSorted(const std::vector<double>& v) {
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw Error("split: log m value " + std::to_string(i) + " is not finite; pass finite values "
                  "(logMetric gives degenerate faces a finite value)");
    if (i > 0 && v[i] < v[i - 1])
      throw Error("split: the log m list is not sorted ascending at position " + std::to_string(i));
  }
}

size_t paperDividingIndexBruteForce(const std::vector<double>& v) {
  checkSorted(v);
  const size_t n = v.size();
  if (n < 2) return 0;
  // Clusters as (start, size, log sum of m), in list order.
  struct C { size_t start, size; double log_sum; };
  std::vector<C> cl;
  cl.reserve(n);
  for (size_t i = 0; i < n; ++i) cl.push_back({i, 1, v[i]});
  while (cl.size() > 2) {
    size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < cl.size(); ++i) {
      const double d = clusterDistance(cl[i].log_sum, cl[i].size, cl[i + 1].log_sum, cl[i + 1].size);
      if (d < best_d) { best_d = d; best = i; }
    }
    cl[best].log_sum = logAddExp(cl[best].log_sum, cl[best + 1].log_sum);
    cl[best].size += cl[best + 1].size;
    cl.erase(cl.begin() + static_cast<std::ptrdiff_t>(best) + 1);
  }
  return cl[0].size;
}

size_t otsuDividingIndex(const std::vector<double>& v, const std::vector<double>& w) {
  const size_t n = v.size();
  if (n < 2) return 0;
  auto wt = [&](size_t i) { return w.empty() ? 1.0 : w[i]; };
  double W = 0, S = 0;
  for (size_t i = 0; i < n; ++i) { W += wt(i); S += wt(i) * v[i]; }
  if (!(W > 0)) return 0;
  double w0 = 0, s0 = 0, best = -1;
  size_t best_k = 0;
  for (size_t k = 1; k < n; ++k) {
    w0 += wt(k - 1);
    s0 += wt(k - 1) * v[k - 1];
    if (v[k] == v[k - 1]) continue;  // never split equal values
    const double w1 = W - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double mu0 = s0 / w0, mu1 = (S - s0) / w1;
    const double between = w0 * w1 * (mu1 - mu0) * (mu1 - mu0);
    if (between > best) { best = between; best_k = k; }
  }
  return best_k;
}

// The robust rule: Otsu's two-class split of the sorted log m values, each
// face counting once (area weights were measured and are worse: the few
// large sparse faces then pull the line up into the sparse side). Otsu
// maximises the between-class variance, so a handful of outliers at either
// end cannot form a class of their own, the paper's rule's failure (an
// outlier cluster of one or a few faces above everything else). Measured
// with bench/split_quality.cpp on the shared data; see the note of the §3
// issue. The weights argument is kept for experiments.
size_t robustDividingIndex(const std::vector<double>& v, const std::vector<double>&) {
  return otsuDividingIndex(v, {});
}

}  // namespace detail

std::vector<double> logMetric(const Mesh& scaled, std::vector<uint32_t>* degenerate) {
  const size_t nf = scaled.numFaces();
  std::vector<double> out(nf);
  if (degenerate) degenerate->clear();
  for (size_t f = 0; f < nf; ++f) {
    const Vec3 &a = scaled.corner(f, 0), &b = scaled.corner(f, 1), &c = scaled.corner(f, 2);
    const double l0 = norm(b - a), l1 = norm(c - b), l2 = norm(a - c);
    const double lmin = std::min({l0, l1, l2}), lmax = std::max({l0, l1, l2});
    const double area = 0.5 * norm(cross(b - a, c - a));
    double lm = kDegenerateLogM;
    if (lmin > 0 && area > 0) {
      lm = std::log(area) + std::log(lmax / lmin);
      if (!std::isfinite(lm)) lm = kDegenerateLogM;  // non-finite input coordinates
    }
    if (lm == kDegenerateLogM && degenerate) degenerate->push_back(static_cast<uint32_t>(f));
    out[f] = lm;
  }
  return out;
}

// The paper's clustering in O(n log n). Every merge joins two neighbours of
// the sorted list; the merged value (a mean of the union) lies between the
// two values, so the list stays sorted and "insert back by value" never
// moves a cluster. Clusters are a doubly linked list over their first
// index; a min-heap holds (distance, left cluster start) for adjacent pairs,
// and entries made stale by a merge are skipped by a version check. Ties go
// to the leftmost pair, the same as the brute-force reference.
size_t paperDividingIndex(const std::vector<double>& v) {
  detail::checkSorted(v);
  const size_t n = v.size();
  if (n < 2) return 0;
  if (n > 0xFFFFFFF0u) throw Error("split: more than 4e9 faces are not supported");
  // Per cluster (indexed by its first position): log of the sum of m, size,
  // and its value log(mean m) = log_sum - log(size), computed as
  // clusterDistance does so the two implementations agree bit for bit.
  std::vector<uint32_t> next(n), prev(n), size(n, 1), version(n, 0);
  std::vector<double> log_sum(v), value(v);
  for (size_t i = 0; i < n; ++i) {
    next[i] = static_cast<uint32_t>(i + 1);
    prev[i] = i == 0 ? kNone : static_cast<uint32_t>(i - 1);
  }
  struct Entry {
    double d;
    uint32_t left, right, vl, vr;
    bool operator>(const Entry& o) const { return d != o.d ? d > o.d : left > o.left; }
  };
  std::vector<Entry> init;
  init.reserve(2 * n);
  for (uint32_t i = 0; i + 1 < n; ++i) init.push_back({std::fabs(v[i] - v[i + 1]), i, i + 1, 0, 0});
  // A 4-ary min-heap: half the depth of a binary heap and its children in
  // adjacent cache lines (the heap of 1M faces is tens of MB). The valid
  // entry for a pair is unique, so the pop order among equal keys does not
  // change the result.
  std::vector<Entry>& heap = init;
  auto less = [](const Entry& a, const Entry& b) { return b > a; };
  auto siftDown = [&](size_t i) {
    const size_t m = heap.size();
    const Entry x = heap[i];
    for (;;) {
      const size_t c0 = 4 * i + 1;
      if (c0 >= m) break;
      size_t best = c0;
      const size_t cend = std::min(c0 + 4, m);
      for (size_t c = c0 + 1; c < cend; ++c)
        if (less(heap[c], heap[best])) best = c;
      if (!less(heap[best], x)) break;
      heap[i] = heap[best];
      i = best;
    }
    heap[i] = x;
  };
  auto siftUp = [&](size_t i) {
    const Entry x = heap[i];
    while (i > 0) {
      const size_t parent = (i - 1) / 4;
      if (!less(x, heap[parent])) break;
      heap[i] = heap[parent];
      i = parent;
    }
    heap[i] = x;
  };
  for (size_t i = heap.size() / 4 + 1; i-- > 0;)
    if (i < heap.size()) siftDown(i);
  std::vector<uint8_t> alive(n, 1);
  size_t clusters = n;
  auto push = [&](uint32_t l, uint32_t r) {
    heap.push_back({std::fabs(value[l] - value[r]), l, r, version[l], version[r]});
    siftUp(heap.size() - 1);
  };
  while (clusters > 2) {
    const Entry e = heap.front();
    heap.front() = heap.back();
    heap.pop_back();
    if (!heap.empty()) siftDown(0);
    if (!alive[e.left] || !alive[e.right] || version[e.left] != e.vl || version[e.right] != e.vr) continue;
    const uint32_t l = e.left, r = e.right;
    log_sum[l] = detail::logAddExp(log_sum[l], log_sum[r]);
    size[l] += size[r];
    value[l] = log_sum[l] - std::log(static_cast<double>(size[l]));
    ++version[l];
    alive[r] = 0;
    next[l] = next[r];
    if (next[l] < n) prev[next[l]] = l;
    --clusters;
    if (prev[l] != kNone) push(prev[l], l);
    if (next[l] < n) push(l, next[l]);
  }
  return size[0];
}

namespace {

// Threshold between sorted positions k-1 and k: dense iff log m < threshold.
double thresholdAt(const std::vector<double>& sorted, size_t k) {
  if (sorted.empty()) return 0.0;
  if (k == 0) return sorted.front();
  if (k >= sorted.size()) return std::nextafter(sorted.back(), std::numeric_limits<double>::infinity());
  return 0.5 * (sorted[k - 1] + sorted[k]);
}

}  // namespace

SplitResult splitSparseDense(const Mesh& scaled, const Adjacency& adj, const SplitParams& p) {
  if (!(p.tiny_area >= 0) || !std::isfinite(p.tiny_area))
    throw Error("split: tiny_area must be a finite number >= 0 (paper: 1e-5)");
  if (p.log_m_threshold && !std::isfinite(*p.log_m_threshold))
    throw Error("split: the manual dividing value of log m must be finite");
  const size_t nf = scaled.numFaces();
  if (adj.pair.size() != 3 * nf)
    throw Error("split: the adjacency does not belong to this mesh (rebuild it with buildAdjacency)");
  SplitResult r;
  r.log_m = logMetric(scaled, &r.degenerate);
  r.dense.assign(nf, 0);
  const std::vector<double> area = faceAreas(scaled);

  // Faces in the clustering: not degenerate and not tiny (paper's pre-processing).
  std::vector<uint8_t> left_out(nf, 0);
  for (uint32_t f : r.degenerate) left_out[f] = 1;
  for (size_t f = 0; f < nf; ++f)
    if (area[f] < p.tiny_area) left_out[f] = 1;
  for (size_t f = 0; f < nf; ++f)
    if (left_out[f]) r.tiny.push_back(static_cast<uint32_t>(f));
  for (size_t f = 0; f < nf; ++f)
    if (!left_out[f]) r.order.push_back(static_cast<uint32_t>(f));
  std::sort(r.order.begin(), r.order.end(), [&](uint32_t a, uint32_t b) {
    return r.log_m[a] != r.log_m[b] ? r.log_m[a] < r.log_m[b] : a < b;
  });

  if (p.no_split) {
    r.threshold_log_m = -std::numeric_limits<double>::infinity();
    r.threshold_index = 0;
    r.dense_count = 0;
    return r;
  }

  std::vector<double> sorted(r.order.size());
  for (size_t i = 0; i < sorted.size(); ++i) sorted[i] = r.log_m[r.order[i]];
  if (p.log_m_threshold) {
    r.threshold_log_m = *p.log_m_threshold;
    r.threshold_index = static_cast<size_t>(std::lower_bound(sorted.begin(), sorted.end(), r.threshold_log_m) -
                                            sorted.begin());
  } else {
    size_t k = 0;
    if (p.rule == SplitRule::Paper) {
      k = paperDividingIndex(sorted);
    } else {
      std::vector<double> w(sorted.size());
      for (size_t i = 0; i < w.size(); ++i) w[i] = area[r.order[i]];
      k = detail::robustDividingIndex(sorted, w);
    }
    r.threshold_log_m = thresholdAt(sorted, k);
    r.threshold_index = static_cast<size_t>(std::lower_bound(sorted.begin(), sorted.end(), r.threshold_log_m) -
                                            sorted.begin());
  }
  for (size_t i = 0; i < r.threshold_index; ++i) r.dense[r.order[i]] = 1;

  // Left-out faces: by default, a tiny face goes by its own log m against the
  // dividing value (it only stays out of the clustering, which it would
  // distort; see SplitParams::tiny_by_neighbours), a degenerate face by its
  // neighbours as below. With
  // tiny_by_neighbours they take the side of their decided neighbours, weighted by
  // shared edge length (count when all shared edges have zero length), in
  // waves: a wave decides every left-out face with a decided neighbour from
  // the faces decided before it, so the result is independent of face order.
  // A tie, or a face with no decided face in its component, goes by its own
  // log m against the threshold.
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
        const Vec3& a = scaled.positions[scaled.triangles[f][he_f % 3]];
        const Vec3& b = scaled.positions[scaled.triangles[f][(he_f % 3 + 1) % 3]];
        const double len = norm(b - a);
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
  r.dense_count = static_cast<size_t>(std::count(r.dense.begin(), r.dense.end(), uint8_t{1}));
  return r;
}

}  // namespace cadseg
