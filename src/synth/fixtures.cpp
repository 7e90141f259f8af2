// Analytic fixtures with exact ground truth (issue 2 item 6; the fixtures
// the §4 sparse and §5 dense acceptance tests name). Planar faces use their
// boundary vertices only, cylinders/cones are strips between boundary
// circles, blends are small regular triangles -- as OCCT / SolidWorks export.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "builder.h"
#include "cadseg/error.h"
#include "cadseg/synth.h"

namespace cadseg {

using namespace synth;

namespace {

const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

void require(bool ok, const std::string& msg) {
  if (!ok) throw Error("fixture: " + msg);
}

// Points i0, i0+1, ..., i1 of a closed ring (indices modulo its size).
std::vector<Vec3> arc(const std::vector<Vec3>& ring, size_t i0, size_t i1) {
  std::vector<Vec3> r;
  for (size_t i = i0; i <= i1; ++i) r.push_back(ring[i % ring.size()]);
  return r;
}

// A wall between consecutive rings (bottom to top) as two half B-rep faces
// of one surface (CAD systems split full cylinders in two), or one face.
void wall(Builder& b, int surf, int sign, const std::vector<std::vector<Vec3>>& rings, bool split = true) {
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
              const std::vector<std::vector<Vec3>>& holes = {}) {
  const int s = b.surface(planePrim(normal, point), area);
  const int f = b.face(s, +1);
  b.planar(f, outer, holes);
  return f;
}

double polygonArea(double r, int n) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }

// Exact fractions of a length without drift at the ends.
double lerpAt(double a, double b, int i, int n) {
  if (i == 0) return a;
  if (i == n) return b;
  return a + (b - a) * i / n;
}

}  // namespace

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

// ------------------------------------------------------------------ plates

PlateParams scalePlateParams() {
  PlateParams p;
  p.holes_x = 40;
  p.holes_y = 25;
  p.size_x = 320;
  p.size_y = 200;
  p.thickness = 6;
  p.hole_radius = 2.5;
  p.hole_facets = 24;
  p.countersinks = 200;
  p.countersink_radius = 3.5;
  return p;
}

PlateParams largePlateParams() {
  PlateParams p = scalePlateParams();
  p.holes_x = 80;
  p.holes_y = 50;
  p.size_x = 640;
  p.size_y = 400;
  p.hole_facets = 64;
  return p;
}

