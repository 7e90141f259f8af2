// Paper §5: segmentation of the dense region — integral-invariant mean
// curvature (§5.1) and mean shift on (P, H) in R^4 (§5.2).
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"

namespace cadseg {

struct CurvatureParams {
  double beta_r = 2.0;       // β_r: sphere radius r = β_r · l_r (l_r: mean edge length of the group)
  int refine_depth = 3;      // times the 80 spherical triangles crossing the surface are refined
  int threads = 0;           // 0 = all cores; results identical for any count
};

struct MeanShiftParams {
  double beta_g = 0.3;       // β_g: h_g = β_g · l_m (scaled units)
  double beta_c = 3.5;       // β_c: h_c = β_c / l_m (curvature, 1 / scaled unit)
  double tolerance = 1e-4;   // convergence: |Δ position| <= tolerance · h_g and |Δ c| <= tolerance · h_c
  int max_iterations = 100;  // cap on iterations per trajectory
  // Two modes coincide when |ΔP| <= mode_merge · h_g and |Δc| <= mode_merge · h_c;
  // clusters are the transitive closure of that relation.
  double mode_merge = 0.5;
  // Cap on trajectories. Up to max_seeds points every point is a seed (the
  // paper's algorithm exactly). Above it, points are binned in cells of
  // seed_cell · (h_g, h_g, h_g, h_c) (the cell doubled until at most
  // max_seeds cells are occupied), each cell's mean is one seed and its
  // points take that seed's mode. The window sums always use every point.
  size_t max_seeds = 4096;
  double seed_cell = 0.05;
  // Beyond the paper (segmentDense only): after the connectivity split,
  // touching regions of one group whose area-weighted mean curvatures differ
  // by at most merge_curvature · h_c are merged, closest first. 0 = the
  // paper's output unchanged. See src/dense/merge.cpp.
  double merge_curvature = 0.5;
  // Beyond the paper (segmentDense only): dense faces whose normals differ by
  // more than this (degrees) across their shared edge are not connected — a
  // blend is smooth (G1), so a crease inside a dense group is a boundary
  // between surfaces. Must stay above the exporters' angular deflection
  // (OCCT default 0.5 rad ≈ 29°). 180 = the paper's plain connectivity.
  double crease_angle_deg = 40.0;
  int threads = 0;           // 0 = all cores; results identical for any count
};

// Flat-kernel mean shift of paper §5.2 on x_i = (P_i, c_i) with bandwidths
// h_g (space) and h_c (curvature). cluster: per point, 0-based, numbered by
// first point. Throws cadseg::Error on mismatched sizes or bad bandwidths.
struct MeanShiftResult {
  std::vector<int32_t> cluster;
  size_t num_clusters = 0;
  size_t seeds = 0;           // trajectories run
  int iterations = 0;         // largest number of iterations of a trajectory
};
MeanShiftResult meanShift(const std::vector<Vec3>& P, const std::vector<double>& c, double h_g, double h_c,
                          const MeanShiftParams& params = {});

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
