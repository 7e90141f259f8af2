// B-rep export, beyond the paper: region boundaries chained into edges
// between corner vertices, from the mesh's half-edges.
#include <algorithm>
#include <unordered_map>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

uint64_t key(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

struct HalfEdge {
  uint32_t from, to;
  int32_t left, right;
};

}  // namespace

Topology buildTopology(const Mesh& mesh, const std::vector<int32_t>& region_of_face, int32_t unassigned) {
  Topology t;
  const size_t nf = mesh.numFaces(), nv = mesh.numVertices();
  t.label.resize(nf);
  for (size_t f = 0; f < nf; ++f) t.label[f] = region_of_face[f] >= 0 ? region_of_face[f] : unassigned;
  t.labels_at.assign(nv, {});
  for (size_t f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) t.labels_at[mesh.triangles[f][c]].push_back(t.label[f]);
  for (auto& l : t.labels_at) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  // Faces per undirected edge.
  std::unordered_map<uint64_t, std::vector<uint32_t>> faces_of;
  faces_of.reserve(nf * 2);
  for (uint32_t f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) faces_of[key(mesh.triangles[f][c], mesh.triangles[f][(c + 1) % 3])].push_back(f);
  // Boundary half-edges: one per (face, edge) whose other side differs.
  std::vector<HalfEdge> hes;
  std::vector<uint32_t> boundary_degree(nv, 0);
  std::vector<uint8_t> border(nv, 0);
  for (uint32_t f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = mesh.triangles[f][c], b = mesh.triangles[f][(c + 1) % 3];
      const auto& fs = faces_of[key(a, b)];
      if (fs.size() > 2 && fs.front() == f) t.non_manifold_edges++;
      int32_t right = kOutside;
      if (fs.size() == 2) right = t.label[fs[0] == f ? fs[1] : fs[0]];
      if (fs.size() != 2) t.closed = false;
      if (fs.size() > 2) right = kOutside;  // non-manifold: treated as a border
      if (right == t.label[f]) continue;
      hes.push_back({a, b, t.label[f], right});
      // Count each undirected boundary edge once per vertex.
      if (right == kOutside || t.label[f] < right) {
        boundary_degree[a]++;
        boundary_degree[b]++;
      }
      if (right == kOutside) border[a] = border[b] = 1;
    }
  }
  t.corner.assign(nv, 0);
  t.on_boundary.assign(nv, 0);
  for (size_t v = 0; v < nv; ++v) {
    t.on_boundary[v] = boundary_degree[v] > 0;
    const size_t sides = t.labels_at[v].size() + border[v];
    t.corner[v] = boundary_degree[v] > 0 && (sides >= 3 || boundary_degree[v] != 2);
  }
  // Trace chains over the half-edges of the left side with left < right (or
  // right outside), so each undirected edge is traced once.
  std::unordered_map<uint32_t, std::vector<uint32_t>> out_of;  // vertex -> half-edge ids
  std::vector<uint32_t> order;
  for (uint32_t i = 0; i < hes.size(); ++i)
    if (hes[i].right == kOutside || hes[i].left < hes[i].right) {
      out_of[hes[i].from].push_back(i);
      order.push_back(i);
    }
  std::vector<uint8_t> used(hes.size(), 0);
  auto trace = [&](uint32_t start) {
    Chain ch;
    ch.left = hes[start].left;
    ch.right = hes[start].right;
    ch.verts.push_back(hes[start].from);
    uint32_t cur = start;
    for (;;) {
      used[cur] = 1;
      const uint32_t v = hes[cur].to;
      ch.verts.push_back(v);
      if (t.corner[v] || v == ch.verts.front()) break;
      uint32_t next = UINT32_MAX;
      for (uint32_t h : out_of[v])
        if (!used[h] && hes[h].left == ch.left && hes[h].right == ch.right) { next = h; break; }
      if (next == UINT32_MAX) break;
      cur = next;
    }
    ch.closed = ch.verts.front() == ch.verts.back() && !t.corner[ch.verts.front()];
    t.chains.push_back(std::move(ch));
  };
  // Chains starting at corners first, then the corner-free loops.
  for (uint32_t i : order)
    if (!used[i] && t.corner[hes[i].from]) trace(i);
  for (uint32_t i : order)
    if (!used[i]) trace(i);
  return t;
}

}  // namespace cadseg::brep