Fixture plateWithHoles(const PlateParams& p) {
  const int nx = p.holes_x, ny = p.holes_y, n = p.hole_facets;
  const double X = p.size_x, Y = p.size_y, T = p.thickness, r = p.hole_radius;
  require(nx >= 1 && ny >= 1 && n >= 3, "plate needs at least one hole cell and 3 facets per hole");
  require(X > 0 && Y > 0 && T > 0 && r > 0, "plate sizes and hole radius must be positive");
  const int ncells = nx * ny;
  require(p.countersinks >= 0 && p.counterbores >= 0 && p.bosses >= 0 &&
              p.countersinks + p.counterbores + p.bosses <= ncells,
          "more countersinks + counterbores + bosses than hole cells");
  const double cw = X / nx, ch = Y / ny, half_cell = 0.5 * std::min(cw, ch);
  const double cs_half = 0.5 * p.countersink_angle_deg * kPi / 180;
  const double cs_depth = p.countersinks > 0 ? (p.countersink_radius - r) / std::tan(cs_half) : 0;
  if (p.countersinks > 0)
    require(p.countersink_radius > r && p.countersink_radius < half_cell && cs_depth < T && cs_half > 0 &&
                cs_half < kPi / 2,
            "countersink must be wider than the hole, fit its cell and be shallower than the plate");
  if (p.counterbores > 0)
    require(p.counterbore_radius > r && p.counterbore_radius < half_cell && p.counterbore_depth > 0 &&
                p.counterbore_depth < T,
            "counterbore must be wider than the hole, fit its cell and be shallower than the plate");
  if (p.bosses > 0)
    require(p.boss_radius > 0 && p.boss_radius < half_cell && p.boss_height > 0, "boss must fit its cell");
  require(r < half_cell, "holes must fit their cells (hole_radius < half the cell size)");

  std::vector<double> xs(static_cast<size_t>(nx) + 1), ys(static_cast<size_t>(ny) + 1);
  for (int i = 0; i <= nx; ++i) xs[static_cast<size_t>(i)] = lerpAt(0, X, i, nx);
  for (int j = 0; j <= ny; ++j) ys[static_cast<size_t>(j)] = lerpAt(0, Y, j, ny);

  Builder b;
  const int top_s = b.surface(planePrim(kZ, {0, 0, T}), X * Y);
  const int top_f = b.face(top_s);
  const int bot_s = b.surface(planePrim(-kZ, {0, 0, 0}), X * Y);
  const int bot_f = b.face(bot_s);
  // Sides carry every cell corner on their edges (conforming with the cells).
  {
    std::vector<Vec3> front, back, left, right;
    for (double x : xs) front.push_back({x, 0, 0});
    for (auto it = xs.rbegin(); it != xs.rend(); ++it) front.push_back({*it, 0, T});
    for (double x : xs) back.push_back({x, Y, 0});
    for (auto it = xs.rbegin(); it != xs.rend(); ++it) back.push_back({*it, Y, T});
    for (double y : ys) left.push_back({0, y, 0});
    for (auto it = ys.rbegin(); it != ys.rend(); ++it) left.push_back({0, *it, T});
    for (double y : ys) right.push_back({X, y, 0});
    for (auto it = ys.rbegin(); it != ys.rend(); ++it) right.push_back({X, *it, T});
    planeFace(b, -kY, {0, 0, 0}, X * T, front);
    planeFace(b, kY, {0, Y, 0}, X * T, back);
    planeFace(b, -kX, {0, 0, 0}, Y * T, left);
    planeFace(b, kX, {X, 0, 0}, Y * T, right);
  }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = j * nx + i;
      const size_t ii = static_cast<size_t>(i), jj = static_cast<size_t>(j);
      const double cx = 0.5 * (xs[ii] + xs[ii + 1]), cy = 0.5 * (ys[jj] + ys[jj + 1]);
      auto ringAt = [&](double z, double rad) { return circle({cx, cy, z}, kX, kY, rad, n); };
      const std::vector<Vec3> top_cell = {{xs[ii], ys[jj], T}, {xs[ii + 1], ys[jj], T}, {xs[ii + 1], ys[jj + 1], T},
                                          {xs[ii], ys[jj + 1], T}};
      const std::vector<Vec3> bot_cell = {{xs[ii], ys[jj], 0}, {xs[ii + 1], ys[jj], 0}, {xs[ii + 1], ys[jj + 1], 0},
                                          {xs[ii], ys[jj + 1], 0}};
      const Vec3 axis_pt{cx, cy, 0};
      if (k < p.countersinks) {
        const double R = p.countersink_radius, zm = T - cs_depth;
        const auto t = ringAt(T, R), m = ringAt(zm, r), bt = ringAt(0, r);
        b.planar(top_f, top_cell, {t});
        b.addArea(top_s, -kPi * R * R);
        const Vec3 apex{cx, cy, T - R / std::tan(cs_half)};
        const int cone = b.surface(conePrim(apex, kZ, cs_half), kPi * (R + r) * std::hypot(cs_depth, R - r));
        b.strip(b.face(cone, -1), m, t, true);
        wall(b, b.surface(cylinderPrim(axis_pt, kZ, r), 2 * kPi * r * zm), -1, {bt, m});
        b.planar(bot_f, bot_cell, {bt});
        b.addArea(bot_s, -kPi * r * r);
      } else if (k < p.countersinks + p.counterbores) {
        const double R = p.counterbore_radius, zm = T - p.counterbore_depth;
        const auto t = ringAt(T, R), m1 = ringAt(zm, R), m2 = ringAt(zm, r), bt = ringAt(0, r);
        b.planar(top_f, top_cell, {t});
        b.addArea(top_s, -kPi * R * R);
        wall(b, b.surface(cylinderPrim(axis_pt, kZ, R), 2 * kPi * R * p.counterbore_depth), -1, {m1, t});
        const int floor_s = b.surface(planePrim(kZ, {cx, cy, zm}), kPi * (R * R - r * r));
        b.strip(b.face(floor_s, +1), m1, m2, true);
        wall(b, b.surface(cylinderPrim(axis_pt, kZ, r), 2 * kPi * r * zm), -1, {bt, m2});
        b.planar(bot_f, bot_cell, {bt});
        b.addArea(bot_s, -kPi * r * r);
      } else if (k < p.countersinks + p.counterbores + p.bosses) {
        const double R = p.boss_radius, H = p.boss_height;
        const auto base = ringAt(T, R), tp = ringAt(T + H, R);
        b.planar(top_f, top_cell, {base});
        b.addArea(top_s, -kPi * R * R);
        wall(b, b.surface(cylinderPrim({cx, cy, T}, kZ, R), 2 * kPi * R * H), +1, {base, tp});
        planeFace(b, kZ, {cx, cy, T + H}, kPi * R * R, tp);
        b.planar(bot_f, bot_cell);
      } else {
        const auto t = ringAt(T, r), bt = ringAt(0, r);
        b.planar(top_f, top_cell, {t});
        b.addArea(top_s, -kPi * r * r);
        wall(b, b.surface(cylinderPrim(axis_pt, kZ, r), 2 * kPi * r * T), -1, {bt, t});
        b.planar(bot_f, bot_cell, {bt});
        b.addArea(bot_s, -kPi * r * r);
      }
    }
  std::string name = "plate_" + std::to_string(ncells);
  if (p.countersinks) name += "_csk" + std::to_string(p.countersinks);
  if (p.counterbores) name += "_cbore" + std::to_string(p.counterbores);
  if (p.bosses) name += "_boss" + std::to_string(p.bosses);
  return b.finish(name);
}

