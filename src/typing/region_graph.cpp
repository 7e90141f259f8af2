// The region graph of the typing merges (beyond the paper): roots, their
// accumulated faces and boxes, and the shared boundaries between them.
#include "typing/region_graph.h"

#include <algorithm>
#include <cmath>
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
  // The seams, once: the faces' regions do not change while the graph
  // lives, only their roots (a pass over every edge per merge round was
  // most of the merging's time at 1M triangles).
  if (!have_seams_) {
    for (uint32_t e = 0; e < adj.numEdges(); ++e) {
      const uint32_t b = adj.edge_offsets[e], k = adj.valence(e);
      if (k < 2) continue;
      const uint32_t h0 = adj.edge_he[b];
      for (uint32_t i = 0; i < k; ++i)
        for (uint32_t j = i + 1; j < k; ++j) {
          const uint32_t fa = adj.edge_he[b + i] / 3, fc = adj.edge_he[b + j] / 3;
          if (body[fa] != body[fc]) continue;  // touching bodies never merge
          const int32_t a = rof[fa], c = rof[fc];
          if (a < 0 || c < 0 || a == c) continue;
          const double cs = dot(fm.normal[fa], fm.normal[fc]);
          seams_.push_back({a, c, std::sqrt(fm.edge2(h0 / 3, h0 % 3)), std::acos(std::clamp(cs, -1.0, 1.0))});
        }
    }
    have_seams_ = true;
  }
  // Per pair of roots: shared length and the length-weighted sum of the
  // dihedral angles across it, summed in edge order (a stable sort by pair).
  struct Item {
    uint64_t key;
    uint32_t seam;
  };
  std::vector<Item> items;
  items.reserve(seams_.size());
  for (uint32_t i = 0; i < seams_.size(); ++i) {
    const int32_t a = find(seams_[i].a), c = find(seams_[i].c);
    if (a == c) continue;
    items.push_back({uint64_t(uint32_t(std::min(a, c))) << 32 | uint32_t(std::max(a, c)), i});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& x, const Item& y) { return x.key < y.key; });
  std::vector<Boundary> out;
  for (size_t i = 0; i < items.size();) {
    double sl = 0, sa = 0;
    const uint64_t key = items[i].key;
    for (; i < items.size() && items[i].key == key; ++i) {
      const Seam& sm = seams_[items[i].seam];
      sl += sm.len;
      sa += sm.len * sm.angle;
    }
    out.push_back({-sl, int32_t(key >> 32), int32_t(key & 0xffffffffu), sl > 0 ? sa / sl : 0.0});
  }
  std::sort(out.begin(), out.end(), [](const Boundary& x, const Boundary& y) {
    return std::tie(x.neg_len, x.a, x.c, x.turn) < std::tie(y.neg_len, y.a, y.c, y.turn);
  });
  return out;
}

}  // namespace cadseg::typing
