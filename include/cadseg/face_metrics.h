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
  std::vector<Vec3> normal;    // unit; zero for a zero-area face
  std::vector<double> area;    // triangle area (mesh units squared)
  std::vector<Vec3> centroid;  // mean of the three corners
  // Squared edge lengths: edge c runs from corner c to corner (c + 1) % 3.
  // Squared so that comparisons (shortest, longest) need no sqrt.
  std::vector<std::array<double, 3>> edge2;

  size_t size() const { return normal.size(); }
};

// O(faces), parallel; the result does not depend on the thread count.
FaceMetrics faceMetrics(const Mesh& mesh);

}  // namespace cadseg
