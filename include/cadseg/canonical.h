// Canonical order (beyond the paper): the faces of a mesh sorted by their
// geometry alone, each triangle's corners rotated to a fixed start and the
// vertices numbered by first use, so that a mesh and any reordering of it
// (faces shuffled, corners rotated, vertices renumbered) give the same
// canonical mesh, and every order-sensitive choice downstream (Hough draws,
// patch and blend seeds, ties between equal scores) becomes a function of
// the geometry. segment() (cadseg/pipeline.h) runs on it and maps the
// result back to the input's face order.
//
// Key per face, in this order: the Morton code of its centroid on a 2^21
// grid over the mesh's bounding box (nearby faces stay nearby: the order is
// also cache-friendly), then its rotated corners' coordinates compared
// lexicographically (a total order on distinct triangles), then the input
// index, which separates only triangles with identical corners (duplicated
// bodies, as some assemblies have): their ties stay in input order.
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg {

struct CanonicalMesh {
  Mesh mesh;                          // same triangles, reordered; unused vertices dropped
  std::vector<uint32_t> input_face;   // per canonical face: its face id in the input
};

// mesh: any (welded or not). Orientation is kept (rotation, not reflection).
// Cost: O(n log n) for n faces (a parallel sort; same result for any
// thread count), 2 x 4 bytes per face and per vertex beside the copy.
CanonicalMesh canonicalOrder(const Mesh& mesh);

}  // namespace cadseg
