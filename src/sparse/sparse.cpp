// Paper §4 driver (Algorithm 1): planar patches (§4.1, patches.cpp), planes
// on the Gauss sphere by the randomized Hough transform (§4.2, hough.cpp),
// patch merging (§4.3, merge.cpp), then the regions with least-squares fits.
//
// Beyond the paper (flags in SparseParams, all on by default;
// paperSparseParams() turns them off), each measured with
// bench/sparse_quality:
//  - hough.cpp: burst sampling near a seed patch, focused repeats, least-
//    squares refinement of an accepted plane (refine_plane);
//  - release_unclaimed: a circle's points leave the sampling only when it
//    claimed them (great circles cross every other circle);
//  - type_by_fit: each curved group is typed by 3-D fits (plane, then
//    cylinder, then cone when it fits clearly better), which keeps cones of
//    half-angle under 2° (|ρ| within the great-circle band) cones; a group
//    needs min_fit_vertices vertices and an axis within axis_agree_deg of
//    its circle's normal;
//  - verify_curved: patches off the fitted surface leave the curved region,
//    adjacent patches on it join (grow_regions);
//  - recover_curved: chains of patches the transform left as planes are
//    fitted (whole, else grown from seeds) and kept when curved;
//  - dense_patches: dense faces form patches of their own (not Gauss
//    points) that regions and recovery can use, and planes when large;
//  - merge_coplanar: adjacent plane patches on one plane become one region;
//  - grow_regions: faces in no region join an adjacent region they lie on.
#include <algorithm>
#include <cmath>
#include <string>

#include "cadseg/error.h"
#include "cadseg/fit.h"
#include "cadseg/sparse.h"
#include "sparse/run.h"

namespace cadseg {
using namespace sparse_detail;

namespace {

double diagonalOf(const std::vector<Vec3>& pts) {
  if (pts.empty()) return 0;
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& p : pts)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return norm(hi - lo);
}

void checkInputs(const Mesh& mesh, const Adjacency& adj, const std::vector<uint8_t>& dense, const SparseParams& prm) {
  const size_t F = mesh.numFaces();
  if (dense.size() != F)
    throw Error("segmentSparse: the dense mask has " + std::to_string(dense.size()) + " entries for " +
                std::to_string(F) + " faces; pass one flag per face (the §3 split)");
  if (adj.pair.size() != 3 * F)
    throw Error("segmentSparse: the adjacency was built for another mesh; call buildAdjacency(mesh) first");
  if (!(prm.alpha_p > -1 && prm.alpha_p < 1) || !(prm.merge_angle_deg > 0) || !(prm.merge_rho > 0) ||
      !(prm.on_plane_dist > 0) || !(prm.alpha_angle_deg > 0) || !(prm.alpha_area >= 1))
    throw Error("segmentSparse: a parameter is out of range (alpha_p in (-1,1); tolerances > 0; alpha_area >= 1)");
  if (prm.check_rounds < 1 || !(prm.keep_share > 0 && prm.keep_share <= 1) || !(prm.type_tol_scale > 0) ||
      prm.fit_max_points < 6 || prm.blend_refit_points < 6 || !(prm.facet_step_factor >= 0) ||
      !(prm.alpha_angle_max_deg > 0) ||
      !(prm.recover_whole_retry_share >= 0 && prm.recover_whole_retry_share <= 1))
    throw Error("segmentSparse: check_rounds >= 1, keep_share in (0, 1], type_tol_scale > 0, fit_max_points "
                "and blend_refit_points >= 6, facet_step_factor >= 0, alpha_angle_max_deg > 0 and "
                "recover_whole_retry_share in [0, 1] (defaults 4, 0.5, 0.1, 400, 1600, 1.25, 40, 0.05)");
}

}  // namespace

