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
#include <cstring>
#include <string>

#include <Eigen/Dense>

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
// issue. The weights argument is kept for experiments. With the flat test
// (SplitParams::flat_deg) the values are those of the faces whose
// neighbourhood turns: curved strips against blends. Area weights to a power
// γ trade one side for the other there (real/: sparse 0.944 / dense 0.824 at
// γ = 0, 0.918 / 0.861 at 0.5, 0.855 / 0.921 at 1); no γ gives both 0.9.
// What the line cannot see, blends meshed as coarsely as the strips, the
// doubly-curved test after it finds (SplitParams::doubly_curved_ratio):
// real/ 0.912 / 0.903 with it.
size_t robustDividingIndex(const std::vector<double>& v, const std::vector<double>&) {
  return otsuDividingIndex(v, {});
}

}  // namespace detail

namespace detail {

// One pass: the metric and the area (the same expression as faceArea, so
// the tiny-face test sees the same values). The shortest and longest edge
// are picked on squared lengths (sqrt is monotone: the same two lengths).
void logMetricAndArea(const Mesh& scaled, std::vector<double>& log_m, std::vector<double>* area,
                      std::vector<uint32_t>* degenerate) {
  const size_t nf = scaled.numFaces();
  log_m.resize(nf);
  if (area) area->resize(nf);
  if (degenerate) degenerate->clear();
  const Vec3* pos = scaled.positions.data();
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = scaled.triangles[f];
    const Vec3 &a = pos[t[0]], &b = pos[t[1]], &c = pos[t[2]];
    const Vec3 e0 = b - a, e1 = c - b, e2 = a - c;
    const double q0 = norm2(e0), q1 = norm2(e1), q2 = norm2(e2);
    const double qmin = std::min({q0, q1, q2}), qmax = std::max({q0, q1, q2});
    const double ar = 0.5 * norm(cross(e0, c - a));
    if (area) (*area)[f] = ar;
    double lm = kDegenerateLogM;
    if (qmin > 0 && ar > 0) {
      lm = std::log(ar) + std::log(std::sqrt(qmax) / std::sqrt(qmin));
      if (!std::isfinite(lm)) lm = kDegenerateLogM;  // non-finite input coordinates
    }
    if (lm == kDegenerateLogM && degenerate) degenerate->push_back(static_cast<uint32_t>(f));
    log_m[f] = lm;
  }
}

// Stable LSD radix sort of (key, face) on 11-bit digits of the 64-bit
// order-preserving image of the double; digits equal on all faces are
// skipped. Faces enter in id order, so equal values stay in id order.
std::vector<uint32_t> sortByLogM(const std::vector<double>& log_m, const std::vector<uint8_t>* left_out) {
  struct KV {
    uint64_t key;
    uint32_t face;
  };
  std::vector<KV> a, b;
  a.reserve(log_m.size());
  for (size_t f = 0; f < log_m.size(); ++f) {
    if (left_out && (*left_out)[f]) continue;
    const double x = log_m[f] + 0.0;  // -0 as +0, as the comparison sees them
    uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    u = (u >> 63) ? ~u : (u | (uint64_t{1} << 63));
    a.push_back({u, static_cast<uint32_t>(f)});
  }
  const size_t n = a.size();
  constexpr int kBits = 11, kPasses = 6;
  constexpr size_t kBuckets = size_t{1} << kBits;
  std::vector<uint32_t> hist(kPasses * kBuckets, 0);
  for (const KV& e : a)
    for (int p = 0; p < kPasses; ++p) ++hist[p * kBuckets + ((e.key >> (p * kBits)) & (kBuckets - 1))];
  b.resize(n);
  for (int p = 0; p < kPasses; ++p) {
    uint32_t* h = &hist[p * kBuckets];
    const uint32_t first = static_cast<uint32_t>(n ? (a[0].key >> (p * kBits)) & (kBuckets - 1) : 0);
    if (h[first] == n) continue;  // one digit value: order unchanged
    uint32_t sum = 0;
    for (size_t k = 0; k < kBuckets; ++k) {
      const uint32_t c = h[k];
      h[k] = sum;
      sum += c;
    }
    for (const KV& e : a) b[h[(e.key >> (p * kBits)) & (kBuckets - 1)]++] = e;
    a.swap(b);
  }
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = a[i].face;
  return order;
}

}  // namespace detail

