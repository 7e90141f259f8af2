// Beyond paper §5.2: adjacent regions of similar mean curvature are merged.
//
// Why: with the flat kernel and h_g = β_g · l_m, a uniform blend wider than
// 2 h_g has a plateau of modes; on the coarse tessellations CAD exporters
// write (a few dozen triangles per blend) the modes do not chain and the
// paper's mean shift cuts one blend into many pieces. Mesh connectivity
// already separates distant surfaces, so the remaining question for two
// touching pieces is only whether their curvature differs: merged when the
// area-weighted mean curvatures differ by at most tol (a fraction of h_c),
// closest pair first, means updated after each merge.
#include "dense/merge.h"

#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>

namespace cadseg::dense {

size_t mergeSimilarRegions(const Mesh& mesh, const Adjacency& adj, const std::vector<double>& curvature,
                           const std::vector<double>& area, const std::vector<int32_t>& group,
                           const std::vector<double>& tol, std::vector<int32_t>& region) {
  const size_t F = mesh.numFaces();
  int32_t n = 0;
  for (int32_t r : region) n = std::max(n, r + 1);
  std::vector<double> sa(n, 0.0), sc(n, 0.0);
  std::vector<int32_t> grp(n, -1);
  for (size_t f = 0; f < F; ++f) {
    const int32_t r = region[f];
    if (r < 0) continue;
    // Zero-area faces still count a little so no region has zero weight.
    const double w = std::max(area[f], 1e-300);
    sa[r] += w;
    sc[r] += w * curvature[f];
    grp[r] = group[f];
  }
  std::vector<std::set<int32_t>> nb(n);
  for (size_t f = 0; f < F; ++f) {
    const int32_t r = region[f];
    if (r < 0) continue;
    adj.forEachNeighbour(static_cast<uint32_t>(f), [&](uint32_t g, uint32_t, uint32_t) {
      const int32_t q = region[g];
      if (q >= 0 && q != r && grp[q] == grp[r]) nb[r].insert(q);
    });
  }
  std::vector<int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<uint32_t> version(n, 0);
  using Item = std::tuple<double, int32_t, int32_t, uint32_t, uint32_t>;  // diff, a, b, ver a, ver b
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  auto mean = [&](int32_t r) { return sc[r] / sa[r]; };
  auto push = [&](int32_t a, int32_t b) {
    if (a > b) std::swap(a, b);
    const double d = std::abs(mean(a) - mean(b));
    if (d <= tol[grp[a]]) pq.emplace(d, a, b, version[a], version[b]);
  };
  for (int32_t a = 0; a < n; ++a)
    for (int32_t b : nb[a])
      if (a < b) push(a, b);
  while (!pq.empty()) {
    const auto [d, a, b, va, vb] = pq.top();
    pq.pop();
    if (parent[a] != a || parent[b] != b || version[a] != va || version[b] != vb) continue;
    // Merge b into a (a < b keeps numbering stable).
    parent[b] = a;
    sa[a] += sa[b];
    sc[a] += sc[b];
    for (int32_t q : nb[b])
      if (q != a) { nb[q].erase(b); nb[q].insert(a); nb[a].insert(q); }
    nb[a].erase(b);
    nb[b].clear();
    ++version[a];
    for (int32_t q : nb[a]) push(a, q);
  }
  auto find = [&](int32_t x) {
    while (parent[x] != x) x = parent[x];
    return x;
  };
  std::vector<int32_t> relabel(n, -1);
  int32_t next = 0;
  for (size_t f = 0; f < F; ++f) {
    if (region[f] < 0) continue;
    const int32_t root = find(region[f]);
    if (relabel[root] < 0) relabel[root] = next++;
    region[f] = relabel[root];
  }
  return static_cast<size_t>(next);
}

}  // namespace cadseg::dense
