// Beyond the paper: analytic fixtures with exact ground truth (issue 2 item 6; the fixtures
// the §4 sparse and §5 dense acceptance tests name). Planar faces use their
// boundary vertices only, cylinders/cones are strips between boundary
// circles, blends are small regular triangles -- as OCCT / SolidWorks export.
// This file: the shared helpers and the solids; plates in fixtures_plates.cpp,
// the filleted block and transformed() in fixtures_blocks.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "cadseg/error.h"
#include "cadseg/synth.h"
#include "fixture_util.h"

namespace cadseg {

namespace synth {

void require(bool ok, const std::string& msg) {
  if (!ok) throw Error("fixture: " + msg);
}

std::vector<Vec3> arc(const std::vector<Vec3>& ring, size_t i0, size_t i1) {
  std::vector<Vec3> r;
  for (size_t i = i0; i <= i1; ++i) r.push_back(ring[i % ring.size()]);
  return r;
}

void wall(Builder& b, int surf, int sign, const std::vector<std::vector<Vec3>>& rings, bool split) {
  const size_t n = rings[0].size();
  if (!split || n < 4) {
    const int f = b.face(surf, sign);
    for (size_t k = 0; k + 1 < rings.size(); ++k) b.strip(f, rings[k], rings[k + 1], true);
    return;
  }
  const size_t h = n / 2;
  for (int half = 0; half < 2; ++half) {
    const int f = b.face(surf, sign);
    const size_t i0 = half == 0 ? 0 : h, i1 = half == 0 ? h : n;
    for (size_t k = 0; k + 1 < rings.size(); ++k) b.strip(f, arc(rings[k], i0, i1), arc(rings[k + 1], i0, i1), false);
  }
}

int planeFace(Builder& b, const Vec3& normal, const Vec3& point, double area, const std::vector<Vec3>& outer,
              const std::vector<std::vector<Vec3>>& holes) {
  const int s = b.surface(planePrim(normal, point), area);
  const int f = b.face(s, +1);
  b.planar(f, outer, holes);
  return f;
}

double polygonArea(double r, int n) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }

double lerpAt(double a, double b, int i, int n) {
  if (i == 0) return a;
  if (i == n) return b;
  return a + (b - a) * i / n;
}

}  // namespace synth

using namespace synth;

int facetsForChordTolerance(double r, double tol, int min_n) {
  require(r > 0 && tol > 0, "facetsForChordTolerance needs a positive radius and tolerance");
  if (tol >= r) return min_n;
  const int n = static_cast<int>(std::ceil(kPi / std::acos(1.0 - tol / r)));
  return std::max(n, min_n);
}

// ------------------------------------------------------------------ solids

Fixture box(double sx, double sy, double sz) {
  require(sx > 0 && sy > 0 && sz > 0, "box sides must be positive");
  Builder b;
  const Vec3 p[8] = {{0, 0, 0}, {sx, 0, 0}, {sx, sy, 0}, {0, sy, 0}, {0, 0, sz}, {sx, 0, sz}, {sx, sy, sz}, {0, sy, sz}};
  planeFace(b, -kZ, p[0], sx * sy, {p[0], p[3], p[2], p[1]});
  planeFace(b, kZ, p[4], sx * sy, {p[4], p[5], p[6], p[7]});
  planeFace(b, -kY, p[0], sx * sz, {p[0], p[1], p[5], p[4]});
  planeFace(b, kY, p[3], sx * sz, {p[3], p[7], p[6], p[2]});
  planeFace(b, -kX, p[0], sy * sz, {p[0], p[4], p[7], p[3]});
  planeFace(b, kX, p[1], sy * sz, {p[1], p[2], p[6], p[5]});
  return b.finish("box");
}

Fixture prism(int n, double r, double h) {
  require(n >= 3 && r > 0 && h > 0, "prism needs n >= 3 facets and positive size");
  Builder b;
  const auto bot = circle({0, 0, 0}, kX, kY, r, n);
  const auto top = circle({0, 0, h}, kX, kY, r, n);
  const double side = 2 * r * std::sin(kPi / n);
  planeFace(b, -kZ, bot[0], polygonArea(r, n), bot);
  for (int i = 0; i < n; ++i) {
    const size_t a = static_cast<size_t>(i), c = static_cast<size_t>((i + 1) % n);
    const Vec3 normal = normalized(cross(bot[c] - bot[a], kZ));
    planeFace(b, normal, bot[a], side * h, {bot[a], bot[c], top[c], top[a]});
  }
  planeFace(b, kZ, top[0], polygonArea(r, n), top);
  return b.finish("prism" + std::to_string(n));
}