Fixture twinHoles(double r, double d, int n) {
  require(r > 0 && d > 0 && d < 2 * r && n >= 8, "twin holes need 0 < centre distance < 2 r and n >= 8");
  const double X = 4 * r + 2 * d + 10, Y = 2 * r + 20, T = 10;
  const double cx = X / 2, cy = Y / 2, h = std::sqrt(r * r - 0.25 * d * d), alpha = std::atan2(h, 0.5 * d);
  const int k = std::max(3, static_cast<int>(std::lround(n * (2 * kPi - 2 * alpha) / (2 * kPi))));
  // Arc A (left centre) runs from the upper meeting point round the left to
  // the lower one; arc B (right centre) from the lower one round the right.
  auto arcs = [&](double z) {
    const Vec3 p1{cx, cy + h, z}, p2{cx, cy - h, z};
    std::vector<Vec3> a{p1}, bb{p2};
    for (int s = 1; s < k; ++s) {
      const double t = alpha + (2 * kPi - 2 * alpha) * s / k;
      a.push_back({cx - 0.5 * d + r * std::cos(t), cy + r * std::sin(t), z});
      const double u = -kPi + alpha + (2 * kPi - 2 * alpha) * s / k;
      bb.push_back({cx + 0.5 * d + r * std::cos(u), cy + r * std::sin(u), z});
    }
    a.push_back(p2);
    bb.push_back(p1);
    return std::pair{a, bb};
  };
  const auto [at, bt] = arcs(T);
  const auto [ab, bb] = arcs(0);
  auto loop = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    std::vector<Vec3> l(a);
    l.insert(l.end(), b.begin() + 1, b.end() - 1);
    return l;
  };
  const double lens = 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
  const double hole_area = 2 * kPi * r * r - lens;
  Builder b;
  planeFace(b, kZ, {0, 0, T}, X * Y - hole_area, {{0, 0, T}, {X, 0, T}, {X, Y, T}, {0, Y, T}}, {loop(at, bt)});
  planeFace(b, -kZ, {0, 0, 0}, X * Y - hole_area, {{0, 0, 0}, {X, 0, 0}, {X, Y, 0}, {0, Y, 0}}, {loop(ab, bb)});
  planeFace(b, -kY, {0, 0, 0}, X * T, {{0, 0, 0}, {X, 0, 0}, {X, 0, T}, {0, 0, T}});
  planeFace(b, kY, {0, Y, 0}, X * T, {{0, Y, 0}, {X, Y, 0}, {X, Y, T}, {0, Y, T}});
  planeFace(b, -kX, {0, 0, 0}, Y * T, {{0, 0, 0}, {0, Y, 0}, {0, Y, T}, {0, 0, T}});
  planeFace(b, kX, {X, 0, 0}, Y * T, {{X, 0, 0}, {X, Y, 0}, {X, Y, T}, {X, 0, T}});
  const double arc_len = r * (2 * kPi - 2 * alpha);
  const int sa = b.surface(cylinderPrim({cx - 0.5 * d, cy, 0}, kZ, r), arc_len * T);
  b.strip(b.face(sa, -1), ab, at, false);
  const int sb = b.surface(cylinderPrim({cx + 0.5 * d, cy, 0}, kZ, r), arc_len * T);
  b.strip(b.face(sb, -1), bb, bt, false);
  return b.finish("twin_holes");
}

