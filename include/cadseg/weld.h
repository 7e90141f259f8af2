// Vertex welding. CAD exporters write a shared vertex bit-identically, so
// the default is an exact position match; a tolerance welds vertices closer
// than tolerance * (bounding box's longest edge).
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg {

struct WeldParams {
  double tolerance = 0.0;  // relative to the bounding box's longest edge; 0 = exact
};

inline constexpr uint32_t kNoVertex = 0xFFFFFFFFu;  // vertex_map entry of an unused input vertex

struct WeldResult {
  Mesh mesh;                        // same triangles, in the same order
  std::vector<uint32_t> vertex_map; // input vertex -> welded vertex
};

// Welded vertices are numbered by first use in triangle order (unused input
// vertices are dropped, map kNoVertex); the kept position is that of the
// first used input vertex of the group. Throws
// cadseg::Error on a negative or non-finite tolerance.
WeldResult weld(const Mesh& in, const WeldParams& params = {});

}  // namespace cadseg
