// src/synth/triangulate.cpp: the fixture builder's planar-face triangulator
// (hole bridging, ear clipping, Lawson flips) on polygons with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "cadseg/error.h"
#include "synth/builder.h"

using namespace cadseg;
using synth::P2;

namespace {

double cross2(const P2& o, const P2& a, const P2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Checks a triangulation of the boundary loops `loops` (concatenated in that
// order): every triangle counter-clockwise, total area `area`, V + 2 holes - 2
// triangles, every boundary edge used exactly once, every inner edge twice.
void checkTriangulation(const std::vector<std::vector<P2>>& loops, const std::vector<std::array<int, 3>>& tris,
                        double area) {
  std::vector<P2> pts;
  std::vector<std::pair<int, int>> boundary;
  for (const auto& l : loops) {
    const int base = int(pts.size());
    for (size_t i = 0; i < l.size(); ++i) boundary.push_back({base + int(i), base + int((i + 1) % l.size())});
    pts.insert(pts.end(), l.begin(), l.end());
  }
  ASSERT_EQ(tris.size(), pts.size() + 2 * (loops.size() - 1) - 2);
  double sum = 0;
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : tris) {
    const double a2 = cross2(pts[t[0]], pts[t[1]], pts[t[2]]);
    EXPECT_GT(a2, 0) << "triangle not counter-clockwise";
    sum += 0.5 * a2;
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  }
  EXPECT_NEAR(sum, area, 1e-12 * std::abs(area));
  std::set<std::pair<int, int>> bset;
  for (auto [a, b] : boundary) bset.insert({std::min(a, b), std::max(a, b)});
  for (const auto& [e, n] : uses) EXPECT_EQ(n, bset.count(e) ? 1 : 2) << e.first << "-" << e.second;
  for (const auto& e : bset) EXPECT_EQ(uses.count(e), 1u) << "boundary edge missing";
}

std::vector<P2> regular(double cx, double cy, double r, int n, bool clockwise = false) {
  std::vector<P2> p;
  for (int i = 0; i < n; ++i) {
    const double t = (clockwise ? -1 : 1) * 2 * synth::kPi * i / n;
    p.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  return p;
}

}  // namespace

TEST(Triangulate, ConvexPolygonAnyOrientation) {
  const auto hex = regular(0, 0, 1, 6);
  checkTriangulation({hex}, synth::triangulatePolygon(hex, {}), 1.5 * std::sqrt(3.0));
  // Clockwise input: triangles still come out counter-clockwise.
  const auto cw = regular(0, 0, 1, 6, true);
  checkTriangulation({cw}, synth::triangulatePolygon(cw, {}), 1.5 * std::sqrt(3.0));
}

TEST(Triangulate, NonConvexAndCollinearVerticesKept) {
  // An L shape with a collinear vertex on its long side (no T-junction: it is used).
  const std::vector<P2> L = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  checkTriangulation({L}, synth::triangulatePolygon(L, {}), 3.0);
}

TEST(Triangulate, SquareWithHolesBridged) {
  const std::vector<P2> outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const std::vector<std::vector<P2>> holes = {regular(3, 3, 1, 12, true), regular(7, 6, 1.5, 16)};
  const double holes_area = 0.5 * 12 * std::sin(2 * synth::kPi / 12) + 0.5 * 16 * 2.25 * std::sin(2 * synth::kPi / 16);
  checkTriangulation({outer, holes[0], holes[1]}, synth::triangulatePolygon(outer, holes), 100 - holes_area);
}

TEST(Triangulate, LawsonFlipsGiveDelaunayOnAnEllipse) {
  // 40 points on an ellipse 3 x 1 (convex, no four concyclic): ear clipping
  // alone leaves slender fans; the flips make the triangulation Delaunay,
  // no vertex strictly inside a triangle's circumcircle.
  std::vector<P2> p;
  for (int i = 0; i < 40; ++i) p.push_back({3 * std::cos(2 * synth::kPi * i / 40), std::sin(2 * synth::kPi * i / 40)});
  const auto tris = synth::triangulatePolygon(p, {});
  checkTriangulation({p}, tris, 3 * 0.5 * 40 * std::sin(2 * synth::kPi / 40));
  for (const auto& t : tris) {
    const P2 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
    const double ux = ((a.x * a.x + a.y * a.y) * (b.y - c.y) + (b.x * b.x + b.y * b.y) * (c.y - a.y) +
                       (c.x * c.x + c.y * c.y) * (a.y - b.y)) / d;
    const double uy = ((a.x * a.x + a.y * a.y) * (c.x - b.x) + (b.x * b.x + b.y * b.y) * (a.x - c.x) +
                       (c.x * c.x + c.y * c.y) * (b.x - a.x)) / d;
    const double r2 = (a.x - ux) * (a.x - ux) + (a.y - uy) * (a.y - uy);
    for (const P2& q : p) EXPECT_GE((q.x - ux) * (q.x - ux) + (q.y - uy) * (q.y - uy), r2 * (1 - 1e-9)) << "not Delaunay";
  }
}

TEST(Triangulate, SelfIntersectingPolygonThrows) {
  // A bow tie is not simple: no ear can be found for all of it.
  const std::vector<P2> bow = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_THROW(synth::triangulatePolygon(bow, {}), Error);
}
