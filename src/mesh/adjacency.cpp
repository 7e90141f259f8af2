// Paper §3 support: implicit-halfedge adjacency (he = 3f + corner) with explicit boundary and
// non-manifold edges; components; the facts of `cadseg info`.
#include "cadseg/adjacency.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cadseg {

Adjacency buildAdjacency(const Mesh& mesh) {
  const size_t nf = mesh.numFaces(), nv = mesh.numVertices(), nh = 3 * nf;
  Adjacency a;
  a.pair.assign(nh, kNone);
  a.edge_of.assign(nh, kNone);
  // Counting sort of the halfedges by their lower vertex id; then, within
  // each vertex, by (upper id, halfedge id). Linear except for the small
  // per-vertex sorts, and deterministic.
  std::vector<uint32_t> start(nv + 1, 0);
  auto ends = [&](uint32_t he, uint32_t& lo, uint32_t& hi) {
    const Tri& t = mesh.triangles[he / 3];
    const uint32_t u = t[he % 3], v = t[(he % 3 + 1) % 3];
    lo = std::min(u, v);
    hi = std::max(u, v);
    return u != v;
  };
  uint32_t lo, hi;
  for (uint32_t he = 0; he < nh; ++he)
    if (ends(he, lo, hi)) ++start[lo + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<uint32_t> bucket(start[nv]);
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t he = 0; he < nh; ++he)
      if (ends(he, lo, hi)) bucket[fill[lo]++] = he;
  }
  std::vector<std::pair<uint32_t, uint32_t>> tmp;
  a.edge_offsets.reserve(nh / 2 + 2);
  a.edge_he.reserve(bucket.size());
  a.edge_offsets.push_back(0);
  for (uint32_t v = 0; v < nv; ++v) {
    tmp.clear();
    for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
      ends(bucket[i], lo, hi);
      tmp.emplace_back(hi, bucket[i]);
    }
    std::sort(tmp.begin(), tmp.end());
    for (size_t i = 0; i < tmp.size();) {
      size_t j = i;
      const uint32_t e = static_cast<uint32_t>(a.edge_offsets.size() - 1);
      while (j < tmp.size() && tmp[j].first == tmp[i].first) {
        a.edge_he.push_back(tmp[j].second);
        a.edge_of[tmp[j].second] = e;
        ++j;
      }
      a.edge_offsets.push_back(static_cast<uint32_t>(a.edge_he.size()));
      if (j - i == 2) {
        a.pair[tmp[i].second] = tmp[i + 1].second;
        a.pair[tmp[i + 1].second] = tmp[i].second;
      }
      i = j;
    }
  }
  return a;
}

uint32_t labelComponents(const Mesh& mesh, const Adjacency& adj, const std::vector<int32_t>& key,
                         std::vector<int32_t>& label) {
  return labelComponentsIf(
      mesh.numFaces(), adj, [&](uint32_t f) { return key[f] >= 0; },
      [&](uint32_t f, uint32_t g) { return key[g] == key[f]; }, label);
}

MeshInfo meshInfo(const Mesh& mesh, const Adjacency& adj, double sliver_angle_deg) {
  MeshInfo m;
  m.triangles = mesh.numFaces();
  m.box = bounds(mesh);
  {
    std::vector<uint8_t> used(mesh.numVertices(), 0);
    for (const Tri& t : mesh.triangles)
      for (uint32_t v : t) used[v] = 1;
    m.vertices = size_t(std::count(used.begin(), used.end(), uint8_t(1)));
  }
  m.edges = adj.numEdges();
  for (uint32_t e = 0; e < m.edges; ++e) {
    const uint32_t k = adj.valence(e);
    if (k == 1) ++m.boundary_edges;
    else if (k >= 3) ++m.non_manifold_edges;
    else {
      const uint32_t h0 = adj.edge_he[adj.edge_offsets[e]], h1 = adj.edge_he[adj.edge_offsets[e] + 1];
      const uint32_t s0 = mesh.triangles[h0 / 3][h0 % 3], s1 = mesh.triangles[h1 / 3][h1 % 3];
      if (s0 == s1) ++m.inconsistent_pairs;  // both run the same way
    }
  }
  const double sliver = std::sin(sliver_angle_deg * M_PI / 180.0);
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const Tri& t = mesh.triangles[f];
    const double area = faceArea(mesh, f);
    m.total_area += area;
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || area == 0) {
      ++m.degenerate_triangles;
      continue;
    }
    // sin(smallest angle) = 2 area / (product of the two longest sides).
    double l[3];
    for (int c = 0; c < 3; ++c) l[c] = norm(mesh.corner(f, (c + 1) % 3) - mesh.corner(f, c));
    std::sort(l, l + 3);
    if (2 * area < sliver * l[1] * l[2]) ++m.sliver_triangles;
  }
  std::vector<int32_t> key(mesh.numFaces(), 0), label;
  m.components = labelComponents(mesh, adj, key, label);
  return m;
}

}  // namespace cadseg
