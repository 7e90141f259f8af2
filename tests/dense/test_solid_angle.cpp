// The clipped solid angle and its one-atan2 sum (src/dense/solid_angle.cpp):
// AngleSum equals the plain sum of the atan2 terms through every crossing
// of ±π; a triangle inside the ball gives the Van Oosterom–Strackee angle;
// the faces of a cube clipped to balls about a point inside it give 4π
// minus the sphere's share inside the cube.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dense/solid_angle.h"

using namespace cadseg;

TEST(DenseSolidAngle, OneAtan2SumEqualsTheSumOfTerms) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    dense::AngleSum acc;
    double sum = 0;
    const int n = 1 + trial % 60;
    for (int k = 0; k < n; ++k) {
      // Mostly angles near ±π/2 and beyond, so the sum turns many times.
      const double y = u(rng), x = (trial % 2 ? 0.2 : 1.0) * u(rng);
      acc.addAtan2(y, x);
      sum += std::atan2(y, x);
    }
    EXPECT_NEAR(acc.total(), 2 * sum, 1e-12 * (1 + std::abs(sum))) << "trial " << trial;
  }
  dense::AngleSum none;
  none.addAtan2(0.0, -1.0);  // degenerate: no term
  none.plain = 0.5;
  EXPECT_DOUBLE_EQ(none.total(), 0.5);
}

TEST(DenseSolidAngle, TriangleInsideTheBallIsItsFullSolidAngle) {
  // The octant triangle (1,0,0), (0,1,0), (0,0,1) seen from the origin: 4π/8.
  const Vec3 a{1, 0, 0}, b{0, 1, 0}, c{0, 0, 1};
  const Vec3 n = Vec3{1, 1, 1} * (1 / std::sqrt(3.0));
  dense::AngleSum acc;
  dense::clippedSolidAngle(acc, a, b, c, n, 2.0);
  EXPECT_NEAR(acc.total(), std::numbers::pi / 2, 1e-12);
}

namespace {

// Ω of the cube's faces clipped to the ball (P, r), P inside the cube.
double cubeOmega(const Vec3& P, double r) {
  const Vec3 v[8] = {{-.5, -.5, -.5}, {.5, -.5, -.5}, {.5, .5, -.5}, {-.5, .5, -.5},
                     {-.5, -.5, .5},  {.5, -.5, .5},  {.5, .5, .5},  {-.5, .5, .5}};
  const int q[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  dense::AngleSum acc;
  for (const auto& f : q) {
    const Vec3 n0 = cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]);
    const Vec3 n = n0 * (1 / std::sqrt(norm2(n0)));
    dense::clippedSolidAngle(acc, v[f[0]] - P, v[f[1]] - P, v[f[2]] - P, n, r);
    dense::clippedSolidAngle(acc, v[f[0]] - P, v[f[2]] - P, v[f[3]] - P, n, r);
  }
  return acc.total();
}

}  // namespace

TEST(DenseSolidAngle, CubeFacesClippedToABallAboutAPointInside) {
  const Vec3 centre{0, 0, 0}, off{0.11, -0.07, 0.05};
  // A ball that holds the cube: the closed surface, 4π from any inside point.
  EXPECT_NEAR(cubeOmega(centre, 2.0), 4 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(cubeOmega(off, 2.0), 4 * std::numbers::pi, 1e-12);
  // A ball inside the cube meets no face.
  EXPECT_EQ(cubeOmega(centre, 0.4), 0.0);
  // Cut by every face in a disk: 6 caps of height 0.1 of the sphere outside,
  // 4π (1 - 6 · 0.1 / (2 · 0.6)) = 2π.
  EXPECT_NEAR(cubeOmega(centre, 0.6), 2 * std::numbers::pi, 1e-12);
  // Off centre (faces at 0.39, 0.43, 0.45, 0.55, 0.57, 0.61), the disks
  // cross the faces' diagonals (chords, arcs and fans); each stays inside
  // its face and no two caps meet (the edges are farther than r), so Ω is
  // the caps' sum, 2π (1 - h / r) for each face at distance h < r.
  auto caps = [](double r) {
    double om = 0;
    for (double h : {0.39, 0.43, 0.45, 0.55, 0.57, 0.61})
      if (h < r) om += 2 * std::numbers::pi * (1 - h / r);
    return om;
  };
  for (double r : {0.42, 0.45, 0.5, 0.55}) EXPECT_NEAR(cubeOmega(off, r), caps(r), 1e-12) << "r " << r;
}
