// Face adjacency through implicit halfedges.
//
// Halfedge he = 3 f + c runs from triangles[f][c] to triangles[f][(c+1)%3].
// An edge is an unordered pair of distinct vertices that some triangle side
// joins. Every edge lists all the halfedges on it (CSR), so boundary edges
// (one side) and non-manifold edges (three or more) are explicit. A
// triangle side whose two ends are the same vertex lies on no edge.
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg {

inline constexpr uint32_t kNone = 0xFFFFFFFFu;

struct Adjacency {
  // Opposite halfedge on a two-sided (manifold) edge; kNone on a boundary,
  // non-manifold or degenerate side.
  std::vector<uint32_t> pair;
  // Edge id of each halfedge; kNone for a degenerate side.
  std::vector<uint32_t> edge_of;
  // Halfedges of edge e: edge_he[edge_offsets[e] .. edge_offsets[e+1]).
  std::vector<uint32_t> edge_offsets;
  std::vector<uint32_t> edge_he;

  size_t numEdges() const { return edge_offsets.empty() ? 0 : edge_offsets.size() - 1; }
  uint32_t valence(uint32_t e) const { return edge_offsets[e + 1] - edge_offsets[e]; }

  // Calls fn(g, he_f, he_g) for every face g that shares an edge with face f
  // across side he_f (g may repeat across different sides; never g == f
  // through the same halfedge).
  template <class Fn>
  void forEachNeighbour(uint32_t f, Fn&& fn) const {
    for (uint32_t c = 0; c < 3; ++c) {
      const uint32_t he = 3 * f + c;
      const uint32_t p = pair[he];
      if (p != kNone) { fn(p / 3, he, p); continue; }
      const uint32_t e = edge_of[he];
      if (e == kNone) continue;
      for (uint32_t i = edge_offsets[e]; i < edge_offsets[e + 1]; ++i) {
        const uint32_t o = edge_he[i];
        if (o != he) fn(o / 3, he, o);
      }
    }
  }
};

// O(F) build (counting sort by the lower vertex id); deterministic.
Adjacency buildAdjacency(const Mesh& mesh);

// Connected components of faces through shared edges (non-manifold included)
// among faces with equal key; faces with key < 0 are left out (label -1).
// Labels are 0-based, numbered by first face in face order. Returns the count.
uint32_t labelComponents(const Mesh& mesh, const Adjacency& adj,
                         const std::vector<int32_t>& key, std::vector<int32_t>& label);

// The same traversal for any rule: faces f with in(f) are seeds (in face
// order); a neighbour g joins f's component when in(g) and connect(f, g).
// nf: the mesh's face count. Labels numbered by first face; returns the count.
template <class In, class Connect>
uint32_t labelComponentsIf(size_t nf, const Adjacency& adj, In in, Connect connect, std::vector<int32_t>& label) {
  label.assign(nf, -1);
  uint32_t count = 0;
  std::vector<uint32_t> stack;
  for (uint32_t s = 0; s < nf; ++s) {
    if (label[s] >= 0 || !in(s)) continue;
    const int32_t id = static_cast<int32_t>(count++);
    label[s] = id;
    stack.push_back(s);
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
        if (label[g] < 0 && in(g) && connect(f, g)) {
          label[g] = id;
          stack.push_back(g);
        }
      });
    }
  }
  return count;
}

// Facts `cadseg info` reports (counts follow the conventions of adjacency.h).
struct MeshInfo {
  size_t triangles = 0;
  size_t vertices = 0;
  size_t edges = 0;
  size_t boundary_edges = 0;
  size_t non_manifold_edges = 0;
  size_t degenerate_triangles = 0;  // repeated welded vertex or zero area
  size_t sliver_triangles = 0;      // not degenerate, smallest angle < sliver_angle_deg
  size_t components = 0;
  size_t inconsistent_pairs = 0;    // two-sided edges whose halfedges run the same way
  double total_area = 0;
  Bounds box;
};

// sliver_angle_deg: a non-degenerate triangle whose smallest angle is below
// this (degrees) counts as a sliver.
MeshInfo meshInfo(const Mesh& mesh, const Adjacency& adj, double sliver_angle_deg = 0.01);

}  // namespace cadseg
