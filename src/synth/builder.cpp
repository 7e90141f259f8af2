// Fixture builder and planar-face triangulator (issue 2 item 6: analytic
// fixtures triangulated the way CAD exporters do).
#include "builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "cadseg/error.h"
#include "fit/basis.h"

namespace cadseg::synth {

// ---------------------------------------------------------------- primitives

Primitive planePrim(const Vec3& normal, const Vec3& point) {
  Primitive p;
  p.type = SurfaceType::Plane;
  p.axis = normalized(normal);
  p.offset = dot(p.axis, point);
  p.point = point;
  return p;
}
Primitive cylinderPrim(const Vec3& point, const Vec3& axis, double r) {
  Primitive p;
  p.type = SurfaceType::Cylinder;
  p.point = point;
  p.axis = normalized(axis);
  p.radius = r;
  return p;
}
Primitive conePrim(const Vec3& apex, const Vec3& axis, double half_angle) {
  Primitive p;
  p.type = SurfaceType::Cone;
  p.point = apex;
  p.axis = normalized(axis);
  p.angle = half_angle;
  return p;
}
Primitive spherePrim(const Vec3& c, double r) {
  Primitive p;
  p.type = SurfaceType::Sphere;
  p.point = c;
  p.radius = r;
  return p;
}
Primitive torusPrim(const Vec3& c, const Vec3& axis, double R, double r) {
  Primitive p;
  p.type = SurfaceType::Torus;
  p.point = c;
  p.axis = normalized(axis);
  p.radius = R;
  p.radius2 = r;
  return p;
}

void frame(const Vec3& n0, Vec3& u, Vec3& v) {
  const Vec3 n = normalized(n0);
  // Axis-aligned normals get axis-aligned frames (exact 2D coordinates).
  const fit::PerpendicularPair b = fit::perpendicularPair(n);  // negated: u = helper x n, v = n x u
  u = -b.e1, v = -b.e2;
}

std::vector<Vec3> circle(const Vec3& c, const Vec3& u, const Vec3& v, double r, int n, double phase) {
  std::vector<Vec3> pts(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2.0 * kPi * i / n;
    pts[static_cast<size_t>(i)] = c + u * (r * std::cos(t)) + v * (r * std::sin(t));
  }
  return pts;
}

Vec3 octantPoint(const Vec3& C, double R, const int s[3], const int w[3]) {
  const Vec3 W{s[0] * static_cast<double>(w[0]) + 0.0, s[1] * static_cast<double>(w[1]) + 0.0,
               s[2] * static_cast<double>(w[2]) + 0.0};
  return C + normalized(W) * R;
}

void octantPatch(Builder& b, int face, const Vec3& C, double R, const int s[3], int m) {
  for (int u = 0; u < m; ++u)
    for (int v = 0; u + v < m; ++v) {
      const int w0 = m - u - v;
      const int A[3] = {w0, u, v}, B[3] = {w0 - 1, u + 1, v}, Cc[3] = {w0 - 1, u, v + 1};
      b.tri(face, octantPoint(C, R, s, A), octantPoint(C, R, s, B), octantPoint(C, R, s, Cc));
      if (u + v + 1 < m) {
        const int D[3] = {w0 - 2, u + 1, v + 1};
        b.tri(face, octantPoint(C, R, s, B), octantPoint(C, R, s, D), octantPoint(C, R, s, Cc));
      }
    }
}

// ---------------------------------------------------------------- triangulator

namespace {

double cross2(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
bool same(const P2& a, const P2& b) { return a.x == b.x && a.y == b.y; }
double signedArea(const std::vector<P2>& pts, const std::vector<int>& idx) {
  double s = 0;
  for (size_t i = 0; i < idx.size(); ++i) {
    const P2& a = pts[idx[i]];
    const P2& b = pts[idx[(i + 1) % idx.size()]];
    s += a.x * b.y - a.y * b.x;
  }
  return 0.5 * s;
}

struct Tri2 {
  const std::vector<P2>& pts;
  double eps;  // length scale^2 * 1e-12: tolerance of orientation tests

  bool convex(const P2& a, const P2& b, const P2& c) const {
    const double len = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(c.x - b.x, c.y - b.y);
    return cross2(a, b, c) > 1e-12 * len;
  }
  bool inTriangle(const P2& p, const P2& a, const P2& b, const P2& c) const {
    return cross2(a, b, p) >= -eps && cross2(b, c, p) >= -eps && cross2(c, a, p) >= -eps;
  }
};

// Is direction m - v inside the polygon's interior angle at v (prev a, next b)?
bool inSector(const P2& a, const P2& v, const P2& b, const P2& m) {
  const P2 d{m.x - v.x, m.y - v.y}, da{a.x - v.x, a.y - v.y}, db{b.x - v.x, b.y - v.y};
  auto cr = [](const P2& p, const P2& q) { return p.x * q.y - p.y * q.x; };
  const bool is_convex = cross2(a, v, b) > 0;
  if (is_convex) return cr(db, d) > 0 && cr(d, da) > 0;
  return !(cr(da, d) >= 0 && cr(d, db) >= 0);
}

// Eberly's hole bridge: position in seq of a vertex visible from pts[m].
size_t findBridge(const std::vector<P2>& pts, const std::vector<int>& seq, int m, const Tri2& t) {
  const P2 M = pts[m];
  const size_t n = seq.size();
  double best_x = std::numeric_limits<double>::infinity();
  size_t best_edge = n;
  for (size_t i = 0; i < n; ++i) {
    const P2& p = pts[seq[i]];
    const P2& q = pts[seq[(i + 1) % n]];
    if (!(p.y < q.y) || M.y < p.y || M.y > q.y) continue;  // upward edges only
    const double x = p.x + (M.y - p.y) * (q.x - p.x) / (q.y - p.y);
    if (x < M.x) continue;
    if (x < best_x) {
      best_x = x;
      best_edge = i;
    }
  }
  if (best_edge == n) throw Error("fixture triangulation: a hole is not inside its face (internal error)");
  const size_t i0 = best_edge, i1 = (best_edge + 1) % n;
  const P2 I{best_x, M.y};
  size_t cand = pts[seq[i0]].x > pts[seq[i1]].x ? i0 : i1;
  if (same(pts[seq[i0]], I)) cand = i0;
  if (same(pts[seq[i1]], I)) cand = i1;
  const P2 P = pts[seq[cand]];
  if (!same(P, I)) {
    // A reflex vertex inside triangle (M, I, P) blocks P: take the one of
    // smallest angle to the ray instead.
    double best_cos = -2, best_d = 0;
    size_t best = n;
    for (size_t k = 0; k < n; ++k) {
      const P2& v = pts[seq[k]];
      if (same(v, P)) continue;
      const P2& a = pts[seq[(k + n - 1) % n]];
      const P2& b = pts[seq[(k + 1) % n]];
      if (t.convex(a, v, b)) continue;
      const bool inside = (P.y > M.y) ? t.inTriangle(v, M, I, P) : t.inTriangle(v, M, P, I);
      if (!inside) continue;
      const double dx = v.x - M.x, dy = v.y - M.y, d = std::hypot(dx, dy);
      if (d == 0) continue;
      const double c = dx / d;
      if (c > best_cos + 1e-15 || (std::fabs(c - best_cos) <= 1e-15 && d < best_d)) {
        best_cos = c;
        best_d = d;
        best = k;
      }
    }
    if (best != n) cand = best;
  }
  // A vertex that appears several times (an earlier bridge): take the copy
  // whose interior angle contains the direction towards M.
  const P2 C = pts[seq[cand]];
  for (size_t k = 0; k < n; ++k) {
    if (!same(pts[seq[k]], C)) continue;
    if (inSector(pts[seq[(k + n - 1) % n]], C, pts[seq[(k + 1) % n]], M)) return k;
  }
  return cand;
}

}  // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<P2>& outer,
                                                   const std::vector<std::vector<P2>>& holes) {
  std::vector<P2> pts(outer);
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (const P2& p : outer) {
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  }
  const double scale = std::max(maxx - minx, maxy - miny);
  const Tri2 t{pts, 1e-13 * scale * scale};
  std::vector<int> seq(outer.size());
  std::iota(seq.begin(), seq.end(), 0);
  if (signedArea(pts, seq) < 0) std::reverse(seq.begin(), seq.end());

  std::vector<std::vector<int>> hidx;
  for (const auto& h : holes) {
    std::vector<int> idx(h.size());
    for (size_t i = 0; i < h.size(); ++i) {
      idx[i] = static_cast<int>(pts.size());
      pts.push_back(h[i]);
    }
    if (signedArea(pts, idx) > 0) std::reverse(idx.begin(), idx.end());
    hidx.push_back(std::move(idx));
  }
  // Rightmost vertex of each hole; bridge holes right to left.
  std::vector<std::pair<size_t, size_t>> order;  // (hole, position of its rightmost vertex)
  for (size_t h = 0; h < hidx.size(); ++h) {
    size_t best = 0;
    for (size_t i = 1; i < hidx[h].size(); ++i) {
      const P2& p = pts[hidx[h][i]];
      const P2& b = pts[hidx[h][best]];
      if (p.x > b.x || (p.x == b.x && p.y < b.y)) best = i;
    }
    order.push_back({h, best});
  }
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return pts[hidx[a.first][a.second]].x > pts[hidx[b.first][b.second]].x;
  });
  for (const auto& [h, mi] : order) {
    const std::vector<int>& hole = hidx[h];
    const int m = hole[mi];
    const size_t k = findBridge(pts, seq, m, t);
    std::vector<int> merged;
    merged.reserve(seq.size() + hole.size() + 2);
    merged.insert(merged.end(), seq.begin(), seq.begin() + static_cast<long>(k) + 1);
    for (size_t i = 0; i <= hole.size(); ++i) merged.push_back(hole[(mi + i) % hole.size()]);
    merged.push_back(seq[k]);
    merged.insert(merged.end(), seq.begin() + static_cast<long>(k) + 1, seq.end());
    seq.swap(merged);
  }

  // Ear clipping over a doubly linked list of sequence positions.
  const size_t n = seq.size();
  std::vector<size_t> prev(n), next(n);
  for (size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<std::array<int, 3>> out;
  out.reserve(n);
  // Shape of a triangle: 4 sqrt(3) area / sum of squared edges (1 for an
  // equilateral one, about sqrt(3) x the smallest angle for slender ones).
  auto quality = [&](const P2& a, const P2& b, const P2& c) {
    const double e2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (c.x - b.x) * (c.x - b.x) +
                      (c.y - b.y) * (c.y - b.y) + (a.x - c.x) * (a.x - c.x) + (a.y - c.y) * (a.y - c.y);
    return 2 * std::sqrt(3.0) * cross2(a, b, c) / e2;
  };
  // Fans of slender triangles are what CAD exporters write, but an ear
  // whose smallest angle is below ~0.3 degrees is clipped only when a full
  // pass finds nothing better.
  constexpr double kGoodEar = 0.01;
  size_t remaining = n, cur = 0, stall = 0, best = n;
  double best_q = -1;
  auto P = [&](size_t i) -> const P2& { return pts[seq[i]]; };
  auto isEar = [&](size_t i) {
    const size_t a = prev[i], c = next[i];
    if (!t.convex(P(a), P(i), P(c))) return false;
    for (size_t k = next[c]; k != a; k = next[k]) {
      const P2& p = P(k);
      if (same(p, P(a)) || same(p, P(i)) || same(p, P(c))) continue;
      if (t.inTriangle(p, P(a), P(i), P(c))) return false;
    }
    return true;
  };
  while (remaining > 3) {
    size_t clip = n;
    if (isEar(cur)) {
      const double q = quality(P(prev[cur]), P(cur), P(next[cur]));
      if (q >= kGoodEar) {
        clip = cur;
      } else if (q > best_q) {
        best_q = q;
        best = cur;
      }
    }
    if (clip == n && ++stall > remaining) {
      if (best == n)
        throw Error("fixture triangulation: no ear found (the face polygon is not simple; internal error)");
      clip = best;
    }
    if (clip == n) {
      cur = next[cur];
      continue;
    }
    const size_t a = prev[clip], c = next[clip];
    out.push_back({seq[a], seq[clip], seq[c]});
    next[a] = c;
    prev[c] = a;
    --remaining;
    cur = c;
    stall = 0;
    best = n;
    best_q = -1;
  }
  const size_t a = prev[cur], c = next[cur];
  if (!t.convex(P(a), P(cur), P(c)))
    throw Error("fixture triangulation: degenerate last triangle (internal error)");
  out.push_back({seq[a], seq[cur], seq[c]});

  // Lawson flips towards the constrained Delaunay triangulation of the
  // boundary vertices (what OCCT's mesher writes on planar faces): same
  // vertices, better shaped triangles. Polygon edges are never flipped.
  auto key = [](int u, int v) {
    return (static_cast<uint64_t>(std::min(u, v)) << 32) | static_cast<uint32_t>(std::max(u, v));
  };
  std::unordered_map<uint64_t, std::array<int, 2>> edge_tris;
  edge_tris.reserve(out.size() * 2);
  for (size_t ti = 0; ti < out.size(); ++ti)
    for (int k = 0; k < 3; ++k) {
      auto [it, ins] = edge_tris.try_emplace(key(out[ti][k], out[ti][(k + 1) % 3]), std::array<int, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = static_cast<int>(ti);
    }
  std::unordered_set<uint64_t> fixed;
  for (size_t i = 0; i < seq.size(); ++i) fixed.insert(key(seq[i], seq[(i + 1) % seq.size()]));
  std::vector<uint64_t> stack;
  for (const auto& [k, tr] : edge_tris)
    if (tr[1] >= 0 && !fixed.count(k)) stack.push_back(k);
  std::sort(stack.begin(), stack.end());  // deterministic order
  const double eps4 = 1e-12 * scale * scale * scale * scale;
  auto incircle = [&](const P2& pa, const P2& pb, const P2& pc, const P2& d) {
    const double ax = pa.x - d.x, ay = pa.y - d.y, bx = pb.x - d.x, by = pb.y - d.y, cx = pc.x - d.x,
                 cy = pc.y - d.y;
    return (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
           (cx * cx + cy * cy) * (ax * by - bx * ay);
  };
  auto apexOf = [](const std::array<int, 3>& tr, int u, int v) {
    for (int k = 0; k < 3; ++k)
      if (tr[k] != u && tr[k] != v) return tr[k];
    return -1;
  };
  auto replaceTri = [&](int u, int v, int from, int to) {
    auto& e = edge_tris[key(u, v)];
    (e[0] == from ? e[0] : e[1]) = to;
  };
  size_t flips = 0;
  const size_t max_flips = 50 * out.size() + 100;  // Lawson terminates; this is a guard
  while (!stack.empty() && flips < max_flips) {
    const uint64_t k = stack.back();
    stack.pop_back();
    const auto tr = edge_tris[k];
    if (tr[1] < 0) continue;
    const int u = static_cast<int>(k >> 32), v = static_cast<int>(k & 0xFFFFFFFFu);
    const int t1 = tr[0], t2 = tr[1];
    const int w1 = apexOf(out[t1], u, v), w2 = apexOf(out[t2], u, v);
    // Orient so that (ea, eb, w1) is CCW.
    int ea = u, eb = v;
    {
      const auto& T = out[t1];
      for (int q = 0; q < 3; ++q)
        if (T[q] == v && T[(q + 1) % 3] == u) std::swap(ea, eb);
    }
    if (incircle(pts[ea], pts[eb], pts[w1], pts[w2]) <= eps4) continue;
    // Both new triangles must stay CCW (strictly convex quad).
    if (!(cross2(pts[ea], pts[w2], pts[w1]) > 0 && cross2(pts[w2], pts[eb], pts[w1]) > 0)) continue;
    out[t1] = {ea, w2, w1};
    out[t2] = {w2, eb, w1};
    edge_tris.erase(k);
    edge_tris[key(w1, w2)] = {t1, t2};
    replaceTri(eb, w1, t1, t2);  // edge eb-w1 moved from t1 to t2
    replaceTri(ea, w2, t2, t1);  // edge ea-w2 moved from t2 to t1
    for (uint64_t e : {key(ea, w2), key(w2, eb), key(eb, w1), key(w1, ea)})
      if (!fixed.count(e)) stack.push_back(e);
    ++flips;
  }
  return out;
}

// ---------------------------------------------------------------- builder

int Builder::surface(const Primitive& prim, double area) {
  surf_.push_back(prim);
  surf_area_.push_back(area);
  return static_cast<int>(surf_.size()) - 1;
}

int Builder::face(int surf, int sign) {
  face_surf_.push_back(surf);
  face_sign_.push_back(sign);
  return static_cast<int>(face_surf_.size()) - 1;
}

uint32_t Builder::vertex(const Vec3& p0) {
  const Vec3 p{p0.x + 0.0, p0.y + 0.0, p0.z + 0.0};  // -0 -> +0
  Key k;
  std::memcpy(&k.a, &p.x, 8);
  std::memcpy(&k.b, &p.y, 8);
  std::memcpy(&k.c, &p.z, 8);
  auto [it, inserted] = index_.try_emplace(k, static_cast<uint32_t>(pos_.size()));
  if (inserted) pos_.push_back(p);
  return it->second;
}

Vec3 Builder::outwardAt(int f, const Vec3& p) const {
  const Primitive& s = surf_[face_surf_[f]];
  Vec3 n;
  switch (s.type) {
    case SurfaceType::Plane: n = s.axis; break;
    case SurfaceType::Cylinder: {
      const Vec3 q = p - s.point;
      n = q - s.axis * dot(q, s.axis);
      break;
    }
    case SurfaceType::Cone: {
      const Vec3 q = p - s.point;
      const Vec3 w = normalized(q - s.axis * dot(q, s.axis));
      n = w * std::cos(s.angle) - s.axis * std::sin(s.angle);
      break;
    }
    case SurfaceType::Sphere: n = p - s.point; break;
    case SurfaceType::Torus: {
      const Vec3 q = p - s.point;
      const Vec3 radial = normalized(q - s.axis * dot(q, s.axis));
      n = p - (s.point + radial * s.radius);
      break;
    }
    case SurfaceType::Freeform: break;
  }
  return n * static_cast<double>(face_sign_[f]);
}

void Builder::tri(int f, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const Vec3 o = outwardAt(f, (a + b + c) / 3.0);
  const uint32_t ia = vertex(a), ib = vertex(b), ic = vertex(c);
  if (dot(n, o) >= 0)
    tris_.push_back({ia, ib, ic});
  else
    tris_.push_back({ia, ic, ib});
  tri_face_.push_back(f);
}

void Builder::strip(int f, const std::vector<Vec3>& a, const std::vector<Vec3>& b, bool closed) {
  if (a.size() != b.size() || a.size() < 2) throw Error("fixture strip: rows of different length (internal error)");
  const size_t n = a.size(), segs = closed ? n : n - 1;
  for (size_t i = 0; i < segs; ++i) {
    const size_t j = (i + 1) % n;
    tri(f, a[i], a[j], b[j]);
    tri(f, a[i], b[j], b[i]);
  }
}

void Builder::planar(int f, const std::vector<Vec3>& outer, const std::vector<std::vector<Vec3>>& holes) {
  const Primitive& s = surf_[face_surf_[f]];
  Vec3 u, v;
  frame(s.axis, u, v);
  std::vector<Vec3> all(outer);
  auto to2 = [&](const std::vector<Vec3>& loop) {
    std::vector<P2> r(loop.size());
    for (size_t i = 0; i < loop.size(); ++i) r[i] = {dot(loop[i], u), dot(loop[i], v)};
    return r;
  };
  std::vector<std::vector<P2>> h2;
  for (const auto& h : holes) {
    h2.push_back(to2(h));
    all.insert(all.end(), h.begin(), h.end());
  }
  for (const auto& t : triangulatePolygon(to2(outer), h2)) tri(f, all[t[0]], all[t[1]], all[t[2]]);
}

Fixture Builder::finish(std::string name) {
  // Triangles face by face (stable), segments numbered by first triangle.
  std::vector<size_t> order(tris_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return tri_face_[a] < tri_face_[b]; });
  Fixture fx;
  fx.name = std::move(name);
  fx.mesh.positions = pos_;
  std::vector<int> face_id(face_surf_.size(), -1), seg_id(surf_.size(), -1);
  int nf = 0;
  for (size_t k : order) {
    const int f = tri_face_[k];
    if (face_id[f] < 0) face_id[f] = nf++;
    const int s = face_surf_[f];
    if (seg_id[s] < 0) {
      seg_id[s] = static_cast<int>(fx.segment_prim.size());
      fx.segment_prim.push_back(surf_[s]);
      fx.segment_area.push_back(surf_area_[s]);
    }
    fx.mesh.triangles.push_back(tris_[k]);
    fx.segment.push_back(seg_id[s]);
    fx.type.push_back(surf_[s].type);
    fx.brep_face.push_back(static_cast<uint32_t>(face_id[f]));
  }
  return fx;
}

}  // namespace cadseg::synth
