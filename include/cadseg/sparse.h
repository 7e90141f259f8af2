// Paper §4: segmentation of the sparse region into planes, cylinders and
// cones (initial planar patches, Gauss map, randomized Hough transform,
// patch merging).
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"

namespace cadseg {

class ProgressMonitor;  // cadseg/progress.h

// Every number of paper §4 is a parameter with the paper's value as default;
// the ones the paper leaves open and cadseg's additions say so. Lengths are
// in the scaled frame of §3 (bounding box's longest edge = 1).
struct SparseParams {
  // §4.1
  double alpha_p = 1.0 - 1e-5;     // α_p: n·n_patch above this joins a planar patch
  double needle_ratio = 15.0;      // needle triangle: longest/shortest edge above this
  // §4.2 randomized Hough transform on the Gauss sphere
  double merge_angle_deg = 1.0;    // accumulator normals within this merge
  double merge_rho = 0.01;         // |Δρ| below this merge
  uint32_t accept_votes = 1000;    // a plane is accepted when more samples than this merged
  double on_plane_dist = 0.035;    // Gauss points within this distance lie on the plane
  uint32_t min_points = 6;         // stop below this many points left / on a new plane
  // Open in the paper: |ρ| below this is a great circle (cylinder), else a
  // small circle (cone). sin(1°): with type_by_fit (default) the 3-D fits
  // decide instead, so that cones of half-angle under 1–2° are still cones.
  double great_circle_rho = 0.0175;
  // Open in the paper: samples per plane before giving up on 1000 votes.
  // At the cap the accumulator point with the most votes is taken; the
  // stop rule (fewer than min_points new points on it) then ends the loop.
  uint32_t max_samples_per_plane = 20000;
  // cadseg sampling (see src/sparse/hough.cpp): bursts of local_burst
  // triples among a seed patch and the active patches within local_rings
  // rings of it (0: uniform triples, the paper). Patches with more than
  // local_max_degree neighbours are not expanded through; at most
  // local_max_patches are collected.
  uint32_t local_rings = 4;
  uint32_t local_burst = 2000;
  uint32_t local_focus = 8;        // repeats of a burst that found a circle (hough.cpp)
  // A burst is repeated when its leading accumulator point gained at least
  // focus_min_share of the burst's samples (fraction, (0, 1]) and
  // focus_gain times the mean gain per distinct triple (> 0).
  double focus_min_share = 0.05;
  double focus_gain = 3.0;
  uint32_t seedless_samples = 2000;  // the cap once no burst seed is left
  // cadseg: refit an accepted plane by least squares to its active points
  // (within on_plane_dist, then again within refine_band times it; (0, 1]).
  bool refine_plane = true;
  double refine_band = 0.25;
  // A least-squares Gauss plane (refine_plane, recover_curved) needs its
  // normals' covariance's middle eigenvalue above gauss_plane_min_spread
  // times their count (a spread in two directions, not an arc too short).
  double gauss_plane_min_spread = 1e-6;
  uint32_t local_max_patches = 64;
  uint32_t local_max_degree = 16;
  // §4.3
  double alpha_angle_deg = 20.0;   // α_angle
  double alpha_area = 5.0;         // α_area
  bool paper_leftover_rules = true;// the three rules for patches left alone
  uint64_t seed = 1;               // RHT sampling seed
  // cadseg, beyond the paper (each false gives the paper's behaviour):
  // type_by_fit: choose cylinder/cone (and plane) by 3-D least-squares fits
  //   of the region instead of |ρ| alone; cone when its RMS is below
  //   cone_rms_gain times the cylinder's.
  bool type_by_fit = true;
  double cone_rms_gain = 0.5;
  double min_cone_rho = 0.00175;   // sin 0.1°: circles with |ρ| below are no cone's
  // verify_curved: patches of a curved region farther from its fitted
  //   surface than the tolerance leave it (they become planes).
  bool verify_curved = true;
  // With type_by_fit or verify_curved: a group whose fitted axis is more than
  // axis_agree_deg off its circle's normal is a piece of another surface
  // (great circles cross every other one) and is left to later circles.
  double axis_agree_deg = 3.0;
  // release_unclaimed: after a circle is merged, only the Gauss points it
  //   made part of a curved region leave the sampling (paper: all points on
  //   the circle); when it claimed none, all leave. Needed with many axes.
  bool release_unclaimed = true;
  // recover_curved: after the transform, chains of patches left as planes
  //   (adjacent under the §4.3 angle/area rules, at least
  //   recover_min_patches) are fitted and kept when a cylinder or cone fits.
  bool recover_curved = true;
  //   A chain that holds several surfaces is grown from seeds of
  //   recover_seed_patches adjacent patches, largest first.
  uint32_t recover_min_patches = 3;
  uint32_t recover_seed_patches = 10;
  // A seed that fits is kept only once it spans this many of its fitted
  // radii along its axis (or holds all the chain it can reach); it grows
  // to that span and must fit again. Any smooth surface is a cylinder over
  // a short enough piece, and a fixed patch count is a short piece at a
  // fine tessellation (0: the patch count alone).
  double recover_seed_radii = 2.0;
  // recover_blends: a seed that fitted a cylinder or cone only while short
  //   is tried as a sphere, then a torus (fits of its vertices within the
  //   typing tolerance, every patch on it; patches off it dropped and the
  //   rest refitted, as check_rounds / keep_share say), grown over the
  //   patches on that surface and refitted while it grows (at most
  //   check_rounds times).
  //   Keeps a finely meshed blend in §4 instead of passing its faces to §5.
  bool recover_blends = true;
  // The blend's refits while it grows run on a stride subsample of its
  // vertices: stride max(1, vertices / blend_refit_points), so from this
  // many to fewer than twice this many points (all when fewer); >= 6.
  uint32_t blend_refit_points = 1600;
  // Failed seed sets per chain before it is given up: at most
  // max(recover_max_failed, chain patches / recover_failed_share) (>= 1).
  uint32_t recover_max_failed = 32;
  uint32_t recover_failed_share = 4;
  // A part of a chain that failed taken whole is not fitted whole again
  // until a group is found in the chain, or until failed seeds have taken
  // this share of its patches out ([0, 1]; 0 = fitted again each time).
  // Bounds the refits of a finely meshed freeform
  // chain, every seed of which takes it whole, to a logarithmic count.
  double recover_whole_retry_share = 0.05;
  // A seed that fitted while short, grown to span recover_seed_radii but
  // not to all of its part of the chain, that then fits nothing (cylinder,
  // cone and, with recover_blends, sphere and torus) takes that whole grown
  // set out of seeding, not only its dense-seeded patches. On a finely
  // meshed freeform surface, every face sparse (typing's re-segmentation),
  // each triangle is a patch and the seeds next to a failed one grow nearly
  // the same set and fail again, a fit over the whole span each time.
  // Off by default (§4 on the whole mesh, where it was measured to save no
  // time: bench/README.md); typing's resegment_drop_failed_span turns it on
  // for the re-segmentation.
  bool recover_drop_failed_span = false;
  // A group's check (type_by_fit / verify_curved) fits at most check_rounds
  // times (>= 1), dropping the patches off the surface each time; the group
  // is no surface when fewer than keep_share (fraction, (0, 1]) of its
  // patches lie on the fit. The cylinder/cone/plane choice uses the
  // tolerance max(fit_abs_tol, type_tol_scale * fit_rel_tol * box
  // diagonal). The cylinder and cone fits, and recover_blends' sphere and
  // torus checks, run on at most fit_max_points points (a stride
  // subsample; RMS on all; >= 6).
  uint32_t check_rounds = 4;
  double keep_share = 0.5;
  double type_tol_scale = 0.1;
  uint32_t fit_max_points = 400;
  // A curved group needs at least this many distinct vertices to be fitted
  // (two triangles, 4 vertices, always fit a cylinder).
  uint32_t min_fit_vertices = 6;
  // dense_patches: dense faces left after §4.1 form patches of their own
  //   (same α_p test). They are no Gauss points, but regions grow into them,
  //   recover_curved chains use them, and one with at least
  //   dense_plane_min_faces faces, or with only sharp edges (α_angle or
  //   more) to its neighbours, is a plane. Makes §4 robust to a split
  //   that calls planes and cylinders dense.
  bool dense_patches = true;
  uint32_t dense_plane_min_faces = 3;
  // merge_coplanar: adjacent plane patches on one plane (vertices within the
  //   tolerance) form one plane region.
  bool merge_coplanar = true;
  double coplanar_angle_deg = 10.0;  // and normals within this
  // coplanar_facet_deg (> 0): planes first, grown from the largest plane
  //   patches, a patch joining when every face normal is within this of
  //   its seed's (typing's plane_normal_deg looks at each face too) and its
  //   vertices on the seed's plane. Then the patches no plane took chain
  //   pairwise as above, but two whose normals are more than this apart
  //   only when the larger has at most coplanar_strip_ratio times the
  //   smaller's area: the strips of one arc (exporters cut an arc into
  //   equal strips) chain, and a strip and the plane it meets do not, so a
  //   finely meshed fillet no longer joins the planes at its two ends.
  //   0: the pairwise chain alone (before 2026-12-24).
  double coplanar_facet_deg = 0.5;
  double coplanar_strip_ratio = 2.0;
  // grow_regions: faces in no region (dense, unclaimed) adjacent to a region
  //   join it when their vertices lie on its surface and their normal agrees
  //   within grow_angle_deg.
  bool grow_regions = true;
  double grow_angle_deg = 10.0;
  // Tolerance "on the surface": max(fit_abs_tol, fit_rel_tol * size), size
  // the longest edge of the face (or the patch's box diagonal).
  double fit_abs_tol = 2e-6;
  double fit_rel_tol = 1e-3;
  // facet_step_factor: α_angle follows the mesh's own facet angle. An
  //   exporter cuts a small arc into equal strips at its angular deflection,
  //   which can exceed α_angle (20° strips of a quarter fillet at a coarse
  //   export). The step is estimated from runs of equal turns (degrees):
  //   a patch whose two neighbours turn by the same angle (within 2%), the
  //   same on the next patch along, all four normals on one Gauss circle
  //   (a chamfer between two planes is one turn pair only; a chamfered
  //   box corner turns equally on no common circle), between α_angle and
  //   alpha_angle_max_deg, and no run of a step below 0.8 times it at a
  //   radius at most 1.05 times its own (an exporter's step does not grow
  //   with the radius, and equal cuts of n >= 4 steps stay above 0.8 of its
  //   deflection: a designed polygon beside a finely cut small hole is no
  //   step); the median of those turns, times this factor, is the α_angle
  //   used when larger (0: the paper's α_angle alone). PipelineStats
  //   reports both (facet_step_deg, alpha_angle_deg).
  double facet_step_factor = 1.25;
  double alpha_angle_max_deg = 40.0;
  ProgressMonitor* monitor = nullptr;  // not a parameter: segment() sets it (progress.h)
};

// The paper's §4 alone: every cadseg addition off (uniform triples, |ρ|
// typing, all circle points leave the sampling, no fits checks, no
// coplanar merging, growing, recovery or dense-seeded patches).
inline SparseParams paperSparseParams() {
  SparseParams p;
  p.local_rings = 0;
  p.refine_plane = false;
  p.type_by_fit = p.verify_curved = p.merge_coplanar = p.grow_regions = false;
  p.release_unclaimed = p.recover_curved = p.dense_patches = false;
  p.facet_step_factor = 0;
  return p;
}

struct SparseResult {
  // Per face: index into regions, or -1 (dense face not claimed, or a sparse
  // face in no region: see unassigned_sparse).
  std::vector<int32_t> region_of_face;
  std::vector<Region> regions;     // planes, cylinders, cones (spheres, tori: recover_blends); scaled frame
  std::vector<uint32_t> unassigned_sparse;
  size_t initial_patches = 0;      // §4.1 patches (incl. unmerged single faces)
  size_t hough_planes = 0;         // §4.2 accepted Gauss-sphere planes
  size_t hough_capped = 0;         // of which accepted at the sample cap
  size_t hough_samples = 0;        // samples drawn in all
  size_t recovered = 0;            // curved regions found by recover_curved (blends included)
  size_t recover_fitted = 0;       // patches in the groups recover_curved fitted, summed (its work)
  double facet_step_deg = 0;       // the mesh's facet step above α_angle (0: none found)
  double alpha_angle_used_deg = 0; // α_angle after facet_step_factor
};

// scaled: the mesh in the §3 frame; fm: its face table (faceMetrics(scaled),
// built once by the pipeline); dense: per-face flag from §3.
SparseResult segmentSparse(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& fm,
                           const std::vector<uint8_t>& dense, const SparseParams& params = {});
// The same, building the face table (tests, bench).
SparseResult segmentSparse(const Mesh& scaled, const Adjacency& adj, const std::vector<uint8_t>& dense,
                           const SparseParams& params = {});

}  // namespace cadseg
