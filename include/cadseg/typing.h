// Region typing and clean-up beyond the paper (src/typing): each region is
// fitted as plane, cylinder, cone, sphere or torus when the fit is good,
// otherwise freeform; adjacent regions on the same surface are merged; only
// fragments that fit nothing may be absorbed by a neighbour.
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"

namespace cadseg {

struct TypingParams {
  // A primitive fits when its RMS vertex distance is below fit_tolerance x
  // the region's size (bounding-box diagonal of its vertices), and below
  // abs_tolerance in the scaled frame (bounding box longest edge 1).
  double fit_tolerance = 0.01;
  double abs_tolerance = 2e-3;
  // Adjacent regions merge when one primitive fits their union as well.
  double merge_tolerance = 1.0;   // union RMS may be at most this x abs_tolerance
  // Freeform fragments below this share of total area are absorbed by their
  // largest neighbour (0 disables).
  double absorb_area = 0.0;
};

// Refits and types every region (scaled frame), merges same-surface
// neighbours, renumbers regions by first face. region_of_face is updated.
void typeAndMergeRegions(const Mesh& scaled, const Adjacency& adj, std::vector<int32_t>& region_of_face,
                         std::vector<Region>& regions, const TypingParams& params = {});

}  // namespace cadseg
