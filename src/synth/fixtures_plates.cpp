// Beyond the paper: plate fixtures with exact ground truth (issue 2 item 6; the §4 sparse
// acceptance tests' plates with holes, countersinks, counterbores, bosses).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "cadseg/synth.h"
#include "fixture_util.h"

namespace cadseg {

using namespace synth;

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

}  // namespace cadseg
