// Region typing and same-surface merging (beyond the paper; runs after §4
// and §5). See include/cadseg/typing.h for the rules.
#include "cadseg/typing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "cadseg/fit.h"
#include "cadseg/sparse.h"
#include "mesh/union_find.h"

namespace cadseg {

namespace {

struct Sample {
  std::vector<Vec3> pts, nrm;  // unique vertices of the faces, area-weighted vertex normals
  double size = 0;             // diagonal of the vertices' bounding box
  double area = 0;
};

Sample sampleFaces(const Mesh& m, const std::vector<uint32_t>& faces) {
  Sample s;
  // Unique vertices in increasing id order, found with a per-thread slot
  // array over the mesh's vertices (reset after use) instead of sorting
  // every corner.
  thread_local std::vector<uint32_t> slot;
  if (slot.size() < m.positions.size()) slot.resize(m.positions.size(), kNone);
  std::vector<uint32_t> verts;
  verts.reserve(faces.size() + 2);
  for (uint32_t f : faces)
    for (uint32_t v : m.triangles[f])
      if (slot[v] == kNone) {
        slot[v] = 0;
        verts.push_back(v);
      }
  std::sort(verts.begin(), verts.end());
  for (size_t i = 0; i < verts.size(); ++i) slot[verts[i]] = uint32_t(i);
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
    for (uint32_t v : m.triangles[f]) s.nrm[slot[v]] += n2;
  }
  for (uint32_t v : verts) slot[v] = kNone;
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

// Largest angle (degrees) a face's vertices span around a cylinder's or
// cone's axis; 0 for other types.
double maxFacetSpan(const Mesh& m, const std::vector<uint32_t>& faces, const Primitive& pr) {
  if (pr.type != SurfaceType::Cylinder && pr.type != SurfaceType::Cone) return 0;
  const Vec3 a = normalized(pr.axis);
  const Vec3 t = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(a, t)), e2 = cross(a, e1);
  double worst = 0;
  for (uint32_t f : faces) {
    double th[3];
    for (int c = 0; c < 3; ++c) {
      const Vec3 v = m.corner(f, c) - pr.point;
      th[c] = std::atan2(dot(v, e2), dot(v, e1));
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        double d = std::fabs(th[i] - th[j]);
        if (d > M_PI) d = 2 * M_PI - d;
        worst = std::max(worst, d);
      }
  }
  return worst * 180.0 / M_PI;
}

// What §4 finds a torus's grid rows as (or what they merged into).
bool rowLike(const Primitive& q) { return q.type == SurfaceType::Cone || q.type == SurfaceType::Torus; }

// Two axial primitives (cylinder, cone, torus) on one axis line: within
// 1 degree and 1e-3 (scaled frame) of each other.
bool coaxial(const Primitive& a, const Primitive& b) {
  auto axial = [](const Primitive& q) {
    return q.type == SurfaceType::Cylinder || q.type == SurfaceType::Cone || q.type == SurfaceType::Torus;
  };
  if (!axial(a) || !axial(b)) return false;
  const Vec3 da = normalized(a.axis), db = normalized(b.axis);
  if (std::fabs(dot(da, db)) < std::cos(M_PI / 180.0)) return false;
  const Vec3 v = b.point - a.point;
  return norm(v - da * dot(v, da)) < 1e-3;
}

// Area-weighted mean angle (degrees) between the faces' normals and the
// primitive's normal at their centroids. Vertices alone can lie on a wrong
// surface (both rims of a closed cylinder lie on one sphere); facets of the
// right surface deviate only by their chord angle.
double meanNormalDeviation(const Mesh& m, const std::vector<uint32_t>& faces, const Primitive& pr) {
  double wsum = 0, asum = 0;
  for (uint32_t f : faces) {
    const double a = faceArea(m, f);
    if (a <= 0) continue;
    const double c = std::min(1.0, std::fabs(dot(faceNormal(m, f), normalAt(pr, faceCentroid(m, f)))));
    wsum += a * std::acos(c);
    asum += a;
  }
  return asum > 0 ? wsum / asum * 180.0 / M_PI : 0.0;
}

// Angle (degrees) between face f's normal and the primitive's normal at its
// centroid, either orientation.
double faceNormalDeg(const Mesh& m, uint32_t f, const Primitive& pr) {
  const double c = std::fabs(dot(faceNormal(m, f), normalAt(pr, faceCentroid(m, f))));
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

// The "exact" tolerance (CAD precision up to float noise) of a part of the
// given size: torus-row chains, blend growing, the own-surface test.
double exactTolerance(const TypingParams& p, double size) {
  return std::max(p.exact_abs_tol, p.row_fit_rel_tol * size);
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


// Relabels regions by their connected pieces within one body: a body is a
// connected component through two-sided edges (a solid's shell); touching
// bodies of an assembly meet at non-manifold edges, and a region never
// spans two of them. origin[new id] = old id.
std::vector<int32_t> bodyPieces(const Mesh& m, const Adjacency& adj, std::vector<int32_t>& rof,
                                std::vector<int32_t>& body) {
  const size_t nf = m.numFaces();
  body.assign(nf, -1);
  // At a non-manifold edge, each face continues into the face met first when
  // turning about the edge into the solid behind it (radial order); mutual
  // choices connect, as a two-sided edge does.
  std::vector<std::vector<uint32_t>> extra(nf);
  for (uint32_t e = 0; e < adj.numEdges(); ++e) {
    const uint32_t k = adj.valence(e), b = adj.edge_offsets[e];
    if (k < 3) continue;
    const uint32_t h0 = adj.edge_he[b];
    const Tri& t0 = m.triangles[h0 / 3];
    uint32_t lo = t0[h0 % 3], hi = t0[(h0 % 3 + 1) % 3];
    if (lo > hi) std::swap(lo, hi);
    const Vec3 d = normalized(m.positions[hi] - m.positions[lo]);
    const Vec3 ref = std::fabs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 e1 = normalized(cross(d, ref)), e2 = cross(d, e1);
    std::vector<std::pair<double, uint32_t>> around;  // (angle, face)
    std::vector<int> towards(k, 0);                    // +1: inside lies at larger angles
    for (uint32_t i = 0; i < k; ++i) {
      const uint32_t h = adj.edge_he[b + i], f = h / 3;
      const Vec3 w = m.corner(f, int((h % 3 + 2) % 3)) - m.positions[lo];
      const double th = std::atan2(dot(w, e2), dot(w, e1));
      around.emplace_back(th, i);
      const Vec3 tang = cross(d, w);
      towards[i] = dot(tang, faceNormal(m, f)) < 0 ? +1 : -1;
    }
    // Coincident faces (touching bodies) share an angle: order them so that
    // each face's inside side faces away from its twin's (angle + ε·towards).
    for (auto& [th, i] : around)
      if (th < -M_PI + 1e-9) th += 2 * M_PI;
    std::sort(around.begin(), around.end(), [&](const auto& x, const auto& y) {
      if (std::fabs(x.first - y.first) > 1e-9) return x.first < y.first;
      if (towards[x.second] != towards[y.second]) return towards[x.second] < towards[y.second];
      return x.second < y.second;
    });
    // Stacks: runs of faces at one angle facing the same way (identical
    // copies of a face, as duplicated bodies give). A face continues into the
    // face of the same rank in the neighbouring stack, so copy k stays with
    // copy k.
    std::vector<uint32_t> stack_of(k), rank(k), first;
    for (uint32_t r = 0; r < k; ++r) {
      const bool same = r > 0 && std::fabs(around[r].first - around[r - 1].first) <= 1e-9 &&
                        towards[around[r].second] == towards[around[r - 1].second];
      if (!same) first.push_back(r);
      stack_of[around[r].second] = uint32_t(first.size() - 1);
      rank[around[r].second] = r - first.back();
    }
    const uint32_t ns = uint32_t(first.size());
    auto stackSize = [&](uint32_t st) { return (st + 1 < ns ? first[st + 1] : k) - first[st]; };
    auto choice = [&](uint32_t i) {
      const uint32_t st = (stack_of[i] + (towards[i] > 0 ? 1 : ns - 1)) % ns;
      const uint32_t rk = std::min(rank[i], stackSize(st) - 1);
      return around[first[st] + rk].second;
    };
    for (uint32_t i = 0; i < k; ++i) {
      const uint32_t j = choice(i);
      if (j != i && choice(j) == i && i < j) {
        const uint32_t fi = adj.edge_he[b + i] / 3, fj = adj.edge_he[b + j] / 3;
        extra[fi].push_back(fj);
        extra[fj].push_back(fi);
      }
    }
  }
  std::vector<uint32_t> stack;
  int32_t nb = 0;
  for (uint32_t s = 0; s < nf; ++s) {
    if (body[s] >= 0) continue;
    body[s] = nb;
    stack.push_back(s);
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      for (uint32_t c = 0; c < 3; ++c) {
        const uint32_t o = adj.pair[3 * f + c];
        if (o != kNone && body[o / 3] < 0) {
          body[o / 3] = nb;
          stack.push_back(o / 3);
        }
      }
      for (uint32_t g : extra[f])
        if (body[g] < 0) {
          body[g] = nb;
          stack.push_back(g);
        }
    }
    ++nb;
  }
  std::map<std::pair<int32_t, int32_t>, int32_t> keys;
  std::vector<int32_t> key(nf, -1), label;
  for (uint32_t f = 0; f < nf; ++f)
    if (rof[f] >= 0) key[f] = keys.try_emplace({rof[f], body[f]}, int32_t(keys.size())).first->second;
  const uint32_t n = labelComponents(m, adj, key, label);
  std::vector<int32_t> origin(n, -1);
  for (uint32_t f = 0; f < nf; ++f)
    if (label[f] >= 0) origin[label[f]] = rof[f];
  rof = std::move(label);
  return origin;
}

// Re-segments one freeform region on its own with §4's Algorithm 1 (all its
// faces sparse); returns the pieces (global face ids): the §4 regions, then
// the connected leftovers.
std::vector<std::vector<uint32_t>> splitBySparse(const Mesh& m, const std::vector<uint32_t>& faces,
                                                 const SparseParams& sp) {
  Mesh sub;
  std::unordered_map<uint32_t, uint32_t> vmap;
  sub.triangles.reserve(faces.size());
  for (uint32_t f : faces) {
    Tri t;
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = m.triangles[f][c];
      auto it = vmap.find(v);
      if (it == vmap.end()) {
        it = vmap.emplace(v, uint32_t(sub.positions.size())).first;
        sub.positions.push_back(m.positions[v]);
      }
      t[c] = it->second;
    }
    sub.triangles.push_back(t);
  }
  const Adjacency sadj = buildAdjacency(sub);
  const SparseResult sr = segmentSparse(sub, sadj, std::vector<uint8_t>(faces.size(), 0), sp);
  std::vector<std::vector<uint32_t>> pieces(sr.regions.size());
  std::vector<int32_t> key(faces.size(), -1), comp;
  for (size_t i = 0; i < faces.size(); ++i) {
    const int32_t r = sr.region_of_face[i];
    if (r >= 0) pieces[r].push_back(faces[i]);
    else key[i] = 0;
  }
  const uint32_t nc = labelComponents(sub, sadj, key, comp);
  const size_t base = pieces.size();
  pieces.resize(base + nc);
  for (size_t i = 0; i < faces.size(); ++i)
    if (comp[i] >= 0) pieces[base + comp[i]].push_back(faces[i]);
  std::erase_if(pieces, [](const std::vector<uint32_t>& v) { return v.empty(); });
  for (auto& pc : pieces) std::sort(pc.begin(), pc.end());
  std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return pieces;
}

// Blend growing in one freeform region (cadseg, beyond the paper): adjacent
// blends of one curvature (tori meeting tori, a sphere beside them) form
// one mean-shift group that no single primitive fits. Seeds in face order:
// a seed's rings (blend_seed_rings) fitted as a sphere, else a torus, to
// CAD precision (RMS at most row_fit_rel_tol x their size); the primitive
// grows over adjacent faces whose vertices lie on it (max_dev_factor x the
// same tolerance of the grown part's size) and whose normals agree
// (curved_normal_deg), is refitted and grown once more. Kept with at least
// blend_min_faces faces. Returns the grown pieces, then the connected
// leftovers; empty when nothing grew. Each face seeds at most once;
// max(blend_max_failures, blend_failure_share x faces) failures in a row
// end it.
std::vector<std::vector<uint32_t>> growBlends(const Mesh& m, const Adjacency& adj, const std::vector<uint32_t>& faces,
                                              const TypingParams& p) {
  const uint32_t n = uint32_t(faces.size());
  std::unordered_map<uint32_t, uint32_t> loc;
  loc.reserve(faces.size());
  for (uint32_t i = 0; i < n; ++i) loc.emplace(faces[i], i);
  std::vector<int32_t> owner(n, -1);
  std::vector<uint8_t> tried(n, 0);
  std::vector<uint32_t> stamp(n, kNone);
  std::vector<std::vector<uint32_t>> grown;
  auto tight = [&](double size) { return exactTolerance(p, size); };
  auto nbrs = [&](uint32_t i, auto&& fn) {
    adj.forEachNeighbour(faces[i], [&](uint32_t g, uint32_t, uint32_t) {
      const auto it = loc.find(g);
      if (it != loc.end() && owner[it->second] < 0) fn(it->second);
    });
  };
  auto fitsTight = [&](const std::optional<FitResult>& f, double size) {
    if (!f || !std::isfinite(f->rms) || f->rms > tight(size) || f->max_dev > p.max_dev_factor * tight(size))
      return false;
    // A huge sphere or torus fits any gentle patch: blends are smaller than the part.
    const Primitive& q = f->prim;
    if (q.type == SurfaceType::Sphere) return q.radius <= p.blend_max_sphere_radius;
    return std::abs(q.radius) <= p.blend_max_torus_radius && q.radius2 <= p.blend_max_torus_radius;
  };
  auto onSurface = [&](uint32_t i, const Primitive& pr, double tol) {
    const uint32_t f = faces[i];
    for (uint32_t v : m.triangles[f])
      if (distanceTo(pr, m.positions[v]) > tol) return false;
    return faceNormalDeg(m, f, pr) <= p.curved_normal_deg;
  };
  uint32_t failures = 0;
  const double share = std::clamp(p.blend_failure_share, 0.0, 1.0);  // NaN-safe below: checked by the pipeline
  const uint32_t max_failures = std::max(p.blend_max_failures, static_cast<uint32_t>(share * n));
  for (uint32_t seed = 0; seed < n && failures < max_failures; ++seed) {
    if (owner[seed] >= 0 || tried[seed]) continue;
    std::vector<uint32_t> ring{seed}, cur{seed}, next;
    stamp[seed] = seed;
    for (uint32_t k = 0; k < p.blend_seed_rings; ++k) {
      next.clear();
      for (uint32_t i : cur)
        nbrs(i, [&](uint32_t j) {
          if (stamp[j] == seed) return;
          stamp[j] = seed;
          next.push_back(j);
          ring.push_back(j);
        });
      cur.swap(next);
    }
    // A failed seed seeds no more; its ring's faces still may (a ring that
    // strays onto a neighbouring surface fails for the whole ring).
    auto fail = [&] {
      tried[seed] = 1;
      ++failures;
    };
    // Developable rings (planes, cylinder and cone strips: their normals lie
    // on one circle of the Gauss sphere) seed no sphere or torus; skipped
    // without a fit and without counting as a failure.
    {
      Eigen::Vector3d mu = Eigen::Vector3d::Zero();
      for (uint32_t i : ring) {
        const Vec3 nf = faceNormal(m, faces[i]);
        mu += Eigen::Vector3d(nf.x, nf.y, nf.z);
      }
      mu /= double(ring.size());
      Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
      for (uint32_t i : ring) {
        const Vec3 nf = faceNormal(m, faces[i]);
        const Eigen::Vector3d d = Eigen::Vector3d(nf.x, nf.y, nf.z) - mu;
        c += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(c);
      if (!(es.eigenvalues()(0) > p.blend_developable_ratio * es.eigenvalues()(2))) {
        tried[seed] = 1;
        continue;
      }
    }
    std::vector<uint32_t> ring_faces;
    for (uint32_t i : ring) ring_faces.push_back(faces[i]);
    const Sample rs = sampleFaces(m, ring_faces);
    std::optional<FitResult> fit;
    for (SurfaceType t : {SurfaceType::Sphere, SurfaceType::Torus}) {
      if (rs.pts.size() < minPoints(t) + 2) continue;
      auto f = fitType(t, rs, {});
      if (fitsTight(f, rs.size)) {
        fit = f;
        break;
      }
    }
    if (!fit) {
      fail();
      continue;
    }
    const int32_t gid = int32_t(grown.size());
    std::vector<uint32_t> members;
    auto grow = [&](const Primitive& pr, double tol) {
      std::vector<uint32_t> queue = members;
      if (members.empty())
        for (uint32_t i : ring)
          if (onSurface(i, pr, tol)) {
            owner[i] = gid;
            members.push_back(i);
            queue.push_back(i);
          }
      for (size_t q = 0; q < queue.size(); ++q)
        nbrs(queue[q], [&](uint32_t j) {
          if (owner[j] >= 0 || !onSurface(j, pr, tol)) return;
          owner[j] = gid;
          members.push_back(j);
          queue.push_back(j);
        });
    };
    // First grown with the seed ring's tolerance widened
    // (blend_seed_tol_factor), then with the grown part's own.
    grow(fit->prim, p.max_dev_factor * tight(rs.size) * p.blend_seed_tol_factor);
    if (!members.empty()) {
      std::vector<uint32_t> mf;
      for (uint32_t i : members) mf.push_back(faces[i]);
      const Sample ms = sampleFaces(m, mf);
      auto refit = fitType(fit->prim.type, ms, {});
      if (fitsTight(refit, ms.size)) grow(refit->prim, p.max_dev_factor * tight(ms.size));
    }
    if (members.size() < p.blend_min_faces) {
      for (uint32_t i : members) owner[i] = -1;
      fail();
      continue;
    }
    failures = 0;
    std::vector<uint32_t> piece;
    for (uint32_t i : members) piece.push_back(faces[i]);
    std::sort(piece.begin(), piece.end());
    grown.push_back(std::move(piece));
  }
  if (grown.empty()) return {};
  // Leftovers: connected parts of the unowned faces.
  std::vector<uint32_t> seen(n, 0);
  for (uint32_t i = 0; i < n; ++i) {
    if (owner[i] >= 0 || seen[i]) continue;
    std::vector<uint32_t> comp{i}, piece;
    seen[i] = 1;
    for (size_t q = 0; q < comp.size(); ++q)
      nbrs(comp[q], [&](uint32_t j) {
        if (seen[j]) return;
        seen[j] = 1;
        comp.push_back(j);
      });
    for (uint32_t j : comp) piece.push_back(faces[j]);
    std::sort(piece.begin(), piece.end());
    grown.push_back(std::move(piece));
  }
  return grown;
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
    auto planeFits = [&] {
      if (s.pts.size() < 3) return false;
      const auto pl = fitPlane(s.pts);
      return pl && accepts(*pl, tol, p) && planeNormalsAgree(m, faces, pl->prim.axis, p.plane_normal_deg);
    };
    if (accepts(e, tol, p) && maxFacetSpan(m, faces, hint) <= p.max_facet_span_deg &&
        meanNormalDeviation(m, faces, hint) <= p.curved_normal_deg && !planeFits()) {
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
    if (maxFacetSpan(m, faces, f->prim) > p.max_facet_span_deg) continue;
    if (t != SurfaceType::Plane && meanNormalDeviation(m, faces, f->prim) > p.curved_normal_deg) continue;
    return finish(*f);
  }
  r.type = SurfaceType::Freeform;
  r.fit = Primitive{};
  r.rms = 0;
  return r;
}

void typeAndMergeRegions(const Mesh& m, const Adjacency& adj, std::vector<int32_t>& rof, std::vector<Region>& regions,
                         const TypingParams& p, const SparseParams& sparse) {
  const size_t nf = m.numFaces();
  // Faces per region piece (the per-face labels are the truth).
  std::vector<int32_t> body;
  const std::vector<int32_t> origin = bodyPieces(m, adj, rof, body);
  int32_t nreg = int32_t(origin.size());
  std::vector<std::vector<uint32_t>> faces(nreg);
  for (uint32_t f = 0; f < nf; ++f)
    if (rof[f] >= 0) faces[rof[f]].push_back(f);
  // Regions are typed independently (in parallel; results by index).
  std::vector<Region> typed(nreg);
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, nreg, 1), [&](const tbb::blocked_range<int32_t>& range) {
    for (int32_t r = range.begin(); r < range.end(); ++r) {
      const int32_t o = origin[r];
      const Primitive hint = size_t(o) < regions.size() ? regions[o].fit : Primitive{};
      typed[r] = typeFaces(m, faces[r], p, hint);
    }
  });
  // Region r gives way to its pieces: the first keeps id r, the others get
  // new ids in order.
  auto replaceByPieces = [&](int32_t r, std::vector<std::vector<uint32_t>>& pieces, std::vector<Region>& tp) {
    for (size_t i = 0; i < pieces.size(); ++i) {
      int32_t id = r;
      if (i > 0) {
        id = nreg++;
        faces.emplace_back();
        typed.emplace_back();
      }
      faces[id] = std::move(pieces[i]);
      typed[id] = std::move(tp[i]);
      for (uint32_t f : faces[id]) rof[f] = id;
    }
  };
  // Freeform regions may hold several surfaces (small features meshed
  // densely): re-segment each alone and keep the split when a piece fits.
  // Each region's split depends on its own faces only: computed in
  // parallel, applied in region order.
  if (p.split_min_faces > 0) {
    const int32_t n0 = nreg;
    struct Split {
      bool apply = false;
      std::vector<std::vector<uint32_t>> pieces;
      std::vector<Region> tp;
    };
    std::vector<int32_t> cand;
    for (int32_t r = 0; r < n0; ++r)
      if (typed[r].type == SurfaceType::Freeform && faces[r].size() >= p.split_min_faces) cand.push_back(r);
    std::vector<Split> splits(cand.size());
    auto splitOne = [&](int32_t r, Split& out) {
      std::vector<std::vector<uint32_t>> pieces = splitBySparse(m, faces[r], sparse);
      if (pieces.size() <= 1) return;
      std::vector<Region> tp;
      for (const auto& pc : pieces) tp.push_back(typeFaces(m, pc, p));
      // A blend's grid quads are planar too: a plane piece is a true plane
      // only when it is α_area times larger than every face next to it in
      // the region (paper §4.3's area rule). The others, and freeform
      // pieces, go back to one pool whose connected parts are retyped.
      std::vector<int32_t> piece_of(nf, -1);
      for (size_t i = 0; i < pieces.size(); ++i)
        for (uint32_t f : pieces[i]) piece_of[f] = int32_t(i);
      std::vector<uint8_t> keep(pieces.size(), 0);
      bool any = false;
      for (size_t i = 0; i < pieces.size(); ++i) {
        if (tp[i].type == SurfaceType::Freeform) continue;
        if (tp[i].type == SurfaceType::Plane) {
          // ...or when most of its boundary inside the region is a sharp
          // edge (the box's faces), which a blend's quads never have.
          double nb = 0, blen = 0, sharp = 0;
          const double cs = std::cos(p.plane_sharp_deg * M_PI / 180.0);
          for (uint32_t f : pieces[i])
            adj.forEachNeighbour(f, [&](uint32_t g, uint32_t hf, uint32_t) {
              if (piece_of[g] < 0 || piece_of[g] == int32_t(i)) return;
              nb = std::max(nb, faceArea(m, g));
              const Tri& t = m.triangles[f];
              const double l = norm(m.positions[t[(hf % 3 + 1) % 3]] - m.positions[t[hf % 3]]);
              blen += l;
              if (dot(faceNormal(m, f), faceNormal(m, g)) < cs) sharp += l;
            });
          if (tp[i].area <= p.plane_area_ratio * nb && !(blen > 0 && sharp >= 0.5 * blen)) continue;
        }
        keep[i] = 1;
        any = true;
      }
      if (!any) return;
      {
        std::vector<std::vector<uint32_t>> kept;
        std::vector<Region> ktp;
        std::vector<int32_t> key(nf, -1), comp;
        for (size_t i = 0; i < pieces.size(); ++i) {
          if (keep[i]) {
            kept.push_back(std::move(pieces[i]));
            ktp.push_back(std::move(tp[i]));
          } else {
            for (uint32_t f : pieces[i]) key[f] = 0;
          }
        }
        const uint32_t nc = labelComponents(m, adj, key, comp);
        std::vector<std::vector<uint32_t>> pool(nc);
        for (uint32_t f : faces[r])
          if (comp[f] >= 0) pool[comp[f]].push_back(f);
        for (auto& pc : pool) {
          ktp.push_back(typeFaces(m, pc, p));
          kept.push_back(std::move(pc));
        }
        pieces = std::move(kept);
        tp = std::move(ktp);
      }
      out.apply = true;
      out.pieces = std::move(pieces);
      out.tp = std::move(tp);
    };
    tbb::parallel_for(tbb::blocked_range<size_t>(0, cand.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
      for (size_t c = range.begin(); c < range.end(); ++c) splitOne(cand[c], splits[c]);
    });
    for (size_t c = 0; c < cand.size(); ++c)
      if (splits[c].apply) replaceByPieces(cand[c], splits[c].pieces, splits[c].tp);
  }

