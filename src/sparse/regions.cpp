// Paper §4 output: the regions (curved groups of §4.3, planes from the
// patches in none), their least-squares fits, and cadseg's additions
// beyond the paper: dense-seeded plane patches, merge_coplanar and
// grow_regions (sparse.h).
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "mesh/union_find.h"
#include "sparse/run.h"

namespace cadseg::sparse_detail {

// Per patch: 1 when it becomes (part of) a plane region. Dense-seeded
// patches are planes when several faces lie on one plane, or when sharp
// edges (angles of α_angle or more) surround them (a small flat face, not a
// facet of a blend); patches of curved groups are not.
std::vector<uint8_t> SparseRun::planePatches() const {
  std::vector<uint8_t> is_plane_patch(P_.size(), 1);
  const double cos_angle = std::cos(prm_.alpha_angle_deg * M_PI / 180.0);
  for (size_t q = P_.num_sparse; q < P_.size(); ++q) {
    if (P_.faces[q].size() >= prm_.dense_plane_min_faces) continue;
    const bool smooth = std::any_of(P_.nbrs[q].begin(), P_.nbrs[q].end(),
                                    [&](uint32_t b) { return dot(P_.normal[q], P_.normal[b]) > cos_angle; });
    if (smooth || P_.nbrs[q].empty()) is_plane_patch[q] = 0;
  }
  for (const CurvedGroup& g : groups_)
    for (uint32_t q : g.patches) is_plane_patch[q] = 0;
  return is_plane_patch;
}

// Plane regions: every plane patch; coplanar neighbours joined.
void SparseRun::addPlaneRegions(const std::vector<uint8_t>& is_plane_patch, std::vector<Cand>& cands) {
  UnionFind dsu(P_.size());
  const double cos_coplanar = std::cos(prm_.coplanar_angle_deg * M_PI / 180.0);
  const double cos_facet = std::cos(prm_.coplanar_facet_deg * M_PI / 180.0);
  if (prm_.merge_coplanar) {
    // Each plane patch's plane: its normal and the mean offset of its
    // vertices (only the offsets kept: a Primitive per patch was an eighth
    // of the peak memory at 1M triangles).
    std::vector<double> offset(P_.size(), 0.0);
    std::vector<Vec3> pts, nrm;
    for (uint32_t q = 0; q < P_.size(); ++q) {
      if (!is_plane_patch[q]) continue;
      regionPoints(P_.faces[q], pts, nrm);
      double d = 0;
      for (const Vec3& p : pts) d += dot(P_.normal[q], p);
      offset[q] = d / double(pts.size());
    }
    auto planeOf = [&](uint32_t q) {
      Primitive pr;
      pr.type = SurfaceType::Plane;
      pr.axis = P_.normal[q];
      pr.offset = offset[q];
      return pr;
    };
    // coplanar_facet_deg 0: no planes-first step, every patch chains pairwise.
    const bool seeded = prm_.coplanar_facet_deg > 0;
    std::vector<uint8_t> alone(P_.size(), seeded ? 0 : 1);
    if (seeded) {
      // Planes first: grown from the largest patches, each patch joined when
      // on its seed's plane, normals within coplanar_facet_deg (noise).
      std::vector<uint32_t> order;
      for (uint32_t q = 0; q < P_.size(); ++q)
        if (is_plane_patch[q]) order.push_back(q);
      std::stable_sort(order.begin(), order.end(), [&](uint32_t x, uint32_t y) { return P_.area[x] > P_.area[y]; });
      std::vector<uint8_t> taken(P_.size(), 0);
      std::vector<uint32_t> refused(P_.size(), UINT32_MAX), queue;
      for (uint32_t s : order) {
        if (taken[s]) continue;
        taken[s] = 1;
        const Primitive plane = planeOf(s);
        // Every face's normal, not only the patch's mean: the first rows of a
        // tangent blend average to within it, and typing's plane test
        // (plane_normal_deg) looks at each face.
        auto facesAlong = [&](uint32_t b) {
          for (uint32_t f : P_.faces[b])
            if (norm2(fm_.normal[f]) > 0 && dot(fm_.normal[f], plane.axis) < cos_facet) return false;
          return true;
        };
        queue.assign(1, s);
        for (size_t i = 0; i < queue.size(); ++i)
          for (uint32_t b : P_.nbrs[queue[i]]) {
            if (taken[b] || !is_plane_patch[b] || refused[b] == s) continue;
            if (!facesAlong(b) || !(relativeDeviation(P_.faces[b], plane) <= 1.0)) {
              refused[b] = s;  // by this seed: not tested again from its other patches
              continue;
            }
            taken[b] = 1;
            dsu.unite(s, b);
            queue.push_back(b);
          }
        alone[s] = queue.size() == 1;
      }
    }
    // Then patches left alone chain pairwise within coplanar_angle_deg (the
    // strips of a fine fillet, typed later), never into a plane of several
    // patches.
    for (uint32_t a = 0; a < P_.size(); ++a) {
      if (!is_plane_patch[a] || !alone[a]) continue;
      for (uint32_t b : P_.nbrs[a]) {
        if (b <= a || !is_plane_patch[b] || !alone[b]) continue;
        const bool a_big = P_.area[a] >= P_.area[b];
        const uint32_t big = a_big ? a : b, small = a_big ? b : a;
        // Normals too: a thin strip across the plane (a tiny step or a
        // narrow fillet) has its vertices near the plane as well.
        const double c = dot(P_.normal[a], P_.normal[b]);
        if (c < cos_coplanar) continue;
        // Normals apart by more than noise: the strips of one arc (about
        // equal areas, as exporters cut an arc) chain, a strip and the
        // one-patch plane it meets do not.
        if (seeded && c < cos_facet && P_.area[big] > prm_.coplanar_strip_ratio * P_.area[small]) continue;
        if (relativeDeviation(P_.faces[small], planeOf(big)) <= 1.0) dsu.unite(a, b);
      }
    }
  }
  std::vector<int32_t> idx(P_.size(), -1);
  for (uint32_t q = 0; q < P_.size(); ++q) {
    if (!is_plane_patch[q]) continue;
    const uint32_t r = dsu.find(q);
    if (idx[r] < 0) {
      idx[r] = int32_t(cands.size());
      cands.push_back({SurfaceType::Plane, {}});
    }
    auto& f = cands[idx[r]].faces;
    f.insert(f.end(), P_.faces[q].begin(), P_.faces[q].end());
  }
  for (auto& c : cands) std::sort(c.faces.begin(), c.faces.end());
}

std::optional<FitResult> SparseRun::fitRegion(SurfaceType type, const std::vector<uint32_t>& faces, const Vec3& hint,
                                              VertexMarks& vm) const {
  std::vector<Vec3> pts, nrm;
  regionPoints(faces, pts, nrm, vm);
  std::optional<FitResult> f;
  if (type == SurfaceType::Plane) f = fitPlane(pts);
  else if (type == SurfaceType::Cylinder) f = fitCylinder(pts, nrm, hint, prm_.fit_max_points);
  else if (type == SurfaceType::Cone) f = fitCone(pts, nrm, hint, prm_.fit_max_points);
  else if (type == SurfaceType::Sphere) f = fitSphere(pts);
  else if (type == SurfaceType::Torus) f = fitTorus(pts, nrm);
  if (!f && type == SurfaceType::Plane && !faces.empty()) {
    // A single sliver: its own plane.
    FitResult r;
    r.prim.type = SurfaceType::Plane;
    r.prim.axis = fm_.normal[faces[0]];
    r.prim.offset = dot(r.prim.axis, mesh_.corner(faces[0], 0));
    f = evaluateFit(r.prim, pts);
  }
  return f;
}

// Faces in no region join an adjacent region whose surface their vertices
// lie on, with their normal within grow_angle_deg (grow_regions).
void SparseRun::growRegions(const std::vector<Primitive>& prims, std::vector<Cand>& cands) {
  const size_t F = mesh_.numFaces();
  const double cos_g = std::cos(prm_.grow_angle_deg * M_PI / 180.0);
  std::vector<uint32_t> queue;
  for (uint32_t f = 0; f < F; ++f)
    if (res_.region_of_face[f] >= 0) queue.push_back(f);
  for (size_t qi = 0; qi < queue.size(); ++qi) {
    const uint32_t f = queue[qi];
    const int32_t r = res_.region_of_face[f];
    const Primitive& pr = prims[r];
    if (pr.type == SurfaceType::Freeform) continue;
    adj_.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
      if (res_.region_of_face[g] >= 0 || norm2(fm_.normal[g]) == 0) return;
      const auto e2 = fm_.edge2(g);
      const double longest = std::sqrt(std::max({e2[0], e2[1], e2[2]}));
      const double tol = std::max(prm_.fit_abs_tol, prm_.fit_rel_tol * longest);
      for (uint32_t v : mesh_.triangles[g])
        if (distanceTo(pr, mesh_.positions[v]) > tol) return;
      if (std::fabs(dot(fm_.normal[g], normalAt(pr, fm_.centroid(g)))) < cos_g) return;
      res_.region_of_face[g] = r;
      queue.push_back(g);
    });
  }
  for (auto& c : cands) c.faces.clear();
  for (uint32_t f = 0; f < F; ++f)
    if (res_.region_of_face[f] >= 0) cands[res_.region_of_face[f]].faces.push_back(f);
}

