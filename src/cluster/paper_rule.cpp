// Paper §3: the paper's dividing rule, agglomerative clustering of the
// sorted log m list down to two clusters: the brute-force reference, the
// O(n) local-minimum chain and the O(n log n) exact heap (split_rules.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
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

}  // namespace cadseg
