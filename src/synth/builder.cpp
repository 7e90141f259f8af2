// Beyond the paper: fixture builder (issue 2 item 6: analytic fixtures triangulated the way
// CAD exporters do); the planar-face triangulator is in triangulate.cpp.
#include "builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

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