void SparseRun::buildRegions() {
  const size_t F = mesh_.numFaces();
  const std::vector<uint8_t> is_plane_patch = planePatches();
  std::vector<Cand> cands;
  for (const CurvedGroup& g : groups_) cands.push_back({g.type, facesOf(g.patches)});
  addPlaneRegions(is_plane_patch, cands);
  // Order regions by their first face.
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.faces[0] < b.faces[0]; });
  res_.region_of_face.assign(F, -1);
  for (size_t r = 0; r < cands.size(); ++r)
    for (uint32_t f : cands[r].faces) res_.region_of_face[f] = int32_t(r);
  // The regions' fits are independent of each other: in parallel, each
  // into its own slot (the same result for any thread count).
  tbb::enumerable_thread_specific<VertexMarks> marks;
  auto eachRegion = [&](auto&& body) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, cands.size(), 8), [&](const tbb::blocked_range<size_t>& rg) {
      VertexMarks& vm = marks.local();
      for (size_t r = rg.begin(); r < rg.end(); ++r) body(r, vm);
    });
  };
  std::vector<Primitive> prims(cands.size());
  eachRegion([&](size_t r, VertexMarks& vm) {
    const auto f = fitRegion(cands[r].type, cands[r].faces, {}, vm);
    if (f) prims[r] = f->prim;
  });
  if (prm_.grow_regions) growRegions(prims, cands);
  res_.regions.resize(cands.size());
  eachRegion([&](size_t r, VertexMarks& vm) {
    Region& R = res_.regions[r];
    R.id = uint32_t(r);
    R.type = cands[r].type;
    R.faces = cands[r].faces;
    for (uint32_t f : R.faces) R.area += fm_.area[f];
    const auto f = fitRegion(R.type, R.faces, prims[r].axis, vm);
    if (f) {
      R.fit = f->prim;
      R.rms = f->rms;
    } else {
      R.fit = prims[r];
    }
  });
  for (uint32_t f = 0; f < F; ++f)
    if (!dense_[f] && res_.region_of_face[f] < 0) res_.unassigned_sparse.push_back(f);
}

}  // namespace cadseg::sparse_detail