Fixture cylinder(double r, double h, int n, int rows, bool concave) {
  require(n >= 3 && rows >= 1 && r > 0 && h > 0, "cylinder needs n >= 3 facets, rows >= 1, positive size");
  Builder b;
  const int sign = concave ? -1 : 1;
  std::vector<std::vector<Vec3>> rings;
  for (int k = 0; k <= rows; ++k) rings.push_back(circle({0, 0, lerpAt(0, h, k, rows)}, kX, kY, r, n));
  const int bs = b.surface(planePrim(-kZ, {0, 0, 0}), kPi * r * r);
  b.planar(b.face(bs, sign), rings.front());
  const int cs = b.surface(cylinderPrim({0, 0, 0}, kZ, r), 2 * kPi * r * h);
  wall(b, cs, sign, rings);
  const int ts = b.surface(planePrim(kZ, {0, 0, h}), kPi * r * r);
  b.planar(b.face(ts, sign), rings.back());
  return b.finish(std::string(concave ? "cylinder_concave" : "cylinder") + std::to_string(n));
}

Fixture coneFrustum(double r0, double r1, double h, int n) {
  require(n >= 3 && r0 > 0 && r1 > 0 && h > 0 && r0 != r1, "cone frustum needs n >= 3, radii > 0 and r0 != r1");
  Builder b;
  const auto bot = circle({0, 0, 0}, kX, kY, r0, n);
  const auto top = circle({0, 0, h}, kX, kY, r1, n);
  const double half = std::atan(std::fabs(r0 - r1) / h);
  // Apex where the radius reaches zero; the axis points from it into the face.
  const double za = r0 > r1 ? h * r0 / (r0 - r1) : -h * r0 / (r1 - r0);
  const Vec3 axis = r0 > r1 ? -kZ : kZ;
  planeFace(b, -kZ, bot[0], kPi * r0 * r0, bot);
  const double slant = std::hypot(h, r0 - r1);
  const int s = b.surface(conePrim({0, 0, za}, axis, half), kPi * (r0 + r1) * slant);
  b.strip(b.face(s, +1), bot, top, true);
  planeFace(b, kZ, top[0], kPi * r1 * r1, top);
  return b.finish("cone");
}

Fixture steppedShaft(double r1, double l1, double r2, double l2, int n) {
  require(n >= 3 && r1 > r2 && r2 > 0 && l1 > 0 && l2 > 0, "stepped shaft needs r1 > r2 > 0, positive lengths");
  Builder b;
  const auto a0 = circle({0, 0, 0}, kX, kY, r1, n);
  const auto a1 = circle({0, 0, l1}, kX, kY, r1, n);
  const auto b0 = circle({0, 0, l1}, kX, kY, r2, n);
  const auto b1 = circle({0, 0, l1 + l2}, kX, kY, r2, n);
  planeFace(b, -kZ, a0[0], kPi * r1 * r1, a0);
  wall(b, b.surface(cylinderPrim({0, 0, 0}, kZ, r1), 2 * kPi * r1 * l1), +1, {a0, a1});
  const int step = b.surface(planePrim(kZ, {0, 0, l1}), kPi * (r1 * r1 - r2 * r2));
  b.strip(b.face(step, +1), a1, b0, true);
  wall(b, b.surface(cylinderPrim({0, 0, l1}, kZ, r2), 2 * kPi * r2 * l2), +1, {b0, b1});
  planeFace(b, kZ, b1[0], kPi * r2 * r2, b1);
  return b.finish("stepped_shaft");
}

