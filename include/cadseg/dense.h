// Paper §5: segmentation of the dense region — integral-invariant mean
// curvature (§5.1) and mean shift on (P, H) in R^4 (§5.2).
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"

namespace cadseg {

class ProgressMonitor;  // cadseg/progress.h

enum class CurvatureMethod {
  Exact,        // cadseg's default: A_in integrated exactly (src/dense/curvature.cpp)
  PaperSphere,  // the paper's: 80 spherical triangles, crossing ones refined (curvature_paper.cpp)
};

struct CurvatureParams {
  // β_r: sphere radius r = β_r · l_r (l_r: mean side length of the face's
  // group; shrunk where max_ball_faces below says so). 1.25 by measurement:
  // curvature within 5 % on the analytic tests (tests/dense) and every blend
  // of the filleted block its own region; at 2.0 the larger sphere blurs the
  // corner patches into the fillet strips.
  double beta_r = 1.25;
  CurvatureMethod method = CurvatureMethod::Exact;
  // PaperSphere only: times the spherical triangles crossing the surface are
  // refined (paper 3); the finest ones count by their inside fraction.
  int refine_depth = 3;
  // Beyond the paper (Exact only; see src/dense/curvature.cpp): the faceted
  // mesh puts a face's centroid below the mesh's mean surface, which biases
  // H low (−5.6 % on a sphere at β_r = 1.25, edge 0.1 R); lift_centroid
  // evaluates at the centroid lifted by ⅛ H₀ · mean |v_i − P|² (to first
  // order for small lifts: linear_lift below).
  bool lift_centroid = true;
  // Largest lift |δ|, as a fraction of r (keeps faces on a crease, where
  // H₀ is large, from being evaluated far off the surface). Unitless,
  // default 0.1, range [0, 1); also widens the BVH query to r (1 + max_lift).
  double max_lift = 0.1;
  // Lifts up to this fraction of r are taken to first order (Ω + 2π δ / r,
  // no second pass over the ball; src/dense/curvature.cpp says why it
  // holds), larger ones by evaluating again at the lifted point. Unitless,
  // default 0.01, range [0, 1); 0 = always the second pass.
  double linear_lift = 0.01;
  // Beyond the paper (Exact only): when more than this many triangles meet
  // a face's sphere (their boxes do), r shrinks by √2 until they fit (at
  // most 8 times) and the centroid is not lifted, so that each face's work
  // is bounded whatever the density. This happens where l_r is set by long
  // slivers beside fine triangles, mostly on meshes finer than the shared
  // data (at 512, a third of the dense faces of a ~1M Hotend mount). 256,
  // not 512: at ~1M up to 0.6x the curvature time, scores within 0.001 on
  // the shared data and its re-tessellations (bench/README.md).
  // 0 = no cap.
  size_t max_ball_faces = 256;
  // Beyond the paper (Exact only): H sampled where it is far finer than the
  // field. In a group of at least sample_min_group_faces faces whose sphere
  // holds about more than sample_min_ball_faces triangles (π r² over the
  // group's mean face area), the faces are binned in cells of
  // sample_spacing · r; each cell's face nearest its centre (chosen among
  // all of the group's faces: a face's H depends on the mesh and groups
  // only) gets H exactly, and every other face the weighted mean of those
  // within 2 cells whose normals lie within 60° of its own, unless they
  // are fewer than 3 or differ by more than sample_tolerance / r (a
  // boundary, a crease, a change of radius): then its own H exactly.
  // Smaller groups cost little, and their boundaries, where a smoothed H
  // moves §5.2's modes, are much of them. At ~1M, 0.6-0.75x the curvature
  // time; the shared data unchanged (bench/README.md).
  // sample_min_ball_faces: triangles, default 32, 0 = every face exactly;
  // sample_spacing: share of r, (0.01, 1], default 0.5;
  // sample_tolerance: H · r, [0, 10], default 0.25;
  // sample_min_group_faces: faces, default 3000.
  size_t sample_min_ball_faces = 32;
  double sample_spacing = 0.5;
  double sample_tolerance = 0.25;
  size_t sample_min_group_faces = 3000;
  int threads = 0;           // 0 = all cores; results identical for any count
  ProgressMonitor* monitor = nullptr;  // not a parameter: segment() sets it (progress.h)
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
  // Beyond the paper (segmentDense only): regions are cut at necks that
  // vanish after neck_erosion rounds of erosion, when at least two cores of
  // neck_min_core faces remain (src/dense/merge.cpp). 0 = off.
  int neck_erosion = 1;
  size_t neck_min_core = 10;
  int threads = 0;           // 0 = all cores; results identical for any count
  ProgressMonitor* monitor = nullptr;  // not a parameter: segment() sets it (progress.h)
};

// Flat-kernel mean shift of paper §5.2 on x_i = (P_i, c_i) with bandwidths
// h_g (space) and h_c (curvature). cluster: per point, 0-based, numbered by
// first point. Throws cadseg::Error on mismatched sizes or bad bandwidths.
struct MeanShiftResult {
  std::vector<int32_t> cluster;
  size_t num_clusters = 0;
  size_t seeds = 0;           // trajectories run
  int iterations = 0;         // largest number of iterations of a trajectory
  size_t windows = 0;         // window sums evaluated (trajectories that meet are followed once)
};
MeanShiftResult meanShift(const std::vector<Vec3>& P, const std::vector<double>& c, double h_g, double h_c,
                          const MeanShiftParams& params = {});

// Mean curvature at the barycentre of each face in `faces` (scaled mesh;
// any units work: H is in 1 / mesh unit). Convex is positive (outward
// orientation). Returns one value per entry of faces, finite always.
// group: per face of the mesh, its connected dense group (for l_r), or -1
// (such faces use the mean side length of `faces`). adj is used by
// PaperSphere only (edge pseudo-normals); Exact accepts an empty one.
// fm: faceMetrics(scaled) (normals, centroids, edge lengths are read from it).
// Throws cadseg::Error on bad sizes, ids or parameters.
std::vector<double> meanCurvature(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& fm,
                                  const std::vector<uint32_t>& faces, const std::vector<int32_t>& group,
                                  const CurvatureParams& params = {});
// The same, building faceMetrics(scaled) itself (tests, benchmarks).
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
// Groups: dense faces connected across edges with a dihedral deviation
// below crease_angle_deg; per group curvature (§5.1), mean shift (§5.2),
// connectivity split, then the merge and neck split beyond the paper.
// Regions numbered by first face. Same output for any thread count.
// fm: faceMetrics(scaled), built once by the pipeline (normals for the
// crease test, centroids for P, areas for the merge).
DenseResult segmentDense(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& fm,
                         const std::vector<uint8_t>& dense, const CurvatureParams& cparams = {},
                         const MeanShiftParams& mparams = {});
// The same, building faceMetrics(scaled) itself (tests, benchmarks).
DenseResult segmentDense(const Mesh& scaled, const Adjacency& adj, const std::vector<uint8_t>& dense,
                         const CurvatureParams& cparams = {}, const MeanShiftParams& mparams = {});

}  // namespace cadseg