std::vector<double> logMetric(const Mesh& scaled, std::vector<uint32_t>* degenerate) {
  std::vector<double> out;
  detail::logMetricAndArea(scaled, out, nullptr, degenerate);
  return out;
}

namespace detail {

namespace {

// The clusters of the sorted list, merged with the arithmetic of the
// brute-force reference, so the values agree bit for bit.
struct Clusters {
  // One record per cluster, indexed by its first position: the greedy
  // touches a few clusters anywhere in the list per merge, so a cluster's
  // fields share one cache line, and the heap loop prefetches the records
  // of the likely next merge (measured on bench_split: -30% of the heap's
  // time; the misses on these records were the largest cost).
  struct C {
    double log_sum, value;
    uint32_t next, prev, size, pad;
  };
  std::vector<C> c;
  explicit Clusters(const std::vector<double>& v) : c(v.size()) {
    const size_t n = v.size();
    for (size_t i = 0; i < n; ++i)
      c[i] = {v[i], v[i], static_cast<uint32_t>(i + 1), i == 0 ? kNone : static_cast<uint32_t>(i - 1), 1, 0};
  }
  uint32_t next(uint32_t i) const { return c[i].next; }
  uint32_t prev(uint32_t i) const { return c[i].prev; }
  uint32_t size(uint32_t i) const { return c[i].size; }
  double value(uint32_t i) const { return c[i].value; }
  void prefetch(uint32_t i) const { __builtin_prefetch(&c[i]); }
  // Merges cluster r into its left neighbour l; returns the merged value.
  double merge(uint32_t l, uint32_t r) {
    C& L = c[l];
    const C& R = c[r];
    L.log_sum = logAddExp(L.log_sum, R.log_sum);
    L.size += R.size;
    L.value = L.log_sum - std::log(static_cast<double>(L.size));
    L.next = R.next;
    if (L.next < c.size()) c[L.next].prev = l;
    return L.value;
  }
  double dist(uint32_t a, uint32_t b) const { return std::fabs(c[a].value - c[b].value); }
};


}  // namespace

// Local-minimum merging in O(n). A pair of neighbouring clusters whose
// distance is below its left neighbour pair's and not above its right
// neighbour pair's is merged by the greedy rule too, with the same two
// clusters: its own distance does not change until it merges, and as long
// as every merged value lies between its parts (the list stays sorted) its
// neighbour pairs' distances only grow, and merging it early leaves the
// order of the other greedy merges unchanged (ties included: a tie goes to
// the leftmost pair, and the pair on the right can only tie). So merging
// such pairs in any order, down to two clusters, reaches the greedy's state.
// A cursor c walks the list keeping the pair distances up to c strictly
// decreasing; the pair left of c is then such a pair as soon as the pair
// right of c is not smaller (or c is the last cluster).
// Rounding can put a merged value an ulp outside its parts (equal values
// are common in CAD meshes); the argument then does not hold, and this
// returns kNoIndex for the exact heap below to decide.
size_t paperDividingIndexChain(const std::vector<double>& v) {
  const size_t n = v.size();
  if (n < 2) return 0;
  Clusters cl(v);
  size_t clusters = n;
  uint32_t c = 1;
  while (clusters > 2) {
    const uint32_t p = cl.prev(c), nx = cl.next(c);
    const double d_left = cl.dist(p, c);
    if (nx < n && d_left > cl.dist(c, nx)) {  // pair distances still decreasing: extend
      c = nx;
      continue;
    }
    const double lo = cl.value(p), hi = cl.value(c);
    const double val = cl.merge(p, c);
    if (!(val >= lo && val <= hi)) return kNoIndex;
    --clusters;
    // The merged cluster's left pair grew; step back if it is no longer
    // below the pair on its left. The cursor always has a left neighbour.
    c = p;
    const uint32_t pp = cl.prev(p);
    if (pp == kNone) {
      c = cl.next(p);
    } else if (cl.prev(pp) != kNone && cl.dist(cl.prev(pp), pp) <= cl.dist(pp, p)) {
      c = pp;
    }
  }
  return cl.size(0);
}

// The exact greedy: an indexed 4-ary min-heap over the adjacent pairs (one
// entry per pair, keyed by distance then left cluster start, the brute-force
// tie-break), each pair named by its left cluster's first index; a merge
// removes one pair and re-keys its two neighbour pairs in place. O(n log n),
// no allocation after the start, no assumption on the rounding.
size_t paperDividingIndexHeap(const std::vector<double>& v) {
  const size_t n = v.size();
  if (n < 2) return 0;
  Clusters cl(v);
  // An entry is one integer: the distance's bits (a double >= 0 orders as
  // its bits) above the pair's id, so (distance, leftmost) is a plain
  // integer comparison.
  __extension__ typedef unsigned __int128 Key;
  auto keyOf = [](double d, uint32_t id) {
    uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return (Key{u} << 32) | id;
  };
  auto idOf = [](Key k) { return static_cast<uint32_t>(k); };
  const size_t m0 = n - 1;
  // Children 4i+1..4i+4 share one cache line: the array starts 48 bytes
  // into a line (16-byte entries), so entry 1 starts a line.
  std::vector<Key> store(m0 + 8);
  Key* heap = store.data();
  while ((reinterpret_cast<uintptr_t>(heap) & 63) != 48) ++heap;
  std::vector<uint32_t> pos(n, kNone);
  for (uint32_t i = 0; i < m0; ++i) heap[i] = keyOf(std::fabs(v[i] - v[i + 1]), i);
  size_t m = m0;
  // Deep sifts are bound by memory: the children's line is fetched
  // together with the grandchildren's four lines, ahead of the comparisons.
  auto siftDown = [&](size_t i) {
    const Key x = heap[i];
    for (;;) {
      const size_t c0 = 4 * i + 1;
      if (c0 >= m) break;
      const size_t g0 = 4 * c0 + 1;
      if (g0 < m) {
        __builtin_prefetch(heap + g0);
        __builtin_prefetch(heap + g0 + 4);
        __builtin_prefetch(heap + g0 + 8);
        __builtin_prefetch(heap + g0 + 12);
      }
      size_t best = c0;
      const size_t cend = std::min(c0 + 4, m);
      for (size_t k = c0 + 1; k < cend; ++k)
        if (heap[k] < heap[best]) best = k;
      if (!(heap[best] < x)) break;
      heap[i] = heap[best];
      pos[idOf(heap[i])] = static_cast<uint32_t>(i);
      i = best;
    }
    heap[i] = x;
    pos[idOf(x)] = static_cast<uint32_t>(i);
  };
  auto siftUp = [&](size_t i) {
    const Key x = heap[i];
    while (i > 0) {
      const size_t parent = (i - 1) / 4;
      if (!(x < heap[parent])) break;
      heap[i] = heap[parent];
      pos[idOf(heap[i])] = static_cast<uint32_t>(i);
      i = parent;
    }
    heap[i] = x;
    pos[idOf(x)] = static_cast<uint32_t>(i);
  };
  auto update = [&](size_t i) {
    if (i > 0 && heap[i] < heap[(i - 1) / 4]) siftUp(i);
    else siftDown(i);
  };
  auto rekey = [&](uint32_t id, double d) {
    const size_t i = pos[id];
    heap[i] = keyOf(d, id);
    update(i);
  };
  auto erase = [&](uint32_t id) {
    const size_t i = pos[id];
    pos[id] = kNone;
    --m;
    if (i == m) return;
    heap[i] = heap[m];
    pos[idOf(heap[i])] = static_cast<uint32_t>(i);
    update(i);
  };
  for (size_t i = m / 4 + 1; i-- > 0;)
    if (i < m) siftDown(i);
  for (size_t i = 0; i < m; ++i) pos[idOf(heap[i])] = static_cast<uint32_t>(i);
  for (size_t clusters = n; clusters > 2; --clusters) {
    const uint32_t l = idOf(heap[0]), r = cl.next(l);
    // The next pair to merge is most often a child of the root now: fetch
    // those clusters' records while this merge runs.
    for (size_t k = 1; k <= 4 && k < m; ++k) cl.prefetch(idOf(heap[k]));
    const uint32_t nx = cl.next(r);
    if (nx < n) erase(r);  // pair (r, nx) becomes pair (l, nx)
    cl.merge(l, r);
    if (nx < n) rekey(l, cl.dist(l, nx));
    else erase(l);
    const uint32_t pl = cl.prev(l);
    if (pl != kNone) rekey(pl, cl.dist(pl, l));
  }
  return cl.size(0);
}

}  // namespace detail

