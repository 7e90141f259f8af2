// Region typing and same-surface merging (beyond the paper; runs after §4
// and §5). See include/cadseg/typing.h for the rules.
#include "cadseg/typing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "cadseg/fit.h"

namespace cadseg {

namespace {

struct Sample {
  std::vector<Vec3> pts, nrm;  // unique vertices of the faces, area-weighted vertex normals
  double size = 0;             // diagonal of the vertices' bounding box
  double area = 0;
};

Sample sampleFaces(const Mesh& m, const std::vector<uint32_t>& faces) {
  Sample s;
  std::vector<uint32_t> verts;
  verts.reserve(3 * faces.size());
  for (uint32_t f : faces)
    for (uint32_t v : m.triangles[f]) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  s.pts.resize(verts.size());
  s.nrm.assign(verts.size(), Vec3{});
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t i = 0; i < verts.size(); ++i) {
    const Vec3& p = m.positions[verts[i]];
    s.pts[i] = p;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  s.size = verts.empty() ? 0 : norm(hi - lo);
  for (uint32_t f : faces) {
    const Vec3& a = m.corner(f, 0);
    const Vec3 n2 = cross(m.corner(f, 1) - a, m.corner(f, 2) - a);  // 2 x area x normal
    s.area += 0.5 * norm(n2);
    for (uint32_t v : m.triangles[f]) {
      const size_t i = size_t(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
      s.nrm[i] += n2;
    }
  }
  for (Vec3& n : s.nrm) n = normalized(n);
  return s;
}

double tolerance(const TypingParams& p, double size) { return std::max(p.fit_abs_tol, p.fit_rel_tol * size); }

bool accepts(const FitResult& f, double tol, const TypingParams& p) {
  return std::isfinite(f.rms) && f.rms <= tol && f.max_dev <= p.max_dev_factor * tol;
}

// Parameters each primitive has: a fit needs clearly more distinct points.
size_t minPoints(SurfaceType t) {
  switch (t) {
    case SurfaceType::Plane: return 3;
    case SurfaceType::Cylinder: return 7;
    case SurfaceType::Cone: return 8;
    case SurfaceType::Sphere: return 6;
    case SurfaceType::Torus: return 10;
    default: return 0;
  }
}

bool planeNormalsAgree(const Mesh& m, const std::vector<uint32_t>& faces, const Vec3& n, double max_deg) {
  const double c = std::cos(max_deg * M_PI / 180.0);
  for (uint32_t f : faces) {
    const Vec3 fn = faceNormal(m, f);
    if (norm2(fn) == 0) continue;  // zero-area faces have no normal
    if (std::fabs(dot(fn, n)) < c) return false;
  }
  return true;
}

std::optional<FitResult> fitType(SurfaceType t, const Sample& s, const Vec3& axis_hint) {
  switch (t) {
    case SurfaceType::Plane: return fitPlane(s.pts);
    case SurfaceType::Cylinder: return fitCylinder(s.pts, s.nrm, axis_hint);
    case SurfaceType::Cone: return fitCone(s.pts, s.nrm, axis_hint);
    case SurfaceType::Sphere: return fitSphere(s.pts);
    case SurfaceType::Torus: return fitTorus(s.pts, s.nrm);
    default: return std::nullopt;
  }
}

}  // namespace

Region typeFaces(const Mesh& m, const std::vector<uint32_t>& faces, const TypingParams& p, const Primitive& hint) {
  Region r;
  r.faces = faces;
  const Sample s = sampleFaces(m, faces);
  r.area = s.area;
  const double tol = tolerance(p, s.size);
  auto finish = [&](const FitResult& f) {
    r.type = f.prim.type;
    r.fit = f.prim;
    r.rms = f.rms;
    return r;
  };
  // A hint from §4 (a Gauss-map cylinder or cone) is kept when it still fits:
  // small regions cannot determine their surface on their own.
  if (hint.type != SurfaceType::Freeform && hint.type != SurfaceType::Plane) {
    const FitResult e = evaluateFit(hint, s.pts);
    if (accepts(e, tol, p) && !(s.pts.size() >= 3 && fitPlane(s.pts) && accepts(*fitPlane(s.pts), tol, p) &&
                                planeNormalsAgree(m, faces, fitPlane(s.pts)->prim.axis, p.plane_normal_deg))) {
      // Refit with the hint's axis when the region can carry it.
      if (s.pts.size() >= minPoints(hint.type))
        if (auto f = fitType(hint.type, s, hint.axis); f && accepts(*f, tol, p)) return finish(*f);
      return finish(e);
    }
  }
  for (SurfaceType t : {SurfaceType::Plane, SurfaceType::Cylinder, SurfaceType::Cone, SurfaceType::Sphere,
                        SurfaceType::Torus}) {
    if (s.pts.size() < minPoints(t)) continue;
    auto f = fitType(t, s, t == hint.type ? hint.axis : Vec3{});
    if (!f || !accepts(*f, tol, p)) continue;
    if (t == SurfaceType::Plane && !planeNormalsAgree(m, faces, f->prim.axis, p.plane_normal_deg)) continue;
    return finish(*f);
  }
  r.type = SurfaceType::Freeform;
  r.fit = Primitive{};
  r.rms = 0;
  return r;
}

void typeAndMergeRegions(const Mesh& m, const Adjacency& adj, std::vector<int32_t>& rof, std::vector<Region>& regions,
                         const TypingParams& p) {
  const size_t nf = m.numFaces();
  // Faces per incoming region id (the per-face labels are the truth).
  int32_t nreg = 0;
  for (int32_t r : rof) nreg = std::max(nreg, r + 1);
  std::vector<std::vector<uint32_t>> faces(nreg);
  for (uint32_t f = 0; f < nf; ++f)
    if (rof[f] >= 0) faces[rof[f]].push_back(f);
  std::vector<Region> typed(nreg);
  for (int32_t r = 0; r < nreg; ++r) {
    if (faces[r].empty()) continue;
    const Primitive hint = size_t(r) < regions.size() ? regions[r].fit : Primitive{};
    typed[r] = typeFaces(m, faces[r], p, hint);
  }

  // Same-surface merging over the region adjacency graph: pairs in order of
  // decreasing shared boundary length; the smaller side's vertices are tested
  // against the larger side's primitive.
  std::vector<int32_t> parent(nreg);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto sharedBoundaries = [&]() {
    std::map<std::pair<int32_t, int32_t>, double> len;
    for (uint32_t e = 0; e < adj.numEdges(); ++e) {
      const uint32_t b = adj.edge_offsets[e], k = adj.valence(e);
      if (k < 2) continue;
      const uint32_t h0 = adj.edge_he[b];
      const Tri& t = m.triangles[h0 / 3];
      const double l = norm(m.positions[t[h0 % 3]] - m.positions[t[(h0 % 3 + 1) % 3]]);
      for (uint32_t i = 0; i < k; ++i)
        for (uint32_t j = i + 1; j < k; ++j) {
          int32_t a = rof[adj.edge_he[b + i] / 3], c = rof[adj.edge_he[b + j] / 3];
          if (a < 0 || c < 0) continue;
          a = find(a);
          c = find(c);
          if (a == c) continue;
          len[{std::min(a, c), std::max(a, c)}] += l;
        }
    }
    std::vector<std::tuple<double, int32_t, int32_t>> pairs;
    for (auto& [k, l] : len) pairs.emplace_back(-l, k.first, k.second);
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  };
  // Per root: area, faces and vertex bounding box (for the tolerance).
  std::vector<double> area(nreg, 0);
  std::vector<std::vector<uint32_t>> gfaces = faces;
  std::vector<Vec3> lo(nreg, Vec3{1e300, 1e300, 1e300}), hi(nreg, Vec3{-1e300, -1e300, -1e300});
  for (int32_t r = 0; r < nreg; ++r) {
    area[r] = typed[r].area;
    for (uint32_t f : faces[r])
      for (uint32_t v : m.triangles[f]) {
        const Vec3& q = m.positions[v];
        lo[r] = {std::min(lo[r].x, q.x), std::min(lo[r].y, q.y), std::min(lo[r].z, q.z)};
        hi[r] = {std::max(hi[r].x, q.x), std::max(hi[r].y, q.y), std::max(hi[r].z, q.z)};
      }
  }
  // A root's primitive is that of its largest member.
  std::vector<Primitive> prim(nreg);
  for (int32_t r = 0; r < nreg; ++r) prim[r] = typed[r].fit;
  auto unite = [&](int32_t small, int32_t big) {
    parent[small] = big;
    area[big] += area[small];
    gfaces[big].insert(gfaces[big].end(), gfaces[small].begin(), gfaces[small].end());
    std::vector<uint32_t>().swap(gfaces[small]);
    lo[big] = {std::min(lo[big].x, lo[small].x), std::min(lo[big].y, lo[small].y), std::min(lo[big].z, lo[small].z)};
    hi[big] = {std::max(hi[big].x, hi[small].x), std::max(hi[big].y, hi[small].y), std::max(hi[big].z, hi[small].z)};
  };
  if (p.merge) {
    bool changed = true;
    for (int round = 0; changed && round < 4; ++round) {
      changed = false;
      for (auto& [negl, a0, c0] : sharedBoundaries()) {
        (void)negl;
        const int32_t a = find(a0), c = find(c0);
        if (a == c) continue;
        const int32_t big = area[a] >= area[c] ? a : c, small = big == a ? c : a;
        const Primitive& pb = prim[big];
        if (pb.type == SurfaceType::Freeform) continue;
        const Primitive& ps = prim[small];
        if (ps.type != SurfaceType::Freeform && ps.type != pb.type) continue;
        // The larger side defines the surface and its tolerance.
        const Sample s = sampleFaces(m, gfaces[small]);
        const double tol = p.merge_factor * tolerance(p, norm(hi[big] - lo[big]));
        const FitResult e = evaluateFit(pb, s.pts);
        if (!(e.max_dev <= tol)) continue;
        if (pb.type == SurfaceType::Plane && !planeNormalsAgree(m, gfaces[small], pb.axis, p.plane_normal_deg))
          continue;
        unite(small, big);
        changed = true;
      }
    }
  }
  if (p.absorb_area > 0) {
    double total = 0;
    for (int32_t r = 0; r < nreg; ++r) total += typed[r].area;
    for (auto& [negl, a0, c0] : sharedBoundaries()) {
      (void)negl;
      const int32_t a = find(a0), c = find(c0);
      if (a == c) continue;
      for (auto [x, y] : {std::pair{a, c}, std::pair{c, a}}) {
        if (prim[x].type == SurfaceType::Freeform && area[x] < p.absorb_area * total) {
          unite(x, y);
          break;
        }
      }
    }
  }

  // Collect merged groups, refit the merged ones, number by first face.
  std::vector<int32_t> newid(nreg, -1);
  std::vector<Region> out;
  std::vector<int32_t> rof2(nf, -1);
  for (uint32_t f = 0; f < nf; ++f) {
    if (rof[f] < 0) continue;
    const int32_t root = find(rof[f]);
    if (newid[root] < 0) {
      newid[root] = int32_t(out.size());
      out.emplace_back();
    }
    rof2[f] = newid[root];
    out[newid[root]].faces.push_back(f);
  }
  std::vector<int32_t> members(nreg, 0);
  for (int32_t r = 0; r < nreg; ++r)
    if (!faces[r].empty()) ++members[find(r)];
  for (int32_t r = 0; r < nreg; ++r) {
    if (faces[r].empty() || find(r) != r) continue;
    Region& o = out[newid[r]];
    if (members[r] == 1) {
      std::vector<uint32_t> fs = std::move(o.faces);
      o = typed[r];
      o.faces = std::move(fs);
    } else {
      std::vector<uint32_t> fs = o.faces;
      o = typeFaces(m, o.faces, p, prim[r]);
      // Absorbed fragments may spoil the union's fit: the surface is still
      // the one the largest member defined.
      if (o.type == SurfaceType::Freeform && prim[r].type != SurfaceType::Freeform) {
        o.type = prim[r].type;
        o.fit = prim[r];
        o.rms = evaluateFit(prim[r], sampleFaces(m, fs).pts).rms;
      }
    }
    o.id = uint32_t(newid[r]);
  }
  rof = std::move(rof2);
  regions = std::move(out);
}

}  // namespace cadseg