Fixture sphere(double R, double edge, bool concave) {
  require(R > 0 && edge >= 0, "sphere needs R > 0");
  if (edge == 0) edge = 0.1 * R;
  const int nu = std::max(1, static_cast<int>(std::ceil(1.0515 * R / edge)));
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> ico;
  for (double s1 : {-1.0, 1.0})
    for (double s2 : {-1.0, 1.0}) {
      ico.push_back({0, s1, s2 * phi});
      ico.push_back({s1, s2 * phi, 0});
      ico.push_back({s2 * phi, 0, s1});
    }
  Builder b;
  const int s = b.surface(spherePrim({0, 0, 0}, R), 4 * kPi * R * R);
  const int f = b.face(s, concave ? -1 : 1);
  // Integer barycentric weights: an edge shared by two faces gives
  // bit-identical points from both.
  auto pt = [&](const Vec3& A, int wa, const Vec3& B, int wb, const Vec3& C, int wc) {
    return normalized(A * wa + B * wb + C * wc) * R;
  };
  for (size_t i = 0; i < 12; ++i)
    for (size_t j = i + 1; j < 12; ++j)
      for (size_t k = j + 1; k < 12; ++k) {
        auto adj = [&](size_t p, size_t q) { return std::fabs(norm(ico[p] - ico[q]) - 2.0) < 1e-9; };
        if (!adj(i, j) || !adj(j, k) || !adj(i, k)) continue;
        const Vec3 &A = ico[i], &B = ico[j], &C = ico[k];
        for (int u = 0; u < nu; ++u)
          for (int v = 0; u + v < nu; ++v) {
            const int w = nu - u - v;
            b.tri(f, pt(A, w, B, u, C, v), pt(A, w - 1, B, u + 1, C, v), pt(A, w - 1, B, u, C, v + 1));
            if (u + v + 1 < nu)
              b.tri(f, pt(A, w - 1, B, u + 1, C, v), pt(A, w - 2, B, u + 1, C, v + 1), pt(A, w - 1, B, u, C, v + 1));
          }
      }
  return b.finish(concave ? "sphere_concave" : "sphere");
}

Fixture torus(double R, double r, double edge, bool concave) {
  require(R > r && r > 0 && edge >= 0, "torus needs R > r > 0");
  if (edge == 0) edge = 0.1 * r;
  const int nmin = std::max(3, static_cast<int>(std::ceil(2 * kPi * r / edge)));
  const int nmaj = std::max(3, static_cast<int>(std::ceil(2 * kPi * R / edge)));
  std::vector<std::vector<Vec3>> g(static_cast<size_t>(nmaj), std::vector<Vec3>(static_cast<size_t>(nmin)));
  for (int i = 0; i < nmaj; ++i) {
    const double t = 2 * kPi * i / nmaj, ct = std::cos(t), st = std::sin(t);
    for (int j = 0; j < nmin; ++j) {
      const double p = 2 * kPi * j / nmin;
      const double rho = R + r * std::cos(p);
      g[static_cast<size_t>(i)][static_cast<size_t>(j)] = {rho * ct, rho * st, r * std::sin(p)};
    }
  }
  Builder b;
  const int s = b.surface(torusPrim({0, 0, 0}, kZ, R, r), 4 * kPi * kPi * R * r);
  const int f = b.face(s, concave ? -1 : 1);
  for (size_t i = 0; i < g.size(); ++i) b.strip(f, g[i], g[(i + 1) % g.size()], true);
  return b.finish(concave ? "torus_concave" : "torus");
}

Fixture capsule(double R, double L, int m) {
  require(R > 0 && L > 0 && m >= 1, "capsule needs R > 0, L > 0, m >= 1");
  const Vec3 cb{0, 0, 0}, ct{0, 0, L};
  // Equator rings from the octant parametrization (4 m points, CCW).
  const int qs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  auto ring = [&](const Vec3& C, int sz) {
    std::vector<Vec3> r;
    for (int q = 0; q < 4; ++q)
      for (int k = 0; k < m; ++k) {
        const int s[3] = {qs[q][0], qs[q][1], sz};
        // Quadrants 0 and 2 run x -> y, quadrants 1 and 3 y -> x.
        const int w[3] = {q % 2 == 0 ? m - k : k, q % 2 == 0 ? k : m - k, 0};
        r.push_back(octantPoint(C, R, s, w));
      }
    return r;
  };
  Builder b;
  const int sb = b.surface(spherePrim(cb, R), 2 * kPi * R * R);
  const int fb = b.face(sb, +1);
  for (const auto& q : qs) {
    const int s[3] = {q[0], q[1], -1};
    octantPatch(b, fb, cb, R, s, m);
  }
  wall(b, b.surface(cylinderPrim(cb, kZ, R), 2 * kPi * R * L), +1, {ring(cb, -1), ring(ct, 1)});
  const int st = b.surface(spherePrim(ct, R), 2 * kPi * R * R);
  const int ft = b.face(st, +1);
  for (const auto& q : qs) {
    const int s[3] = {q[0], q[1], 1};
    octantPatch(b, ft, ct, R, s, m);
  }
  return b.finish("capsule");
}

}  // namespace cadseg
