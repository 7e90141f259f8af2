// Per-face geometry, computed once per mesh (src/mesh/face_metrics.cpp) and
// handed by src/pipeline.cpp to every stage that needs it, so no stage
// recomputes normals or areas of its own.
//
// Every array has one entry per face, indexed by face id (the input file's
// order). Values are those of faceNormal, faceArea and faceCentroid
// (include/cadseg/mesh.h) to the bit, in the frame of the mesh they were
// computed on: the pipeline builds them on the scaled mesh of paper §3
// (bounding box's longest edge 1).
#pragma once
#include <array>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg {

struct FaceMetrics {
  std::vector<Vec3> normal;  // unit; zero for a zero-area face
  std::vector<double> area;  // triangle area (mesh units squared)

  // Mean of the three corners (faceCentroid's value).
  Vec3 centroid(size_t f) const {
    const Tri& t = triangles[f];
    return (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
  }
  // Squared edge lengths: edge c runs from corner c to corner (c + 1) % 3.
  // Squared so that comparisons (shortest, longest) need no sqrt.
  double edge2(size_t f, int c) const {
    const Tri& t = triangles[f];
    return norm2(positions[t[(c + 1) % 3]] - positions[t[c]]);
  }
  std::array<double, 3> edge2(size_t f) const { return {edge2(f, 0), edge2(f, 1), edge2(f, 2)}; }
  size_t size() const { return normal.size(); }

  // Centroids and edges are computed from the mesh's arrays on each call
  // (tables of them were 48 bytes per face, 39 MB at 810k faces, for values
  // that cost three loads and a sum): the mesh faceMetrics() was given must
  // outlive this table, its arrays neither changed nor reallocated (moving
  // the Mesh keeps them).
  const Vec3* positions = nullptr;
  const Tri* triangles = nullptr;
};

// O(faces), parallel; the result does not depend on the thread count.
FaceMetrics faceMetrics(const Mesh& mesh);

}  // namespace cadseg