Fixture radialHoles(int holes, double hr, int n, double max_tilt_deg) {
  require(holes >= 3 && hr > 0 && n >= 3, "radial holes need >= 3 holes, radius > 0, n >= 3");
  require(max_tilt_deg > 0 && max_tilt_deg <= 40, "radial holes: max_tilt_deg must be in (0, 40]");
  const double w = 4 * hr + 2, H = 6 * hr + 4;
  const double Rc = w / (2 * std::sin(kPi / holes));
  const auto bot = circle({0, 0, 0}, kX, kY, Rc, holes);
  const auto top = circle({0, 0, H}, kX, kY, Rc, holes);
  Builder b;
  planeFace(b, -kZ, bot[0], polygonArea(Rc, holes), bot);
  planeFace(b, kZ, top[0], polygonArea(Rc, holes), top);
  const double side = 2 * Rc * std::sin(kPi / holes);
  const double golden = 0.5 * (std::sqrt(5.0) - 1);
  for (int i = 0; i < holes; ++i) {
    const size_t a = static_cast<size_t>(i), c = static_cast<size_t>((i + 1) % holes);
    const Vec3 u = normalized(bot[c] - bot[a]);
    const Vec3 normal = normalized(cross(u, kZ));
    const Vec3 centre = (bot[a] + bot[c]) * 0.5 + kZ * (0.5 * H);
    // Tilt between max_tilt/7 and max_tilt by a low-discrepancy sequence;
    // all tilts of one sign, so opposite facets are never antiparallel.
    const double frac = std::fmod(golden * (i + 1), 1.0);
    const double tilt = (1 + 6 * frac) / 7 * max_tilt_deg * kPi / 180;
    const Vec3 axis = normal * std::cos(tilt) + kZ * std::sin(tilt);  // out of the material
    const Vec3 p2 = normalized(cross(axis, u));
    const double D = 2.5 * hr + hr * std::tan(std::fabs(tilt));
    // Entry: the cylinder's cross-section circle projected along the axis
    // onto the facet plane (an ellipse, exactly on the cylinder).
    std::vector<Vec3> ring(static_cast<size_t>(n)), deep(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double t = 2 * kPi * k / n;
      const Vec3 q = centre + u * (hr * std::cos(t)) + p2 * (hr * std::sin(t));
      ring[static_cast<size_t>(k)] = q - axis * (dot(normal, q - centre) / dot(normal, axis));
      deep[static_cast<size_t>(k)] = q - axis * D;
    }
    const double ellipse = kPi * hr * hr / std::cos(tilt);
    planeFace(b, normal, bot[a], side * H - ellipse, {bot[a], bot[c], top[c], top[a]}, {ring});
    // Mean wall length along the axis is D (the entry ellipse is symmetric).
    wall(b, b.surface(cylinderPrim(centre, axis, hr), 2 * kPi * hr * D), -1, {deep, ring});
    planeFace(b, axis, centre - axis * D, kPi * hr * hr, deep);
  }
  return b.finish("radial_holes_" + std::to_string(holes));
}

Fixture transformed(Fixture f, const Vec3& axis0, double angle, const Vec3& shift) {
  const Vec3 k = normalized(axis0);
  require(norm(k) > 0 || angle == 0, "transformed: the rotation axis must not be zero");
  const double c = std::cos(angle), s = std::sin(angle);
  auto rot = [&](const Vec3& v) { return v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c)); };
  for (Vec3& p : f.mesh.positions) p = rot(p) + shift;
  for (Primitive& p : f.segment_prim) {
    switch (p.type) {
      case SurfaceType::Plane:
        p.axis = rot(p.axis);
        p.point = rot(p.point) + shift;
        p.offset = dot(p.axis, p.point);
        break;
      case SurfaceType::Freeform: break;
      default:
        p.point = rot(p.point) + shift;
        p.axis = rot(p.axis);
        break;
    }
  }
  return f;
}