namespace sparse_detail {

SparseRun::SparseRun(const Mesh& mesh, const Adjacency& adj, const FaceMetrics& fm, const std::vector<uint8_t>& dense,
                     const SparseParams& prm)
    : mesh_(mesh), adj_(adj), fm_(fm), dense_(dense), prm_(prm),
      P_(buildPatches(mesh, adj, dense, fm.normal, fm.area, prm)),
      curved_(P_.size(), 0),
      in_group_(P_.size(), 0) {
  if (prm_.facet_step_factor > 0) {
    res_.facet_step_deg = estimateFacetStep(P_, fm_, prm_);
    prm_.alpha_angle_deg = std::clamp(res_.facet_step_deg * prm_.facet_step_factor, prm_.alpha_angle_deg,
                                      std::max(prm_.alpha_angle_deg, prm_.alpha_angle_max_deg));
  }
  res_.alpha_angle_used_deg = prm_.alpha_angle_deg;
  marks_.mark.assign(mesh.numVertices(), 0);
}

void SparseRun::regionPoints(std::span<const uint32_t> faces, std::vector<Vec3>& pts, std::vector<Vec3>& nrm,
                             VertexMarks& vm) const {
  pts.clear();
  nrm.clear();
  if (vm.mark.size() != mesh_.numVertices()) vm.mark.assign(mesh_.numVertices(), 0), vm.stamp = 0;
  if (++vm.stamp == 0) std::fill(vm.mark.begin(), vm.mark.end(), 0), vm.stamp = 1;
  for (uint32_t f : faces)
    for (uint32_t v : mesh_.triangles[f]) {
      if (vm.mark[v] == vm.stamp) continue;
      vm.mark[v] = vm.stamp;
      pts.push_back(mesh_.positions[v]);
      nrm.push_back(fm_.normal[f]);
    }
}

std::vector<uint32_t> SparseRun::facesOf(const std::vector<uint32_t>& patches) const {
  std::vector<uint32_t> f;
  for (uint32_t q : patches) f.insert(f.end(), P_.faces[q].begin(), P_.faces[q].end());
  std::sort(f.begin(), f.end());
  return f;
}

// Fit and type a curved group (paper: |ρ| decides; cadseg: the fits).
Typed SparseRun::typeCurved(const std::vector<uint32_t>& faces, const GaussPlane& g) {
  std::vector<Vec3> pts, nrm;
  regionPoints(faces, pts, nrm);
  const SparseParams& prm = prm_;
  Typed none;
  // Too few vertices determine nothing (two triangles always fit a cylinder).
  if (pts.size() < prm.min_fit_vertices) return none;
  const double tol = typeTolerance(pts);
  Typed t;
  auto take = [&](const std::optional<FitResult>& f, SurfaceType ty) {
    t.type = ty;
    t.fit = *f;
  };
  // With type_by_fit a plane within the tolerance wins: no curved fits
  // (on a plane a cylinder's radius grows without end, to max_iter).
  if (prm.type_by_fit) {
    const auto pl = fitPlane(pts);
    if (pl && pl->rms <= tol) {
      take(pl, SurfaceType::Plane);
      return t;
    }
  }
  const auto cyl = fitCylinder(pts, nrm, g.n, prm.fit_max_points);
  // With type_by_fit a cylinder within the tolerance needs no cone fit.
  const bool cyl_fits = prm.type_by_fit && cyl && cyl->rms <= tol;
  // A circle through the Gauss sphere's centre (|ρ| below sin 0.1°) is a
  // cylinder's: no cone fit (the tests on its points' fits decide).
  const bool through_centre = std::fabs(g.rho) < prm.min_cone_rho;
  const auto cone =
      cyl_fits || (prm.type_by_fit && through_centre) ? std::nullopt : fitCone(pts, nrm, g.n, prm.fit_max_points);
  if (!prm.type_by_fit) {
    const bool great = std::fabs(g.rho) < prm.great_circle_rho;
    if (great ? bool(cyl) : !cone) {
      if (cyl) take(cyl, SurfaceType::Cylinder);
    } else {
      take(cone, SurfaceType::Cone);
    }
    return t;
  }
  if (cyl && (cyl->rms <= tol || !cone || cone->rms >= prm.cone_rms_gain * cyl->rms)) take(cyl, SurfaceType::Cylinder);
  else if (cone) take(cone, SurfaceType::Cone);
  return t;
}

double SparseRun::typeTolerance(const std::vector<Vec3>& pts) const {
  return std::max(prm_.fit_abs_tol, prm_.type_tol_scale * prm_.fit_rel_tol * diagonalOf(pts));
}

// Largest distance of the vertices of faces to prim, relative to the
// tolerance for their size (> 1: off the surface). Callers only compare it
// with 1, so the first vertex beyond 1 ends the scan (its value is
// returned); no vertex list is gathered (a maximum and a box do not care
// that shared vertices are visited more than once).
double SparseRun::relativeDeviation(std::span<const uint32_t> faces, const Primitive& prim) const {
  if (faces.empty()) return 0.0 / std::max(prm_.fit_abs_tol, 0.0);  // as for no points: 0 / tol
  // Size: the patch's diagonal, but at most the local radius of a curved
  // surface (a long facet must not loosen the test across the surface).
  double size = bounds(mesh_, faces).diagonal();
  if (prim.type == SurfaceType::Cylinder || prim.type == SurfaceType::Cone)
    size = std::min(size, axisDistance(prim, mesh_.positions[mesh_.triangles[faces[0]][0]]));
  const double tol = std::max(prm_.fit_abs_tol, prm_.fit_rel_tol * size);
  double dev = 0;
  for (uint32_t f : faces)
    for (uint32_t v : mesh_.triangles[f]) {
      dev = std::max(dev, distanceTo(prim, mesh_.positions[v]));
      if (dev > tol && dev / tol > 1.0) return dev / tol;
    }
  return dev / tol;
}

// Patches adjacent to the group (not curved) that lie on prim, repeatedly.
bool SparseRun::growGroup(std::vector<uint32_t>& members, const Primitive& prim) {
  const double cos_grow = std::cos(prm_.grow_angle_deg * M_PI / 180.0);
  ++group_stamp_;
  for (uint32_t q : members) in_group_[q] = group_stamp_;
  std::vector<uint32_t> queue = members;
  bool grew = false;
  for (size_t i = 0; i < queue.size(); ++i)
    for (uint32_t b : P_.nbrs[queue[i]]) {
      if (curved_[b] || in_group_[b] == group_stamp_) continue;
      const Vec3 c = fm_.centroid(P_.faces[b][P_.faces[b].size() / 2]);
      if (std::fabs(dot(P_.normal[b], normalAt(prim, c))) < cos_grow) continue;
      if (relativeDeviation(P_.faces[b], prim) > 1.0) continue;
      in_group_[b] = group_stamp_;
      queue.push_back(b);
      members.push_back(b);
      grew = true;
    }
  std::sort(members.begin(), members.end());
  return grew;
}

// cadseg's check of a §4.3 group: 3-D fit, type, axis agreeing with the
// circle's normal, patches on the surface, adjacent patches on it joined.
bool SparseRun::checkGroup(CurvedGroup& g) {
  const GaussPlane& gp = *current_;
  const double cos_axis = std::cos(prm_.axis_agree_deg * M_PI / 180.0);
  for (uint32_t round = 0; round < prm_.check_rounds; ++round) {
    if (g.patches.size() < 2) return false;
    Typed t = typeCurved(facesOf(g.patches), gp);
    if (t.type == SurfaceType::Freeform || t.type == SurfaceType::Plane) return false;
    if (check_axis_ && std::fabs(dot(t.fit.prim.axis, gp.n)) < cos_axis) return false;  // a piece of another circle
    g.type = t.type;
    g.fit = t.fit.prim;
    if (!prm_.verify_curved) return true;
    std::vector<uint32_t> keep;
    for (uint32_t q : g.patches)
      if (relativeDeviation(P_.faces[q], t.fit.prim) <= 1.0) keep.push_back(q);
    if (keep.size() == g.patches.size()) {
      if (prm_.grow_regions && growGroup(g.patches, t.fit.prim)) {
        const Typed t2 = typeCurved(facesOf(g.patches), gp);
        if (t2.type == g.type) g.fit = t2.fit.prim;
      }
      return true;
    }
    // Most patches off the surface: no surface with a few strays.
    if (double(keep.size()) < prm_.keep_share * double(g.patches.size())) return false;
    g.patches.swap(keep);
  }
  return false;  // still shedding patches after check_rounds fits: no clean surface
}

// §4.2 and §4.3 interleaved: each accepted circle is merged at once.
std::optional<std::vector<uint32_t>> SparseRun::onPlane(const GaussPlane& gp, uint32_t index) {
  current_ = &gp;
  const bool checked = prm_.type_by_fit || prm_.verify_curved;
  GroupCheck check = [this](CurvedGroup& g) { return checkGroup(g); };
  std::vector<CurvedGroup> found = mergeCircle(P_, gp, index, curved_, prm_, checked ? check : GroupCheck{});
  std::vector<uint32_t> claimed;
  for (auto& g : found) {
    claimed.insert(claimed.end(), g.patches.begin(), g.patches.end());
    groups_.push_back(std::move(g));
  }
  // cadseg: only the points this circle explained leave the sampling (a
  // great circle crosses every other circle, so taking all its points
  // would starve later circles); when it explained none, all leave (paper).
  if (!prm_.release_unclaimed || claimed.empty()) return std::nullopt;
  return claimed;
}

SparseResult SparseRun::run() {
  res_.initial_patches = P_.size();
  const std::vector<GaussPlane> planes =
      houghPlanes(P_, prm_, [this](const GaussPlane& gp, uint32_t index) { return onPlane(gp, index); });
  res_.hough_planes = planes.size();
  if (prm_.recover_curved && (prm_.type_by_fit || prm_.verify_curved)) recoverCurved(uint32_t(planes.size()));
  for (const GaussPlane& g : planes) res_.hough_capped += g.capped, res_.hough_samples += g.samples;
  buildRegions();
  return std::move(res_);
}

}  // namespace sparse_detail

SparseResult segmentSparse(const Mesh& mesh, const Adjacency& adj, const FaceMetrics& fm,
                           const std::vector<uint8_t>& dense, const SparseParams& prm) {
  checkInputs(mesh, adj, dense, prm);
  const size_t F = mesh.numFaces();
  if (fm.size() != F || fm.area.size() != F || (F > 0 && !fm.triangles))
    throw Error("segmentSparse: the face metrics were built for another mesh; call faceMetrics(mesh) first");
  return SparseRun(mesh, adj, fm, dense, prm).run();
}

SparseResult segmentSparse(const Mesh& mesh, const Adjacency& adj, const std::vector<uint8_t>& dense,
                           const SparseParams& prm) {
  checkInputs(mesh, adj, dense, prm);  // before the table is built
  return segmentSparse(mesh, adj, faceMetrics(mesh), dense, prm);
}

}  // namespace cadseg
