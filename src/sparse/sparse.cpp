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
#include <numeric>

#include "cadseg/error.h"
#include "cadseg/fit.h"
#include "cadseg/sparse.h"
#include "sparse/internal.h"

namespace cadseg {
using namespace sparse_detail;

namespace {


struct Ctx {
  const Mesh& mesh;
  const std::vector<Vec3>& fn;
  const SparseParams& prm;
  std::vector<uint32_t> vmark;  // scratch, per vertex
  uint32_t stamp = 0;
};

// Unique vertices of faces (ascending face order of first use) and, for
// each, the normal of the first face using it.
void regionPoints(Ctx& c, const std::vector<uint32_t>& faces, std::vector<Vec3>& pts, std::vector<Vec3>& nrm) {
  pts.clear();
  nrm.clear();
  ++c.stamp;
  for (uint32_t f : faces)
    for (uint32_t v : c.mesh.triangles[f]) {
      if (c.vmark[v] == c.stamp) continue;
      c.vmark[v] = c.stamp;
      pts.push_back(c.mesh.positions[v]);
      nrm.push_back(c.fn[f]);
    }
}

double diagonalOf(const std::vector<Vec3>& pts) {
  if (pts.empty()) return 0;
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& p : pts)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return norm(hi - lo);
}

struct Typed {
  SurfaceType type = SurfaceType::Freeform;
  FitResult fit;
};

// Fit and type a curved group (paper: |ρ| decides; cadseg: the fits).
Typed typeCurved(Ctx& c, const std::vector<uint32_t>& faces, const GaussPlane& g) {
  std::vector<Vec3> pts, nrm;
  regionPoints(c, faces, pts, nrm);
  const SparseParams& prm = c.prm;
  Typed none;
  // Too few vertices determine nothing (two triangles always fit a cylinder).
  if (pts.size() < prm.min_fit_vertices) return none;
  const double tol = std::max(prm.fit_abs_tol, 0.1 * prm.fit_rel_tol * diagonalOf(pts));
  const auto cyl = fitCylinder(pts, nrm, g.n);
  // With type_by_fit a cylinder within the tolerance needs no cone fit.
  const bool cyl_fits = prm.type_by_fit && cyl && cyl->rms <= tol;
  // A circle through the Gauss sphere's centre (|ρ| below sin 0.1°) is a
  // cylinder's: no cone fit (the tests on its points' fits decide).
  const bool through_centre = std::fabs(g.rho) < prm.min_cone_rho;
  const auto cone = cyl_fits || (prm.type_by_fit && through_centre) ? std::nullopt : fitCone(pts, nrm, g.n);
  Typed t;
  auto take = [&](const std::optional<FitResult>& f, SurfaceType ty) {
    t.type = ty;
    t.fit = *f;
  };
  if (!prm.type_by_fit) {
    const bool great = std::fabs(g.rho) < prm.great_circle_rho;
    if (great ? bool(cyl) : !cone) {
      if (cyl) take(cyl, SurfaceType::Cylinder);
    } else {
      take(cone, SurfaceType::Cone);
    }
    return t;
  }
  const auto pl = fitPlane(pts);
  if (pl && pl->rms <= tol) {
    take(pl, SurfaceType::Plane);
    return t;
  }
  if (cyl && (cyl->rms <= tol || !cone || cone->rms >= prm.cone_rms_gain * cyl->rms)) take(cyl, SurfaceType::Cylinder);
  else if (cone) take(cone, SurfaceType::Cone);
  return t;
}

// Largest distance of the vertices of faces to prim, relative to the
// tolerance for their size (> 1: off the surface).
double relativeDeviation(Ctx& c, const std::vector<uint32_t>& faces, const Primitive& prim) {
  std::vector<Vec3> pts, nrm;
  regionPoints(c, faces, pts, nrm);
  // Size: the patch's diagonal, but at most the local radius of a curved
  // surface (a long facet must not loosen the test across the surface).
  double size = diagonalOf(pts);
  if (!pts.empty() && (prim.type == SurfaceType::Cylinder || prim.type == SurfaceType::Cone)) {
    const Vec3 v = pts[0] - prim.point;
    size = std::min(size, norm(v - prim.axis * dot(v, prim.axis)));
  }
  const double tol = std::max(c.prm.fit_abs_tol, c.prm.fit_rel_tol * size);
  double dev = 0;
  for (const Vec3& p : pts) dev = std::max(dev, distanceTo(prim, p));
  return dev / tol;
}

double longestEdge(const Mesh& m, uint32_t f) {
  double l = 0;
  for (int k = 0; k < 3; ++k) l = std::max(l, norm(m.corner(f, (k + 1) % 3) - m.corner(f, k)));
  return l;
}

}  // namespace