// ------------------------------------------------------------------ blends

Fixture filletedBlock(const FilletBlockParams& p) {
  const double L[3] = {p.size_x, p.size_y, p.size_z};
  const double R = p.fillet;
  const int m = p.fillet_rows;
  require(R > 0 && m >= 1, "fillet radius must be positive and fillet_rows >= 1");
  for (double l : L) require(l > 2 * R, "block sides must exceed twice the fillet radius");
  const double h = p.edge > 0 ? p.edge : R * (kPi / 2) / m;
  int nal[3];
  for (int a = 0; a < 3; ++a) nal[a] = std::max(1, static_cast<int>(std::ceil((L[a] - 2 * R) / h)));
  auto cc = [&](int a, int s) { return s < 0 ? R : L[a] - R; };          // corner centre coordinate
  auto along = [&](int a, int i) { return lerpAt(R, L[a] - R, i, nal[a]); };
  auto blend = [&](const Vec3& C, const int s[3], const int w[3]) { return octantPoint(C, R, s, w); };

  Builder b;
  // Plane faces first (ids 0..5: -x +x -y +y -z +z); triangulated at the end.
  int plane_s[3][2], plane_f[3][2];
  std::vector<Vec3> plane_pts[3][2];
  for (int a = 0; a < 3; ++a)
    for (int si = 0; si < 2; ++si) {
      Vec3 nrm{0, 0, 0};
      nrm[a] = si ? 1 : -1;
      Vec3 pt{0, 0, 0};
      pt[a] = si ? L[a] : 0;
      const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
      plane_s[a][si] = b.surface(planePrim(nrm, pt), (L[b1] - 2 * R) * (L[b2] - 2 * R));
      plane_f[a][si] = b.face(plane_s[a][si]);
    }
  // Twelve fillets: along axis a, on the side (s1, s2) of the other two axes.
  for (int a = 0; a < 3; ++a) {
    const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        Vec3 axis_pt{0, 0, 0}, dir{0, 0, 0};
        axis_pt[a1] = cc(a1, s1);
        axis_pt[a2] = cc(a2, s2);
        dir[a] = 1;
        const int fs = b.surface(cylinderPrim(axis_pt, dir, R), 0.5 * kPi * R * (L[a] - 2 * R));
        const int ff = b.face(fs, +1);
        std::vector<std::vector<Vec3>> rows(static_cast<size_t>(m) + 1);
        for (int k = 0; k <= m; ++k)
          for (int i = 0; i <= nal[a]; ++i) {
            Vec3 C{0, 0, 0};
            C[a] = along(a, i);
            C[a1] = cc(a1, s1);
            C[a2] = cc(a2, s2);
            int s[3] = {1, 1, 1}, w[3] = {0, 0, 0};
            s[a1] = s1;
            s[a2] = s2;
            w[a1] = m - k;
            w[a2] = k;
            rows[static_cast<size_t>(k)].push_back(blend(C, s, w));
          }
        for (int k = 0; k < m; ++k) b.strip(ff, rows[static_cast<size_t>(k)], rows[static_cast<size_t>(k) + 1], false);
        // Row m - k = 0 lies on the a1 face, row m on the a2 face.
        for (const Vec3& q : rows.front()) plane_pts[a1][s1 > 0].push_back(q);
        for (const Vec3& q : rows.back()) plane_pts[a2][s2 > 0].push_back(q);
      }
  }
  // Eight spherical corners (octants of radius R).
  for (int s0 : {-1, 1})
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        const int s[3] = {s0, s1, s2};
        const Vec3 C{cc(0, s0), cc(1, s1), cc(2, s2)};
        const int cs = b.surface(spherePrim(C, R), 0.5 * kPi * R * R);
        octantPatch(b, b.face(cs, +1), C, R, s, m);
      }
  // Boss (cylinder, torus fillet, top plane) and countersunk hole.
  std::vector<std::vector<Vec3>> top_holes, bottom_holes;
  const double Z = L[2], cx = 0.5 * L[0], cy = 0.5 * L[1];
  if (p.boss) {
    const double rb = p.boss_radius, bh = p.boss_height, bf = p.boss_fillet;
    require(rb > bf && bf > 0 && bh > bf && p.boss_facets >= 8, "boss needs radius > fillet > 0, height > fillet");
    require(rb < 0.5 * std::min(L[0], L[1]) - R, "boss must fit inside the top face");
    const int nb = p.boss_facets;
    const double zt = Z + bh - bf, Rmaj = rb - bf;
    const auto base = circle({cx, cy, Z}, kX, kY, rb, nb);
    const auto ring2 = circle({cx, cy, zt}, kX, kY, rb, nb);
    top_holes.push_back(base);
    wall(b, b.surface(cylinderPrim({cx, cy, Z}, kZ, rb), 2 * kPi * rb * (bh - bf)), +1, {base, ring2});
    const int mt = std::max(2, static_cast<int>(std::ceil(0.5 * kPi * bf / h)));
    const int ts = b.surface(torusPrim({cx, cy, zt}, kZ, Rmaj, bf), 2 * kPi * bf * (Rmaj * 0.5 * kPi + bf));
    const int tf = b.face(ts, +1);
    std::vector<Vec3> prev = ring2;
    for (int j = 1; j <= mt; ++j) {
      const double ph = 0.5 * kPi * j / mt;
      const double rho = Rmaj + bf * std::cos(ph), z = zt + bf * std::sin(ph);
      std::vector<Vec3> ring(static_cast<size_t>(nb));
      for (int i = 0; i < nb; ++i) {
        const double t = 2 * kPi * i / nb;
        ring[static_cast<size_t>(i)] = {cx + rho * std::cos(t), cy + rho * std::sin(t), z};
      }
      b.strip(tf, prev, ring, true);
      prev = std::move(ring);
    }
    planeFace(b, kZ, {cx, cy, Z + bh}, kPi * Rmaj * Rmaj, prev);
    b.addArea(plane_s[2][1], -kPi * rb * rb);
  }
  if (p.countersunk_hole) {
    const double hx = p.hole_x, r = p.hole_radius, Rc = p.countersink_radius, depth = Rc - r;  // 90°
    require(r > 0 && Rc > r && depth < Z && p.hole_facets >= 8, "countersink needs 0 < hole radius < countersink radius");
    require(hx - Rc > R && hx + Rc < L[0] - R && Rc < cy - R, "countersunk hole must fit inside the top face");
    if (p.boss) require(std::fabs(hx - cx) > Rc + p.boss_radius, "countersunk hole must not touch the boss");
    const int nh = p.hole_facets;
    const auto t = circle({hx, cy, Z}, kX, kY, Rc, nh), mid = circle({hx, cy, Z - depth}, kX, kY, r, nh),
               bt = circle({hx, cy, 0}, kX, kY, r, nh);
    const int cone = b.surface(conePrim({hx, cy, Z - Rc}, kZ, 0.25 * kPi), kPi * (Rc + r) * std::sqrt(2.0) * depth);
    b.strip(b.face(cone, -1), mid, t, true);
    wall(b, b.surface(cylinderPrim({hx, cy, 0}, kZ, r), 2 * kPi * r * (Z - depth)), -1, {bt, mid});
    top_holes.push_back(t);
    bottom_holes.push_back(bt);
    b.addArea(plane_s[2][1], -kPi * Rc * Rc);
    b.addArea(plane_s[2][0], -kPi * r * r);
  }
  // Plane faces: their boundary is the fillets' tangent rows, in angular
  // order around the face centre (the inset rectangle is convex).
  for (int a = 0; a < 3; ++a)
    for (int si = 0; si < 2; ++si) {
      std::vector<Vec3> pts = plane_pts[a][si];
      const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
      const double c1 = 0.5 * L[a1], c2 = 0.5 * L[a2];
      std::sort(pts.begin(), pts.end(), [&](const Vec3& u, const Vec3& v) {
        return std::atan2(u[a2] - c2, u[a1] - c1) < std::atan2(v[a2] - c2, v[a1] - c1);
      });
      pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
      const auto& holes = a == 2 ? (si ? top_holes : bottom_holes) : std::vector<std::vector<Vec3>>{};
      b.planar(plane_f[a][si], pts, holes);
    }
  std::string name = p.boss ? (p.countersunk_hole ? "filleted_block" : "filleted_block_s5")
                            : (p.countersunk_hole ? "filleted_block_plain_csk" : "filleted_block_plain");
  return b.finish(name);
}

}  // namespace cadseg
