// Small analytic meshes with per-face ground truth for the §4 tests
// (test-local; the full fixture set lives in cadseg/synth.h).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"
#include "mesh_builder.h"

namespace cadseg::testfix {

// Per-face GT in gt, per-segment type in gt_type (tests/mesh_builder.h).
using Builder = test::MeshBuilder;

inline Vec3 onCircle(const Vec3& c, const Vec3& e1, const Vec3& e2, double r, double t) {
  return c + e1 * (r * std::cos(t)) + e2 * (r * std::sin(t));
}

// Closed frustum (prism, cylinder or cone) of n facets around axis a
// through base centre c: radius r0 at the base, r1 at height h. Caps are
// fans from a centre vertex. side_type: the GT type of the side; a prism
// (side_type Plane) gets one segment per facet.
inline void frustum(Builder& B, const Vec3& c, const Vec3& a, double r0, double r1, double h, int n,
                    SurfaceType side_type) {
  const Vec3 t = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(a, t)), e2 = cross(a, e1);
  const Vec3 top = c + a * h;
  const int bot_seg = B.segment(SurfaceType::Plane), top_seg = B.segment(SurfaceType::Plane);
  const int side_seg = side_type == SurfaceType::Plane ? -1 : B.segment(side_type);
  for (int i = 0; i < n; ++i) {
    const double t0 = 2 * M_PI * i / n, t1 = 2 * M_PI * (i + 1) / n;
    const Vec3 b0 = onCircle(c, e1, e2, r0, t0), b1 = onCircle(c, e1, e2, r0, t1);
    const Vec3 u0 = onCircle(top, e1, e2, r1, t0), u1 = onCircle(top, e1, e2, r1, t1);
    const int s = side_seg >= 0 ? side_seg : B.segment(SurfaceType::Plane);
    B.quad(b0, b1, u1, u0, s);
    B.tri(c, b1, b0, bot_seg);
    B.tri(top, u0, u1, top_seg);
  }
}

// Plate nx x ny cells of size 1 (thickness th) with one through hole of
// radius r per cell, n facets per hole (n divisible by 8). Countersink:
// when cs_r > r, the top cs_depth of each hole is a cone from radius cs_r
// down to r. GT: top, bottom, 4 sides, one cylinder (and cone) per hole.
inline Builder holePlate(int nx, int ny, double r, int n, double th, double cs_r = 0, double cs_depth = 0) {
  Builder B;
  const int top = B.segment(SurfaceType::Plane), bot = B.segment(SurfaceType::Plane);
  int side[4];
  for (int k = 0; k < 4; ++k) side[k] = B.segment(SurfaceType::Plane);
  const bool cs = cs_r > r;
  auto sq = [&](double cx, double cy, double t) {
    // Radial projection of the angle t onto the cell square (half size 0.5).
    const double c = std::cos(t), s = std::sin(t);
    const double m = 0.5 / std::max(std::fabs(c), std::fabs(s));
    double x = c * m, y = s * m;
    if (std::fabs(x) > 0.5 - 1e-12) x = x > 0 ? 0.5 : -0.5;
    if (std::fabs(y) > 0.5 - 1e-12) y = y > 0 ? 0.5 : -0.5;
    return Vec3{cx + x, cy + y, 0};
  };
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      const double cx = ix + 0.5, cy = iy + 0.5;
      const int cyl = B.segment(SurfaceType::Cylinder);
      const int cone = cs ? B.segment(SurfaceType::Cone) : -1;
      const double rt = cs ? cs_r : r;
      for (int i = 0; i < n; ++i) {
        const double t0 = 2 * M_PI * i / n, t1 = 2 * M_PI * (i + 1) / n;
        Vec3 s0 = sq(cx, cy, t0), s1 = sq(cx, cy, t1);
        const Vec3 c0{cx + rt * std::cos(t0), cy + rt * std::sin(t0), 0}, c1{cx + rt * std::cos(t1), cy + rt * std::sin(t1), 0};
        const Vec3 h0{cx + r * std::cos(t0), cy + r * std::sin(t0), 0}, h1{cx + r * std::cos(t1), cy + r * std::sin(t1), 0};
        const Vec3 Z{0, 0, th};
        // top ring (outward normal +z) and bottom ring (-z)
        B.quad(s0 + Z, s1 + Z, c1 + Z, c0 + Z, top);
        const Vec3 b0{h0.x, h0.y, 0}, b1{h1.x, h1.y, 0};
        B.quad(s0, b0, b1, s1, bot);
        const double zc = cs ? th - cs_depth : th;
        const Vec3 Zc{0, 0, zc};
        if (cs) B.quad(c0 + Z, c1 + Z, h1 + Zc, h0 + Zc, cone);
        B.quad(h0 + Zc, h1 + Zc, h1, h0, cyl);
        // outer walls
        auto wall = [&](const Vec3& p0, const Vec3& p1, int seg) { B.quad(p0, p1, p1 + Z, p0 + Z, seg); };
        auto on = [](double a, double b) { return std::fabs(a - b) < 1e-12; };
        if (on(s0.x, 0) && on(s1.x, 0)) wall(s0, s1, side[0]);
        if (on(s0.x, nx) && on(s1.x, nx)) wall(s0, s1, side[1]);
        if (on(s0.y, 0) && on(s1.y, 0)) wall(s0, s1, side[2]);
        if (on(s0.y, ny) && on(s1.y, ny)) wall(s0, s1, side[3]);
      }
    }
  return B;
}

// Best IoU (by area) of each GT segment with any predicted region, averaged.
inline double segMiou(const Mesh& m, const std::vector<int>& gt, const std::vector<int32_t>& pred) {
  std::map<int, double> ga;
  std::map<int32_t, double> pa;
  std::map<std::pair<int, int32_t>, double> inter;
  for (size_t f = 0; f < gt.size(); ++f) {
    const double a = faceArea(m, f);
    ga[gt[f]] += a;
    pa[pred[f]] += a;
    inter[{gt[f], pred[f]}] += a;
  }
  std::map<int, double> best;
  for (auto& [k, a] : inter) {
    if (k.second < 0) continue;
    const double iou = a / (ga[k.first] + pa[k.second] - a);
    best[k.first] = std::max(best[k.first], iou);
  }
  double s = 0;
  for (auto& [g, a] : ga) s += best[g];
  return s / double(ga.size());
}

}  // namespace cadseg::testfix
