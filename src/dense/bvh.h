// Paper §5.1 support: an axis-aligned bounding-box tree over the mesh
// triangles, built once, so that the curvature of a face only looks at the
// few triangles near its small sphere (a local query, not a whole-mesh one).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg::dense {

class TriangleBvh {
 public:
  // Builds over every triangle of mesh (degenerate ones included; callers
  // skip them). Deterministic: median splits on the longest centroid axis.
  explicit TriangleBvh(const Mesh& mesh, int leaf_size = 4);
  // Builds over the listed triangles only (face ids of mesh, each < its face
  // count); queries return those face ids. The list is kept: pass a
  // temporary to move it in (4 bytes per face less at the build's peak).
  TriangleBvh(const Mesh& mesh, std::vector<uint32_t> faces, int leaf_size = 4);

  // Appends to out the triangles whose box meets the axis-aligned box
  // [lo, hi] (no duplicates, in tree order — deterministic).
  void query(const Vec3& lo, const Vec3& hi, std::vector<uint32_t>& out) const;
  // Appends the triangles whose box meets the ball (centre, radius). With a
  // limit, stops once more than `limit` were appended and returns false (out
  // then holds a tree-dependent subset: use only the fact that the full set
  // is larger than the limit); true when out holds the whole set.
  bool queryBall(const Vec3& centre, double radius, std::vector<uint32_t>& out, size_t limit = SIZE_MAX) const;

 private:
  // tri: the slots, reordered into tree order as the nodes are made.
  uint32_t build(uint32_t begin, uint32_t end, int leaf_size, const std::vector<float>& cen,
                 std::vector<uint32_t>& tri);
  struct Node {
    float lo[3], hi[3];
    uint32_t first;  // leaf: first index into face_ / box_; inner: right child (left = this + 1)
    uint32_t count;  // leaf: number of triangles; inner: 0
  };
  std::vector<Node> nodes_;
  std::vector<uint32_t> range_;  // per node: its subtree's first and end index into face_ (contiguous)
  std::vector<uint32_t> face_;  // in tree order (leaves index it): face id
  std::vector<float> box_;      // in tree order: lo[3], hi[3] (float, widened outwards)
};

}  // namespace cadseg::dense
