// Private (src/typing): the region adjacency graph of the merging passes.
// Regions are united into roots (the project's UnionFind, linked towards the
// chosen root); per root it keeps the faces, area, vertex bounding box,
// primitive and the regions united into it, and it lists the shared
// boundaries between roots.
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"
#include "mesh/union_find.h"

namespace cadseg::typing {

// A shared boundary between two roots a < c.
struct Boundary {
  double neg_len = 0;  // minus the shared length (sorting puts the longest first)
  int32_t a = 0, c = 0;
  double turn = 0;  // length-weighted mean dihedral angle across it (radians)
};

struct RegionGraph {
  // faces[r]: region r's faces; typed[r]: its typing (area, primitive).
  RegionGraph(const Mesh& m, const std::vector<std::vector<uint32_t>>& faces, const std::vector<Region>& typed);

  int32_t size() const { return int32_t(area.size()); }
  int32_t find(int32_t r) { return int32_t(uf_.find(uint32_t(r))); }
  // Root small joins root big, which stays the root (keeps its primitive).
  void unite(int32_t small, int32_t big);
  // Root r takes surface q (a union's refit); bumps its version.
  void setPrim(int32_t r, const Primitive& q) {
    prim[r] = q;
    ++version[r];
  }
  // Diagonal of root r's vertex bounding box.
  double size(int32_t r) const { return norm(hi[r] - lo[r]); }
  // Boundaries between distinct roots within one body (body: per face),
  // longest first, then by (a, c). Precondition: rof (the face labels) and
  // body are those of every earlier call: the edges between two regions
  // are listed once, at the first call, and each call sums them by root.
  std::vector<Boundary> boundaries(const Adjacency& adj, const FaceMetrics& fm,
                                   const std::vector<int32_t>& rof, const std::vector<int32_t>& body);

  // Per root (emptied for regions united into another).
  std::vector<std::vector<uint32_t>> faces;
  std::vector<double> area;
  std::vector<Vec3> lo, hi;
  std::vector<Primitive> prim;  // that of its largest member, or the union's refit (setPrim)
  std::vector<std::vector<int32_t>> united;
  // Per root: bumped each time it grows (unite) or takes a surface
  // (setPrim): a pair's merge test on two unchanged roots gives the answer
  // it gave before.
  std::vector<uint32_t> version;

 private:
  // An edge (pair of faces on it) between two regions of one body: the
  // regions, its length, its dihedral angle (radians). In edge order.
  struct Seam {
    int32_t a, c;
    double len, angle;
  };
  std::vector<Seam> seams_;
  bool have_seams_ = false;
  UnionFind uf_;
};

}  // namespace cadseg::typing
