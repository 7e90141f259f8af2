// fit/covariance.h: covariance and sorted eigen-decomposition on point sets
// with known moments, and the Gauss-circle test on great circles, small
// circles and caps of the unit sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fit/covariance.h"

namespace cadseg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n unit normals on the circle of polar angle theta about the z axis.
std::vector<Vec3> circleNormals(double theta, int n) {
  std::vector<Vec3> v;
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * kPi * i / n;
    v.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
  }
  return v;
}

TEST(Covariance, KnownMomentsAndAscendingEigenpairs) {
  // The 8 corners of a box with half-edges 1, 2, 3 about (5, -1, 2).
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.push_back({5.0 + (i & 1 ? 1 : -1), -1.0 + (i & 2 ? 2 : -2), 2.0 + (i & 4 ? 3 : -3)});
  const fit::Covariance c = fit::covariance(pts, true);
  EXPECT_EQ(c.mean, (Vec3{5, -1, 2}));
  EXPECT_EQ(c.weight, 8.0);
  EXPECT_DOUBLE_EQ(c.s[0], 8.0);
  EXPECT_DOUBLE_EQ(c.s[4], 32.0);
  EXPECT_DOUBLE_EQ(c.s[8], 72.0);
  EXPECT_DOUBLE_EQ(c.s[1], 0.0);
  for (fit::EigenMethod m : {fit::EigenMethod::Iterative, fit::EigenMethod::ClosedForm}) {
    const fit::Eigen3 e = fit::eigenSorted(fit::averaged(c), m);
    EXPECT_NEAR(e.value[0], 1.0, 1e-12);
    EXPECT_NEAR(e.value[1], 4.0, 1e-12);
    EXPECT_NEAR(e.value[2], 9.0, 1e-12);
    EXPECT_NEAR(std::fabs(e.vector[0].x), 1.0, 1e-12);
    EXPECT_NEAR(std::fabs(e.vector[2].z), 1.0, 1e-12);
    const auto v = fit::eigenvaluesSorted(fit::averaged(c), m);
    EXPECT_NEAR(v[1], 4.0, 1e-12);
  }
}

TEST(Covariance, WeightsSubsetAndOrigin) {
  const std::vector<Vec3> pts{{0, 0, 0}, {2, 0, 0}, {100, 100, 100}};
  // Zero weight on the outlier: as if it were not there.
  const fit::Covariance w = fit::covariance(pts, true, {1.0, 1.0, 0.0});
  EXPECT_EQ(w.mean, (Vec3{1, 0, 0}));
  EXPECT_DOUBLE_EQ(w.s[0], 2.0);
  const fit::Covariance sub = fit::covariance(pts, std::vector<uint32_t>{0, 1}, true);
  EXPECT_EQ(sub.s, w.s);
  // About the origin: the second moment, mean left zero.
  const fit::Covariance o = fit::covariance(pts, std::vector<uint32_t>{1}, false);
  EXPECT_EQ(o.mean, (Vec3{}));
  EXPECT_DOUBLE_EQ(o.s[0], 4.0);
}

TEST(Covariance, GaussCircleTestOnGreatSmallCircleAndCap) {
  const double ratio = 0.02;
  for (double theta : {kPi / 2, kPi / 3, 0.2}) {  // a cylinder's great circle, cones' small circles
    const std::vector<Vec3> n = circleNormals(theta, 24);
    const auto ev = fit::eigenvaluesSorted(fit::averaged(fit::covariance(n, true)));
    EXPECT_TRUE(fit::onOneGaussCircle(ev, ratio, 1)) << theta;
    EXPECT_TRUE(fit::onOneGaussCircle(ev, ratio, 2)) << theta;
  }
  // A cap (a sphere's normals): three rings spread the normals two ways.
  std::vector<Vec3> cap;
  for (double theta : {0.2, 0.4, 0.6})
    for (const Vec3& v : circleNormals(theta, 12)) cap.push_back(v);
  const auto ev = fit::eigenvaluesSorted(fit::averaged(fit::covariance(cap, true)), fit::EigenMethod::ClosedForm);
  EXPECT_FALSE(fit::onOneGaussCircle(ev, ratio, 1));
  EXPECT_FALSE(fit::onOneGaussCircle(ev, ratio, 2));
  // A ratio above the cap's own (value[0] / value[1]) calls it a circle.
  EXPECT_TRUE(fit::onOneGaussCircle(ev, ev[0] / ev[1] * 1.01, 1));
  // All normals equal: no spread at all, on a circle.
  EXPECT_TRUE(fit::onOneGaussCircle({0, 0, 0}, ratio, 1));
}

}  // namespace
}  // namespace cadseg