// The paper's clustering: the O(n) local-minimum merging where the
// rounding keeps every merged value between its parts, else the exact
// O(n log n) heap. Both give the brute-force reference's index. Equal or
// ulp-close values (repeated triangles, common in CAD tessellations) make
// the merging hand over, typically late in its run; it costs a few percent
// of the heap's time.
size_t paperDividingIndex(const std::vector<double>& v) {
  detail::checkSorted(v);
  if (v.size() < 2) return 0;
  if (v.size() > 0xFFFFFFF0u) throw Error("split: more than 4e9 faces are not supported");
  const size_t k = detail::paperDividingIndexChain(v);
  return k != detail::kNoIndex ? k : detail::paperDividingIndexHeap(v);
}

namespace detail {

// Walks the faces within `rings` edge rings of f, reached across edges whose
// dihedral angle is below the smooth limit (cos_smooth, on the unit normals
// n) and, where `allowed` is given, only through allowed faces; calls
// visit(h) for each face reached (not f itself) until it returns false.
// stamp (one entry per face, holding no f before the call) marks the faces
// reached, so each face's walk is its own and the result does not depend on
// the order of the faces.
template <class Visit>
void walkSmoothRings(const Adjacency& adj, const std::vector<Vec3>& n, uint32_t f, uint32_t rings, double cos_smooth,
                     const std::vector<uint8_t>* allowed, std::vector<uint32_t>& stamp, std::vector<uint32_t>& cur,
                     std::vector<uint32_t>& next, Visit&& visit) {
  bool go = true;
  cur.assign(1, f);
  stamp[f] = f;
  for (uint32_t ring = 0; ring < rings && go && !cur.empty(); ++ring) {
    next.clear();
    for (uint32_t g : cur) {
      adj.forEachNeighbour(g, [&](uint32_t h, uint32_t, uint32_t) {
        if (!go || stamp[h] == f || norm2(n[h]) == 0 || (allowed && !(*allowed)[h])) return;
        if (dot(n[g], n[h]) < cos_smooth) return;  // across a crease: another surface
        stamp[h] = f;
        go = visit(h);
        next.push_back(h);
      });
      if (!go) break;
    }
    cur.swap(next);
  }
}

// The flat-neighbourhood test of SplitParams::flat_deg; returns the flat
// faces ascending (a face needs at least one smooth neighbour to count as
// flat).
std::vector<uint32_t> flatFaces(const std::vector<Vec3>& n, const Adjacency& adj, const SplitParams& p) {
  const size_t nf = n.size();
  const double cos_flat = std::cos(p.flat_deg * M_PI / 180.0);
  const double cos_smooth = std::cos(p.flat_smooth_deg * M_PI / 180.0);
  std::vector<uint32_t> stamp(nf, kNone), cur, next, out;
  for (uint32_t f = 0; f < nf; ++f) {
    if (norm2(n[f]) == 0) continue;
    bool flat = true;
    size_t reached = 0;
    walkSmoothRings(adj, n, f, p.flat_rings, cos_smooth, nullptr, stamp, cur, next, [&](uint32_t h) {
      ++reached;
      flat = dot(n[f], n[h]) >= cos_flat;
      return flat;
    });
    // A face with no smooth neighbour gives no evidence: m decides.
    if (flat && reached > 0) out.push_back(f);
  }
  return out;
}

// Whether the faces reached from f across edges, through faces whose unit
// normals are within cos_plane of f's, number at least `want` (f included):
// f is a facet of a plane, not one of a curved surface's two-triangle quads
// (SplitParams::doubly_curved_plane_faces). stamp as in walkSmoothRings;
// the walk stops as soon as the count is reached.
bool coplanarPatchReaches(const Adjacency& adj, const std::vector<Vec3>& n, uint32_t f, uint32_t want,
                          double cos_plane, std::vector<uint32_t>& stamp, std::vector<uint32_t>& todo) {
  size_t patch = 1;
  stamp[f] = f;
  todo.assign(1, f);
  while (!todo.empty() && patch < want) {
    const uint32_t g = todo.back();
    todo.pop_back();
    adj.forEachNeighbour(g, [&](uint32_t h, uint32_t, uint32_t) {
      if (stamp[h] == f || patch >= want || dot(n[f], n[h]) < cos_plane) return;
      stamp[h] = f;
      ++patch;
      todo.push_back(h);
    });
  }
  return patch >= want;
}

bool offOneGaussCircle(const std::vector<Vec3>& n, const std::vector<uint32_t>& faces, const SplitParams& p) {
  if (faces.size() < 4) return false;  // three normals always lie on a circle
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (uint32_t g : faces) mean += Eigen::Vector3d(n[g].x, n[g].y, n[g].z);
  mean /= static_cast<double>(faces.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (uint32_t g : faces) {
    const Eigen::Vector3d d = Eigen::Vector3d(n[g].x, n[g].y, n[g].z) - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(faces.size());
  // Ascending; ev[0] is the mean squared distance of the normals from the
  // plane of their best circle.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov, Eigen::EigenvaluesOnly);  // closed form for 3x3
  const Eigen::Vector3d ev = es.eigenvalues();
  const double min_rms = std::sin(p.doubly_curved_min_deg * M_PI / 180.0);
  return ev[1] > 0 && ev[0] > p.doubly_curved_ratio * ev[1] && ev[0] > min_rms * min_rms;
}

// The doubly-curved test of SplitParams::doubly_curved_ratio. The normals of
// a developable surface (plane, cylinder, cone, extrusion) lie on one circle
// of the Gauss sphere, so their covariance's smallest eigenvalue is zero; a
// sphere's, a torus's or a doubly curved freeform's spread two ways.
std::vector<uint32_t> doublyCurvedFaces(const std::vector<Vec3>& n, const Adjacency& adj, const SplitParams& p,
                                        const std::vector<uint8_t>& candidate) {
  const size_t nf = n.size();
  const double cos_smooth = std::cos(p.doubly_curved_smooth_deg * M_PI / 180.0);
  const double cos_plane = std::cos(p.doubly_curved_plane_deg * M_PI / 180.0);
  std::vector<uint32_t> stamp(nf, kNone), stamp2(nf, kNone), cur, next, out, ring, todo;
  for (uint32_t f = 0; f < nf; ++f) {
    if (!candidate[f] || norm2(n[f]) == 0) continue;
    if (p.doubly_curved_plane_faces > 0 && coplanarPatchReaches(adj, n, f, p.doubly_curved_plane_faces, cos_plane,
                                                                 stamp2, todo))
      continue;  // a facet of a plane
    ring.assign(1, f);
    walkSmoothRings(adj, n, f, p.doubly_curved_rings, cos_smooth, &candidate, stamp, cur, next, [&](uint32_t h) {
      ring.push_back(h);
      return true;
    });
    if (offOneGaussCircle(n, ring, p)) out.push_back(f);
  }
  return out;
}

}  // namespace detail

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
  if (!(p.doubly_curved_ratio >= 0) || !std::isfinite(p.doubly_curved_ratio))
    throw Error("split: doubly_curved_ratio must be a finite number >= 0 (0 = off; 0.02 measured)");
  if (!(p.doubly_curved_min_deg >= 0 && p.doubly_curved_min_deg < 90) ||
      !(p.doubly_curved_smooth_deg > 0 && p.doubly_curved_smooth_deg <= 180))
    throw Error("split: doubly_curved_min_deg must be in [0, 90) and doubly_curved_smooth_deg in (0, 180] degrees");
  if (!(p.doubly_curved_plane_deg >= 0 && p.doubly_curved_plane_deg < 90))
    throw Error("split: doubly_curved_plane_deg must be in [0, 90) degrees (0.02 measured)");
  const size_t nf = scaled.numFaces();
  if (adj.pair.size() != 3 * nf)
    throw Error("split: the adjacency does not belong to this mesh (rebuild it with buildAdjacency)");
  SplitResult r;
  std::vector<double> area;
  detail::logMetricAndArea(scaled, r.log_m, &area, &r.degenerate);
  r.dense.assign(nf, 0);

  // Faces in the clustering: not degenerate and not tiny (paper's pre-processing).
  std::vector<uint8_t> left_out(nf, 0);
  for (uint32_t f : r.degenerate) left_out[f] = 1;
  for (size_t f = 0; f < nf; ++f)
    if (area[f] < p.tiny_area) left_out[f] = 1;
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
  std::vector<uint32_t> flat;  // robust rule: faces with a flat neighbourhood (sparse)
  std::vector<Vec3> normals;   // robust rule: unit face normals, computed once for both tests
  auto faceNormalsOnce = [&]() -> const std::vector<Vec3>& {
    if (normals.empty() && nf > 0) normals = faceNormals(scaled);
    return normals;
  };
  if (p.log_m_threshold) {
    r.threshold_log_m = *p.log_m_threshold;
    r.threshold_index = static_cast<size_t>(std::lower_bound(sorted.begin(), sorted.end(), r.threshold_log_m) -
                                            sorted.begin());
  } else {
    if (p.rule == SplitRule::Paper) {
      r.threshold_log_m = thresholdAt(sorted, paperDividingIndex(sorted));
    } else {
      // Faces with a flat neighbourhood are planes whatever their m; the
      // line is drawn among the others (curved strips against blends).
      std::vector<double> curved;
      if (p.flat_deg > 0) {
        flat = detail::flatFaces(faceNormalsOnce(), adj, p);
        std::vector<uint8_t> is_flat(nf, 0);
        for (uint32_t f : flat) is_flat[f] = 1;
        for (size_t i = 0; i < sorted.size(); ++i)
          if (!is_flat[r.order[i]]) curved.push_back(sorted[i]);
      }
      const std::vector<double>& v = curved.size() >= 2 ? curved : sorted;
      r.threshold_log_m = thresholdAt(v, detail::robustDividingIndex(v, {}));
    }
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
  for (uint32_t f : flat) {
    r.flat_sparse += r.dense[f];
    r.dense[f] = 0;
  }
  // The doubly-curved test: a curved face the line put on the sparse side
  // whose neighbourhood on that side is not developable is a blend meshed
  // with large triangles. The walk stays on the sparse side so that a
  // cylinder strip ending at a (dense) fillet torus keeps its own circle.
  // Candidates: the clustered faces above the line, less the flat ones.
  if (!p.log_m_threshold && p.rule == SplitRule::Robust && p.doubly_curved_ratio > 0) {
    std::vector<uint8_t> sparse_curved(nf, 0);
    for (size_t i = r.threshold_index; i < r.order.size(); ++i) sparse_curved[r.order[i]] = 1;
    for (uint32_t f : flat) sparse_curved[f] = 0;
    r.doubly_curved = detail::doublyCurvedFaces(faceNormalsOnce(), adj, p, sparse_curved);
    for (uint32_t f : r.doubly_curved) r.dense[f] = 1;
  }
  r.dense_count = static_cast<size_t>(std::count(r.dense.begin(), r.dense.end(), uint8_t{1}));
  return r;
}

}  // namespace cadseg
