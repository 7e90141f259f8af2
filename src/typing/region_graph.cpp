// The region graph of the typing merges (beyond the paper): roots, their
// accumulated faces and boxes, and the shared boundaries between them.
#include "typing/region_graph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace cadseg::typing {

RegionGraph::RegionGraph(const Mesh& m, const std::vector<std::vector<uint32_t>>& fs, const std::vector<Region>& typed)
    : faces(fs),
      area(fs.size(), 0),
      lo(fs.size(), Vec3{1e300, 1e300, 1e300}),
      hi(fs.size(), Vec3{-1e300, -1e300, -1e300}),
      prim(fs.size()),
      united(fs.size()),
      version(fs.size(), 0),
      uf_(fs.size()) {
  for (size_t r = 0; r < fs.size(); ++r) {
    area[r] = typed[r].area;
    prim[r] = typed[r].fit;
    united[r].assign(1, int32_t(r));
    for (uint32_t f : fs[r])
      for (uint32_t v : m.triangles[f]) {
        const Vec3& q = m.positions[v];
        lo[r] = {std::min(lo[r].x, q.x), std::min(lo[r].y, q.y), std::min(lo[r].z, q.z)};
        hi[r] = {std::max(hi[r].x, q.x), std::max(hi[r].y, q.y), std::max(hi[r].z, q.z)};
      }
  }
}

void RegionGraph::unite(int32_t small, int32_t big) {
  uf_.link(uint32_t(small), uint32_t(big));
  ++version[big];
  united[big].insert(united[big].end(), united[small].begin(), united[small].end());
  std::vector<int32_t>().swap(united[small]);
  area[big] += area[small];
  faces[big].insert(faces[big].end(), faces[small].begin(), faces[small].end());
  std::vector<uint32_t>().swap(faces[small]);
  lo[big] = {std::min(lo[big].x, lo[small].x), std::min(lo[big].y, lo[small].y), std::min(lo[big].z, lo[small].z)};
  hi[big] = {std::max(hi[big].x, hi[small].x), std::max(hi[big].y, hi[small].y), std::max(hi[big].z, hi[small].z)};
}

std::vector<Boundary> RegionGraph::boundaries(const Adjacency& adj, const FaceMetrics& fm,
                                              const std::vector<int32_t>& rof, const std::vector<int32_t>& body) {
  // Per pair: shared length and the length-weighted sum of the dihedral
  // angles (radians) across it.
  std::map<std::pair<int32_t, int32_t>, std::pair<double, double>> len;
  for (uint32_t e = 0; e < adj.numEdges(); ++e) {
    const uint32_t b = adj.edge_offsets[e], k = adj.valence(e);
    if (k < 2) continue;
    const uint32_t h0 = adj.edge_he[b];
    const double l = std::sqrt(fm.edge2(h0 / 3, h0 % 3));
    for (uint32_t i = 0; i < k; ++i)
      for (uint32_t j = i + 1; j < k; ++j) {
        const uint32_t fa = adj.edge_he[b + i] / 3, fc = adj.edge_he[b + j] / 3;
        if (body[fa] != body[fc]) continue;  // touching bodies never merge
        int32_t a = rof[fa], c = rof[fc];
        if (a < 0 || c < 0) continue;
        a = find(a);
        c = find(c);
        if (a == c) continue;
        auto& [sl, sa] = len[{std::min(a, c), std::max(a, c)}];
        sl += l;
        const double cs = dot(fm.normal[fa], fm.normal[fc]);
        sa += l * std::acos(std::clamp(cs, -1.0, 1.0));
      }
  }
  std::vector<Boundary> out;
  out.reserve(len.size());
  for (auto& [k, la] : len) out.push_back({-la.first, k.first, k.second, la.first > 0 ? la.second / la.first : 0.0});
  std::sort(out.begin(), out.end(), [](const Boundary& x, const Boundary& y) {
    return std::tie(x.neg_len, x.a, x.c, x.turn) < std::tie(y.neg_len, y.a, y.c, y.turn);
  });
  return out;
}

}  // namespace cadseg::typing
