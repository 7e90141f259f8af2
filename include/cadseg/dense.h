// Paper §5: segmentation of the dense region — integral-invariant mean
// curvature (§5.1) and mean shift on (P, H) in R^4 (§5.2).
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"

namespace cadseg {

struct CurvatureParams {
  double beta_r = 1.5;       // β_r: sphere radius r = β_r · l_r (l_r: mean edge length of the group)
  int refine_depth = 3;      // times the 80 spherical triangles crossing the surface are refined
  int threads = 0;           // 0 = all cores; results identical for any count
};

struct MeanShiftParams {
  double beta_g = 0.3;       // β_g: h_g = β_g · l_m
  double beta_c = 3.5;       // β_c: h_c = β_c / l_m
  double tolerance = 1e-4;   // convergence: shift below tolerance · h (each part)
  int max_iterations = 100;
  double mode_merge = 0.5;   // modes closer than this fraction of the bandwidths coincide
  int threads = 0;
};

// Mean curvature at the barycentre of each face in `faces` (scaled mesh).
// Convex is positive. Returns one value per entry of faces.
// group: per face, its connected dense group (for l_r), or -1.
std::vector<double> meanCurvature(const Mesh& scaled, const Adjacency& adj, const std::vector<uint32_t>& faces,
                                  const std::vector<int32_t>& group, const CurvatureParams& params = {});

struct DenseResult {
  std::vector<int32_t> region_of_face;  // per face: dense region index or -1
  size_t num_regions = 0;
  std::vector<double> curvature;        // per face, 0 outside the dense set
  size_t groups = 0;                    // r_d: connected dense groups
  double seconds_curvature = 0;         // T_u
  double seconds_meanshift = 0;         // T_m
};

// dense: per-face flag of the faces to segment (after §4 claimed some).
DenseResult segmentDense(const Mesh& scaled, const Adjacency& adj, const std::vector<uint8_t>& dense,
                         const CurvatureParams& cparams = {}, const MeanShiftParams& mparams = {});

}  // namespace cadseg