  // Blend growing in the regions still freeform (see growBlends); computed
  // in parallel, applied in region order.
  if (p.blend_min_region_faces > 0) {
    std::vector<int32_t> cand;
    for (int32_t r = 0; r < nreg; ++r)
      if (typed[r].type == SurfaceType::Freeform && faces[r].size() >= p.blend_min_region_faces) cand.push_back(r);
    std::vector<std::vector<std::vector<uint32_t>>> grown(cand.size());
    std::vector<std::vector<Region>> gtyped(cand.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, cand.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
      for (size_t c = range.begin(); c < range.end(); ++c) {
        grown[c] = growBlends(m, adj, faces[cand[c]], p);
        for (const auto& pc : grown[c]) gtyped[c].push_back(typeFaces(m, pc, p));
      }
    });
    for (size_t c = 0; c < cand.size(); ++c) replaceByPieces(cand[c], grown[c], gtyped[c]);
  }

  // Tiny regions (at most tiny_region_faces faces, often a planar quad that
  // straddles two surfaces) are dissolved face by face: a face joins the
  // neighbouring larger region whose primitive holds its three vertices
  // (merge_factor x tolerance) and agrees with its normal, the best fitting
  // one. Regions in id order, faces ascending: deterministic. The faces of a
  // surface split by such a piece become adjacent again for the merging.
  if (p.merge && p.tiny_region_faces > 0) {
    std::vector<double> size(nreg, 0);
    auto sizeOf = [&](int32_t r) {
      if (size[r] == 0 && !faces[r].empty()) size[r] = std::max(sampleFaces(m, faces[r]).size, 1e-300);
      return size[r];
    };
    for (int32_t r = 0; r < nreg; ++r) {
      if (faces[r].empty() || faces[r].size() > p.tiny_region_faces) continue;
      std::vector<uint32_t> keep;
      for (uint32_t f : faces[r]) {
        int32_t best = -1;
        double best_dev = 0;
        adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
          const int32_t q = rof[g];
          if (q < 0 || q == r || body[g] != body[f] || faces[q].size() <= p.tiny_region_faces) return;
          const Primitive& pr = typed[q].fit;
          if (pr.type == SurfaceType::Freeform) return;
          const double tol = p.merge_factor * tolerance(p, sizeOf(q));
          double dev = 0;
          for (uint32_t v : m.triangles[f]) dev = std::max(dev, distanceTo(pr, m.positions[v]));
          if (dev > tol) return;
          const double lim = pr.type == SurfaceType::Plane ? p.plane_normal_deg : p.curved_normal_deg;
          if (faceNormalDeg(m, f, pr) > lim) return;
          // A chord plane (a shaft's flat) has its corners on the cylinder.
          if (pr.type != SurfaceType::Plane && maxFacetSpan(m, {f}, pr) > p.max_facet_span_deg) return;
          if (best < 0 || dev < best_dev || (dev == best_dev && q < best)) {
            best = q;
            best_dev = dev;
          }
        });
        if (best < 0) {
          keep.push_back(f);
          continue;
        }
        rof[f] = best;
        auto& bf = faces[best];
        bf.insert(std::upper_bound(bf.begin(), bf.end(), f), f);
        typed[best].area += faceArea(m, f);
      }
      if (keep.size() == faces[r].size()) continue;
      faces[r] = keep;
      if (!keep.empty()) typed[r] = typeFaces(m, keep, p, typed[r].fit);
      else typed[r] = Region{};
    }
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
    // Per pair: shared length and the length-weighted sum of the dihedral
    // angles (radians) across it.
    std::map<std::pair<int32_t, int32_t>, std::pair<double, double>> len;
    for (uint32_t e = 0; e < adj.numEdges(); ++e) {
      const uint32_t b = adj.edge_offsets[e], k = adj.valence(e);
      if (k < 2) continue;
      const uint32_t h0 = adj.edge_he[b];
      const Tri& t = m.triangles[h0 / 3];
      const double l = norm(m.positions[t[h0 % 3]] - m.positions[t[(h0 % 3 + 1) % 3]]);
      for (uint32_t i = 0; i < k; ++i)
        for (uint32_t j = i + 1; j < k; ++j) {
          const uint32_t fa = adj.edge_he[b + i] / 3, fc = adj.edge_he[b + j] / 3;
          if (body[fa] != body[fc]) continue;  // touching bodies never merge
          int32_t a = rof[fa], c = rof[fc];
          if (a < 0 || c < 0) continue;
          a = find(a);
          c = find(c);
          if (a == c) continue;
          auto& [sl, sa] = len[{std::min(a, c), std::max(a, c)}];
          sl += l;
          const double cs = dot(faceNormal(m, fa), faceNormal(m, fc));
          sa += l * std::acos(std::clamp(cs, -1.0, 1.0));
        }
    }
    std::vector<std::tuple<double, int32_t, int32_t, double>> pairs;
    for (auto& [k, la] : len) pairs.emplace_back(-la.first, k.first, k.second, la.first > 0 ? la.second / la.first : 0.0);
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
  // Per root: the regions united into it, for the row-chain walk below.
  std::vector<std::vector<int32_t>> united(nreg);
  for (int32_t r = 0; r < nreg; ++r) united[r].assign(1, r);
  auto unite = [&](int32_t small, int32_t big) {
    parent[small] = big;
    united[big].insert(united[big].end(), united[small].begin(), united[small].end());
    std::vector<int32_t>().swap(united[small]);
    area[big] += area[small];
    gfaces[big].insert(gfaces[big].end(), gfaces[small].begin(), gfaces[small].end());
    std::vector<uint32_t>().swap(gfaces[small]);
    lo[big] = {std::min(lo[big].x, lo[small].x), std::min(lo[big].y, lo[small].y), std::min(lo[big].z, lo[small].z)};
    hi[big] = {std::max(hi[big].x, hi[small].x), std::max(hi[big].y, hi[small].y), std::max(hi[big].z, hi[small].z)};
  };
  // Rows of a torus that §4 found as cones: two coaxial circles lie on a
  // cone and three on a torus, so a pair of rows proves nothing. The chain
  // of smooth coaxial cone (or torus) neighbours through big and small is
  // ordered along the profile; its contiguous runs holding both and at
  // least three rows (a merged torus counts three), longest first, are
  // tried as one torus or sphere. Returns whether one merged.
  auto mergeRowChain = [&](int32_t big, int32_t small, const std::map<int32_t, std::vector<int32_t>>& nbr) {
    const Primitive axis_of = prim[big];
    auto rowsOf = [&](int32_t r) { return prim[r].type == SurfaceType::Torus ? 3 : 1; };
    // The distinct roots next to root r (the caller only needs the set).
    auto chainNbrs = [&](int32_t r) {
      std::vector<int32_t> out;
      for (int32_t k : united[r]) {
        const auto it = nbr.find(k);
        if (it == nbr.end()) continue;
        for (int32_t o : it->second) {
          const int32_t q = find(o);
          if (q == r || std::find(out.begin(), out.end(), q) != out.end()) continue;
          if (rowLike(prim[q]) && coaxial(axis_of, prim[q]))
            out.push_back(q);
        }
      }
      return out;
    };
    // Walk both ways from the big-small link; give up on branching chains.
    std::vector<int32_t> left{big}, right{small};
    for (std::vector<int32_t>* side : {&left, &right}) {
      int32_t prev = side == &left ? small : big;
      int32_t cur = side->back();
      while (side->size() < p.row_max_chain) {
        std::vector<int32_t> nx = chainNbrs(cur);
        nx.erase(std::remove(nx.begin(), nx.end(), prev), nx.end());
        if (nx.size() > 1) return false;
        if (nx.empty() || std::find(left.begin(), left.end(), nx[0]) != left.end() ||
            std::find(right.begin(), right.end(), nx[0]) != right.end())
          break;
        prev = cur;
        cur = nx[0];
        side->push_back(cur);
      }
    }
    std::vector<int32_t> chain(left.rbegin(), left.rend());
    chain.insert(chain.end(), right.begin(), right.end());
    const size_t ib = left.size() - 1, is = ib + 1;  // positions of big and small
    // Runs [i, j] containing ib and is, longest first (then leftmost).
    std::vector<std::pair<size_t, size_t>> runs;
    for (size_t i = 0; i <= ib; ++i)
      for (size_t j = is; j < chain.size(); ++j) runs.emplace_back(i, j);
    std::stable_sort(runs.begin(), runs.end(),
                     [](auto x, auto y) { return x.second - x.first > y.second - y.first; });
    for (auto [i, j] : runs) {
      int nrows = 0;
      size_t nfaces = 0;
      for (size_t k = i; k <= j; ++k) {
        nrows += rowsOf(chain[k]);
        nfaces += gfaces[chain[k]].size();
      }
      if (nrows < 3 || nfaces > p.merge_refit_max_faces) continue;
      std::vector<uint32_t> uf;
      for (size_t k = i; k <= j; ++k) uf.insert(uf.end(), gfaces[chain[k]].begin(), gfaces[chain[k]].end());
      const Region u = typeFaces(m, uf, p, prim[big].type == SurfaceType::Torus ? prim[big] : prim[small]);
      if (u.type != SurfaceType::Torus && u.type != SurfaceType::Sphere) continue;
      // Exact: a tessellated torus's vertices lie on it to float noise; a
      // true cone row tangent to a torus fillet only comes close.
      if (!(u.rms <= exactTolerance(p, sampleFaces(m, uf).size))) continue;
      int32_t root = chain[i];
      for (size_t k = i; k <= j; ++k)
        if (area[chain[k]] > area[root]) root = chain[k];
      for (size_t k = i; k <= j; ++k)
        if (chain[k] != root) unite(chain[k], root);
      prim[root] = u.fit;
      return true;
    }
    return false;
  };
  if (p.merge) {
    bool changed = true;
    for (int round = 0; changed && round < 4; ++round) {
      changed = false;
      const auto pairs = sharedBoundaries();
      // Smooth coaxial-row neighbours (cones and tori) for the chains below.
      std::map<int32_t, std::vector<int32_t>> row_nbr;
      if (p.merge_coaxial_rows)
        for (auto& [negl, a0, c0, turn] : pairs) {
          (void)negl;
          if (turn * 180.0 / M_PI > p.row_turn_deg) continue;
          if (!rowLike(prim[a0]) || !rowLike(prim[c0]) || !coaxial(prim[a0], prim[c0])) continue;
          row_nbr[a0].push_back(c0);
          row_nbr[c0].push_back(a0);
        }
      for (auto& [negl, a0, c0, turn] : pairs) {
        (void)negl;
        const int32_t a = find(a0), c = find(c0);
        if (a == c) continue;
        const int32_t big = area[a] >= area[c] ? a : c, small = big == a ? c : a;
        const Primitive& pb = prim[big];
        const Primitive& ps = prim[small];
        const bool curved_b = pb.type != SurfaceType::Plane && pb.type != SurfaceType::Freeform;
        const bool curved_s = ps.type != SurfaceType::Plane && ps.type != SurfaceType::Freeform;
        // 1. The smaller side lies on the larger side's surface (any type:
        //    a blend's planar grid quad or a freeform fragment of it).
        if (pb.type != SurfaceType::Freeform && (ps.type == pb.type || ps.type == SurfaceType::Freeform || curved_b)) {
          const Sample s = sampleFaces(m, gfaces[small]);
          const double tol = p.merge_factor * tolerance(p, norm(hi[big] - lo[big]));
          const FitResult e = evaluateFit(pb, s.pts);
          // A smaller side on its own surface of another type, to CAD
          // precision, that the larger's surface only approximates stays
          // apart (a thin annulus beside the torus fillet it is tangent to).
          // A tiny region (a grid quad is planar on any surface) is not tested.
          const double exact = exactTolerance(p, s.size);
          const bool own_exact = ps.type != SurfaceType::Freeform && ps.type != pb.type &&
                                 gfaces[small].size() > p.tiny_region_faces && evaluateFit(ps, s.pts).max_dev <= exact;
          if (e.max_dev <= tol && !(own_exact && e.max_dev > exact) &&
              !(pb.type == SurfaceType::Plane && !planeNormalsAgree(m, gfaces[small], pb.axis, p.plane_normal_deg)) &&
              maxFacetSpan(m, gfaces[small], pb) <= p.max_facet_span_deg) {
            unite(small, big);
            changed = true;
            continue;
          }
        }
        // 2. Two curved (or freeform) pieces whose union fits one curved
        //    primitive: rows of a torus found as cones, halves of a cylinder.
        // Their shared boundary must turn less than an exporter's facets do
        // (a torus's rows are one chord angle apart); a countersink's cone
        // and its hole's cylinder, which three coaxial circles also fit as
        // a torus, meet at a crease.
        if (p.merge_coaxial_rows && rowLike(pb) && rowLike(ps) && coaxial(pb, ps) &&
            turn * 180.0 / M_PI <= p.row_turn_deg) {
          if (mergeRowChain(big, small, row_nbr)) changed = true;
          continue;
        }
        if (p.merge_refit && (curved_b || pb.type == SurfaceType::Freeform) &&
            (curved_s || ps.type == SurfaceType::Freeform) && (curved_b || curved_s) &&
            gfaces[big].size() + gfaces[small].size() <= p.merge_refit_max_faces) {
          std::vector<uint32_t> uf = gfaces[big];
          uf.insert(uf.end(), gfaces[small].begin(), gfaces[small].end());
          const Region u = typeFaces(m, uf, p, curved_b ? pb : ps);
          if (u.type == SurfaceType::Plane || u.type == SurfaceType::Freeform) continue;
          if (p.merge_refit_blends_only && u.type != SurfaceType::Torus && u.type != SurfaceType::Sphere) continue;
          unite(small, big);
          prim[big] = u.fit;
          changed = true;
        }
      }
    }
  }
  // Facet chains: a coarsely tessellated smooth surface (a B-spline
  // extrusion, a torus) exported as strips of planar quads gives chains of
  // tiny planes meeting at small turns. Paper §4.3's α_angle rule calls such
  // facets blend: chains of at least facet_chain_min plane regions of at most
  // facet_max_faces faces each, joined across boundaries turning less than
  // α_angle, become one region (refitted below, freeform if nothing fits).
  if (p.merge && p.facet_chain_min > 0) {
    auto facet = [&](int32_t r) {
      const SurfaceType t = prim[r].type;
      if (t == SurfaceType::Plane) return gfaces[r].size() <= p.facet_max_faces;
      return (t == SurfaceType::Cylinder || t == SurfaceType::Cone) && gfaces[r].size() <= p.facet_curved_max_faces;
    };
    UnionFind link(static_cast<size_t>(nreg));  // chains over region roots
    std::vector<uint8_t> linked(nreg, 0);
    for (auto& [negl, a0, c0, turn] : sharedBoundaries()) {
      (void)negl;
      const int32_t a = find(a0), c = find(c0);
      if (a == c || !facet(a) || !facet(c) || turn * 180.0 / M_PI >= p.facet_turn_deg) continue;
      link.unite(uint32_t(a), uint32_t(c));
      linked[a] = linked[c] = 1;
    }
    std::map<uint32_t, std::vector<int32_t>> chains;  // by smallest member, members ascending
    for (int32_t r = 0; r < nreg; ++r)
      if (linked[r]) chains[link.find(uint32_t(r))].push_back(r);
    for (auto& [head, members] : chains) {
      if (members.size() < p.facet_chain_min) continue;
      int32_t root = members[0];
      for (int32_t r : members)
        if (area[r] > area[root]) root = r;
      for (int32_t r : members)
        if (r != root) unite(r, root);
      prim[root] = Primitive{};  // freeform until refitted
    }
  }
  if (p.absorb_area > 0) {
    double total = 0;
    for (int32_t r = 0; r < nreg; ++r) total += typed[r].area;
    for (auto& [negl, a0, c0, turn] : sharedBoundaries()) {
      (void)negl;
      (void)turn;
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
  std::vector<int32_t> roots;
  for (int32_t r = 0; r < nreg; ++r)
    if (!faces[r].empty() && find(r) == r) roots.push_back(r);
  // Roots are refitted independently (in parallel; each writes its own region).
  tbb::parallel_for(tbb::blocked_range<size_t>(0, roots.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t i = range.begin(); i < range.end(); ++i) {
      const int32_t r = roots[i];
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
  });
  rof = std::move(rof2);
  regions = std::move(out);
}

}  // namespace cadseg
