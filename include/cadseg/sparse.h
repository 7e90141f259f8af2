// Paper §4: segmentation of the sparse region into planes, cylinders and
// cones (initial planar patches, Gauss map, randomized Hough transform,
// patch merging).
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"

namespace cadseg {

struct SparseParams {
  double alpha_p = 1.0 - 1e-5;     // α_p: n·n_patch above this joins a planar patch (§4.1)
  double needle_ratio = 15.0;      // §4.1: needle triangle edge ratio
  double merge_angle_deg = 1.0;    // §4.2: accumulator normals within this merge
  double merge_rho = 0.01;         // §4.2: |Δρ| below this merge
  uint32_t accept_votes = 1000;    // §4.2: samples merged into one plane to accept it
  double on_plane_dist = 0.035;    // §4.2: Gauss points within this lie on the plane
  uint32_t min_points = 6;         // §4.2: stop below this many points (left or on a plane)
  double great_circle_rho = 0.0175;// |ρ| below this: great circle (cylinder), else cone
  uint32_t max_samples_per_plane = 20000; // cap: see src/sparse/hough.cpp for what happens at it
  double alpha_angle_deg = 20.0;   // α_angle (§4.3)
  double alpha_area = 5.0;         // α_area (§4.3)
  uint64_t seed = 1;               // RHT sampling seed
};

struct SparseResult {
  // Per face: index into regions, or -1 (dense face not claimed, or a sparse
  // face in no region: see unassigned_sparse).
  std::vector<int32_t> region_of_face;
  std::vector<Region> regions;     // planes, cylinders, cones; fits in the scaled frame
  std::vector<uint32_t> unassigned_sparse;
  size_t initial_patches = 0;      // §4.1 patches (incl. unmerged single faces)
  size_t hough_planes = 0;         // §4.2 accepted Gauss-sphere planes
};

// scaled: the mesh in the §3 frame; dense: per-face flag from §3.
SparseResult segmentSparse(const Mesh& scaled, const Adjacency& adj, const std::vector<uint8_t>& dense,
                           const SparseParams& params = {});

}  // namespace cadseg