SparseResult segmentSparse(const Mesh& mesh, const Adjacency& adj, const std::vector<uint8_t>& dense,
                           const SparseParams& prm) {
  const size_t F = mesh.numFaces();
  if (dense.size() != F)
    throw Error("segmentSparse: the dense mask has " + std::to_string(dense.size()) + " entries for " +
                std::to_string(F) + " faces; pass one flag per face (the §3 split)");
  if (adj.pair.size() != 3 * F)
    throw Error("segmentSparse: the adjacency was built for another mesh; call buildAdjacency(mesh) first");
  if (!(prm.alpha_p > -1 && prm.alpha_p < 1) || !(prm.merge_angle_deg > 0) || !(prm.merge_rho > 0) ||
      !(prm.on_plane_dist > 0) || !(prm.alpha_angle_deg > 0) || !(prm.alpha_area >= 1))
    throw Error("segmentSparse: a parameter is out of range (alpha_p in (-1,1); tolerances > 0; alpha_area >= 1)");

  const std::vector<Vec3> fn = faceNormals(mesh);
  const std::vector<double> fa = faceAreas(mesh);
  SparseResult res;
  const Patches P = buildPatches(mesh, adj, dense, fn, fa, prm);
  res.initial_patches = P.size();
  Ctx ctx{mesh, fn, prm, std::vector<uint32_t>(mesh.numVertices(), 0), 0};
  auto facesOf = [&](const std::vector<uint32_t>& patches) {
    std::vector<uint32_t> f;
    for (uint32_t q : patches) f.insert(f.end(), P.faces[q].begin(), P.faces[q].end());
    std::sort(f.begin(), f.end());
    return f;
  };
  const double cos_axis = std::cos(prm.axis_agree_deg * M_PI / 180.0);
  // cadseg's check of a §4.3 group: 3-D fit, type, axis agreeing with the
  // circle's normal, patches on the surface.
  const GaussPlane* current = nullptr;
  bool check_axis = true;  // off for recovered chains (their Gauss plane is only a hint)
  const double cos_grow = std::cos(prm.grow_angle_deg * M_PI / 180.0);
  std::vector<uint8_t> curved(P.size(), 0);
  std::vector<uint32_t> in_group(P.size(), 0);
  uint32_t group_stamp = 0;
  // Patches adjacent to the group (not curved) that lie on prim, repeatedly.
  auto growGroup = [&](std::vector<uint32_t>& members, const Primitive& prim) {
    ++group_stamp;
    for (uint32_t q : members) in_group[q] = group_stamp;
    std::vector<uint32_t> queue = members;
    bool grew = false;
    for (size_t i = 0; i < queue.size(); ++i)
      for (uint32_t b : P.nbrs[queue[i]]) {
        if (curved[b] || in_group[b] == group_stamp) continue;
        const Vec3 c = faceCentroid(mesh, P.faces[b][P.faces[b].size() / 2]);
        if (std::fabs(dot(P.normal[b], normalAt(prim, c))) < cos_grow) continue;
        if (relativeDeviation(ctx, P.faces[b], prim) > 1.0) continue;
        in_group[b] = group_stamp;
        queue.push_back(b);
        members.push_back(b);
        grew = true;
      }
    std::sort(members.begin(), members.end());
    return grew;
  };
  // cadseg's check of a §4.3 group: 3-D fit, type, axis agreeing with the
  // circle's normal, patches on the surface, adjacent patches on it joined.
  GroupCheck check = [&](CurvedGroup& g) {
    const GaussPlane& gp = *current;
    for (int round = 0; round < 4; ++round) {
      if (g.patches.size() < 2) return false;
      Typed t = typeCurved(ctx, facesOf(g.patches), gp);
      if (t.type == SurfaceType::Freeform || t.type == SurfaceType::Plane) return false;
      if (check_axis && std::fabs(dot(t.fit.prim.axis, gp.n)) < cos_axis) return false;  // a piece of another circle
      g.type = t.type;
      g.fit = t.fit.prim;
      if (!prm.verify_curved) return true;
      std::vector<uint32_t> keep;
      for (uint32_t q : g.patches)
        if (relativeDeviation(ctx, P.faces[q], t.fit.prim) <= 1.0) keep.push_back(q);
      if (keep.size() == g.patches.size()) {
        if (prm.grow_regions && growGroup(g.patches, t.fit.prim)) {
          const Typed t2 = typeCurved(ctx, facesOf(g.patches), gp);
          if (t2.type == g.type) g.fit = t2.fit.prim;
        }
        return true;
      }
      // Most patches off the surface: no surface with a few strays.
      if (2 * keep.size() < g.patches.size()) return false;
      g.patches.swap(keep);
    }
    return false;  // still shedding patches after four fits: no clean surface
  };
  const bool checked = prm.type_by_fit || prm.verify_curved;
  // §4.2 and §4.3 interleaved: each accepted circle is merged at once.
  std::vector<CurvedGroup> groups;
  PlaneSink sink = [&](const GaussPlane& gp, uint32_t index) -> std::optional<std::vector<uint32_t>> {
    current = &gp;
    std::vector<CurvedGroup> found = mergeCircle(P, gp, index, curved, prm, checked ? check : GroupCheck{});
    std::vector<uint32_t> claimed;
    for (auto& g : found) {
      claimed.insert(claimed.end(), g.patches.begin(), g.patches.end());
      groups.push_back(std::move(g));
    }
    // cadseg: only the points this circle explained leave the sampling (a
    // great circle crosses every other circle, so taking all its points
    // would starve later circles); when it explained none, all leave (paper).
    if (!prm.release_unclaimed || claimed.empty()) return std::nullopt;
    return claimed;
  };
  const std::vector<GaussPlane> planes = houghPlanes(P, prm, sink);
  res.hough_planes = planes.size();
  if (prm.recover_curved && checked) {
    // cadseg: curved surfaces the transform missed (noisy normals on an
    // irregular tessellation scatter the triple planes beyond 1°): chains of
    // patches left as planes, adjacent under the §4.3 angle and area rules,
    // with their Gauss plane fitted by least squares, checked like a group.
    const double cos_angle = std::cos(prm.alpha_angle_deg * M_PI / 180.0);
    UnionFind dsu(P.size());
    for (uint32_t a = 0; a < P.size(); ++a) {
      if (curved[a]) continue;
      for (uint32_t b : P.nbrs[a]) {
        if (b <= a || curved[b]) continue;
        const double ratio = std::max(P.area[a], P.area[b]) / std::max(std::min(P.area[a], P.area[b]), 1e-300);
        if (dot(P.normal[a], P.normal[b]) > cos_angle && dot(P.normal[a], P.normal[b]) < prm.alpha_p &&
            ratio < prm.alpha_area)
          dsu.unite(a, b);
      }
    }
    check_axis = false;
    std::vector<uint32_t> rem(P.size(), 0), seen(P.size(), 0);
    uint32_t rem_stamp = 0, seed_stamp = 0;
    // A group from patches with their least-squares Gauss plane; registered
    // when the check keeps it.
    auto tryGroup = [&](const std::vector<uint32_t>& members) {
      std::vector<Vec3> nrm;
      for (uint32_t q : members) nrm.push_back(P.normal[q]);
      GaussPlane fake;
      if (!fitGaussPlane(nrm, fake.n, fake.rho)) return false;
      fake.points = members;
      current = &fake;
      CurvedGroup g{members, uint32_t(planes.size()), SurfaceType::Cylinder, {}};
      if (!check(g) || g.patches.size() < prm.recover_min_patches) return false;
      for (uint32_t q : g.patches) curved[q] = 1;
      ++res.recovered;
      groups.push_back(std::move(g));
      return true;
    };
    std::vector<std::vector<uint32_t>> comp(P.size());
    for (uint32_t q = 0; q < P.size(); ++q)
      if (!curved[q]) comp[dsu.find(q)].push_back(q);
    for (uint32_t r = 0; r < P.size(); ++r) {
      if (comp[r].size() < prm.recover_min_patches) continue;
      std::erase_if(comp[r], [&](uint32_t q) { return curved[q] != 0; });
      if (comp[r].size() < prm.recover_min_patches) continue;
      if (tryGroup(comp[r])) continue;
      // Several surfaces in one chain: grow from seeds of a few patches,
      // largest patches first.
      std::vector<uint32_t> order = comp[r];
      std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return P.area[a] > P.area[b]; });
      ++rem_stamp;
      for (uint32_t q : comp[r]) rem[q] = rem_stamp;
      size_t failed = 0;
      for (uint32_t seed : order) {
        if (curved[seed] || rem[seed] != rem_stamp) continue;
        std::vector<uint32_t> set{seed};
        ++seed_stamp;
        seen[seed] = seed_stamp;
        for (size_t i = 0; i < set.size() && set.size() < prm.recover_seed_patches; ++i)
          for (uint32_t b : P.nbrs[set[i]]) {
            if (rem[b] != rem_stamp || curved[b] || seen[b] == seed_stamp) continue;
            seen[b] = seed_stamp;
            set.push_back(b);
            if (set.size() >= prm.recover_seed_patches) break;
          }
        if (set.size() < prm.recover_min_patches) continue;
        std::sort(set.begin(), set.end());
        // After a failed seed set, its dense-seeded patches (the bulk of a
        // blend's chain) seed no more; failed attempts per chain are capped
        // at max(32, chain size / 4). Both bound the fits.
        if (!tryGroup(set)) {
          for (uint32_t q : set)
            if (q >= P.num_sparse || q == seed) rem[q] = 0;
          if (++failed > std::max<size_t>(32, comp[r].size() / 4)) break;
        }
      }
    }
  }
  for (const GaussPlane& g : planes) res.hough_capped += g.capped, res.hough_samples += g.samples;

  struct Cand {
    SurfaceType type;
    std::vector<uint32_t> faces;
  };
  std::vector<Cand> cands;
  std::vector<uint8_t> is_plane_patch(P.size(), 1);
  // Dense-seeded patches are planes when several faces lie on one plane, or
  // when sharp edges (angles of α_angle or more) surround them (a small
  // flat face, not a facet of a blend).
  {
    const double cos_angle = std::cos(prm.alpha_angle_deg * M_PI / 180.0);
    for (size_t q = P.num_sparse; q < P.size(); ++q) {
      if (P.faces[q].size() >= prm.dense_plane_min_faces) continue;
      const bool smooth = std::any_of(P.nbrs[q].begin(), P.nbrs[q].end(),
                                      [&](uint32_t b) { return dot(P.normal[q], P.normal[b]) > cos_angle; });
      if (smooth || P.nbrs[q].empty()) is_plane_patch[q] = 0;
    }
  }
  for (const CurvedGroup& g : groups) {
    for (uint32_t q : g.patches) is_plane_patch[q] = 0;
    cands.push_back({g.type, facesOf(g.patches)});
  }

  // Plane regions: every patch in no curved region; coplanar neighbours joined.
  {
    UnionFind dsu(P.size());
    const double cos_coplanar = std::cos(prm.coplanar_angle_deg * M_PI / 180.0);
    if (prm.merge_coplanar) {
      std::vector<FitResult> pf(P.size());
      std::vector<uint8_t> has(P.size(), 0);
      std::vector<Vec3> pts, nrm;
      for (uint32_t q = 0; q < P.size(); ++q) {
        if (!is_plane_patch[q]) continue;
        regionPoints(ctx, P.faces[q], pts, nrm);
        Primitive pr;
        pr.type = SurfaceType::Plane;
        pr.axis = P.normal[q];
        double d = 0;
        for (const Vec3& p : pts) d += dot(pr.axis, p);
        pr.offset = d / double(pts.size());
        pf[q].prim = pr;
        has[q] = 1;
      }
      for (uint32_t a = 0; a < P.size(); ++a) {
        if (!has[a]) continue;
        for (uint32_t b : P.nbrs[a]) {
          if (b <= a || !has[b]) continue;
          const bool a_big = P.area[a] >= P.area[b];
          const uint32_t big = a_big ? a : b, small = a_big ? b : a;
          // Normals too: a thin strip across the plane (a tiny step or a
          // narrow fillet) has its vertices near the plane as well.
          if (dot(P.normal[a], P.normal[b]) < cos_coplanar) continue;
          if (relativeDeviation(ctx, P.faces[small], pf[big].prim) <= 1.0) dsu.unite(a, b);
        }
      }
    }
    std::vector<int32_t> idx(P.size(), -1);
    for (uint32_t q = 0; q < P.size(); ++q) {
      if (!is_plane_patch[q]) continue;
      const uint32_t r = dsu.find(q);
      if (idx[r] < 0) {
        idx[r] = int32_t(cands.size());
        cands.push_back({SurfaceType::Plane, {}});
      }
      auto& f = cands[idx[r]].faces;
      f.insert(f.end(), P.faces[q].begin(), P.faces[q].end());
    }
    for (auto& c : cands) std::sort(c.faces.begin(), c.faces.end());
  }

  // Order regions by their first face.
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.faces[0] < b.faces[0]; });
  res.region_of_face.assign(F, -1);
  for (size_t r = 0; r < cands.size(); ++r)
    for (uint32_t f : cands[r].faces) res.region_of_face[f] = int32_t(r);

  auto fitRegion = [&](SurfaceType type, const std::vector<uint32_t>& faces, const Vec3& hint) {
    std::vector<Vec3> pts, nrm;
    regionPoints(ctx, faces, pts, nrm);
    std::optional<FitResult> f;
    if (type == SurfaceType::Plane) f = fitPlane(pts);
    else if (type == SurfaceType::Cylinder) f = fitCylinder(pts, nrm, hint);
    else if (type == SurfaceType::Cone) f = fitCone(pts, nrm, hint);
    if (!f && type == SurfaceType::Plane && !faces.empty()) {
      // A single sliver: its own plane.
      FitResult r;
      r.prim.type = SurfaceType::Plane;
      r.prim.axis = fn[faces[0]];
      r.prim.offset = dot(r.prim.axis, mesh.corner(faces[0], 0));
      f = evaluateFit(r.prim, pts);
    }
    return f;
  };

  std::vector<Primitive> prims(cands.size());
  for (size_t r = 0; r < cands.size(); ++r) {
    const auto f = fitRegion(cands[r].type, cands[r].faces, {});
    if (f) prims[r] = f->prim;
  }

  if (prm.grow_regions) {
    const double cos_g = std::cos(prm.grow_angle_deg * M_PI / 180.0);
    std::vector<uint32_t> queue;
    for (uint32_t f = 0; f < F; ++f)
      if (res.region_of_face[f] >= 0) queue.push_back(f);
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const uint32_t f = queue[qi];
      const int32_t r = res.region_of_face[f];
      const Primitive& pr = prims[r];
      if (pr.type == SurfaceType::Freeform) continue;
      adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
        if (res.region_of_face[g] >= 0 || norm2(fn[g]) == 0) return;
        const double tol = std::max(prm.fit_abs_tol, prm.fit_rel_tol * longestEdge(mesh, g));
        for (uint32_t v : mesh.triangles[g])
          if (distanceTo(pr, mesh.positions[v]) > tol) return;
        if (std::fabs(dot(fn[g], normalAt(pr, faceCentroid(mesh, g)))) < cos_g) return;
        res.region_of_face[g] = r;
        queue.push_back(g);
      });
    }
    for (auto& c : cands) c.faces.clear();
    for (uint32_t f = 0; f < F; ++f)
      if (res.region_of_face[f] >= 0) cands[res.region_of_face[f]].faces.push_back(f);
  }

  res.regions.resize(cands.size());
  for (size_t r = 0; r < cands.size(); ++r) {
    Region& R = res.regions[r];
    R.id = uint32_t(r);
    R.type = cands[r].type;
    R.faces = cands[r].faces;
    for (uint32_t f : R.faces) R.area += fa[f];
    const auto f = fitRegion(R.type, R.faces, prims[r].axis);
    if (f) {
      R.fit = f->prim;
      R.rms = f->rms;
    } else {
      R.fit = prims[r];
    }
  }
  for (uint32_t f = 0; f < F; ++f)
    if (!dense[f] && res.region_of_face[f] < 0) res.unassigned_sparse.push_back(f);
  return res;
}

}  // namespace cadseg
