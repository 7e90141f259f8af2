// Sphere and torus fits on analytic samples with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cadseg/error.h"
#include "cadseg/fit.h"
#include "fit/torus.h"

using namespace cadseg;

TEST(FitSphere, RecoversCapWithNoise) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 1e-3);
  const Vec3 c{1, -2, 3};
  const double R = 5;
  std::vector<Vec3> pts;
  for (int i = 0; i < 400; ++i) {
    // A cap of half-angle 40°.
    const double th = 0.7 * u(rng), ph = 2 * std::numbers::pi * u(rng);
    const Vec3 dir{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    pts.push_back(c + dir * (R + noise(rng)));
  }
  const auto f = fitSphere(pts);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->prim.type, SurfaceType::Sphere);
  EXPECT_NEAR(f->prim.radius, R, 0.01);
  EXPECT_NEAR(norm(f->prim.point - c), 0, 0.01);
  EXPECT_LT(f->rms, 2e-3);
  EXPECT_GE(f->max_dev, f->rms);
}

TEST(FitSphere, UndeterminedGivesNullopt) {
  EXPECT_FALSE(fitSphere({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  std::vector<Vec3> plane;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) plane.push_back({double(i), double(j), 2.0});
  EXPECT_FALSE(fitSphere(plane));
  EXPECT_FALSE(fitSphere(std::vector<Vec3>(10, Vec3{1, 1, 1})));
  EXPECT_FALSE(fitSphere({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}, {1, 1, 1}}));
}

TEST(FitTorus, RecoversFilletLikePatch) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 1e-4);
  const double R = 15, r = 3;
  const Vec3 c{10, 20, -5};
  const Vec3 axis = normalized(Vec3{0.2, 0.1, 1});
  const Vec3 e1 = normalized(cross(axis, {1, 0, 0})), e2 = cross(axis, e1);
  std::vector<Vec3> pts, nrm;
  for (int i = 0; i < 600; ++i) {
    // A quarter of the tube all the way round: a boss's filleted top edge.
    const double uu = 2 * std::numbers::pi * u(rng), vv = 0.5 * std::numbers::pi * u(rng);
    const Vec3 radial = e1 * std::cos(uu) + e2 * std::sin(uu);
    const Vec3 n = radial * std::cos(vv) + axis * std::sin(vv);
    pts.push_back(c + radial * R + n * (r + noise(rng)));
    nrm.push_back(n);
  }
  const auto f = fitTorus(pts, nrm);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->prim.type, SurfaceType::Torus);
  EXPECT_NEAR(f->prim.radius, R, 1e-2);
  EXPECT_NEAR(f->prim.radius2, r, 1e-2);
  EXPECT_NEAR(norm(f->prim.point - c), 0, 1e-2);
  EXPECT_NEAR(std::abs(dot(f->prim.axis, axis)), 1, 1e-6);
  EXPECT_LT(f->rms, 5e-4);
}

TEST(FitTorus, RecoversSpindleTorusDome) {
  // A domed screw head: the inner (lemon) sheet of a spindle torus with
  // major 8.25 and minor 54.87 (minor > major), the cap around the axis.
  // Reported with a negative major radius; distance and normal agree.
  const double R = 8.25, r = 54.87;
  const Vec3 c{1, 2, 3};
  const Vec3 axis = normalized(Vec3{0.1, -0.2, 1});
  const Vec3 e1 = normalized(cross(axis, {1, 0, 0})), e2 = cross(axis, e1);
  std::vector<Vec3> pts, nrm;
  for (int i = 0; i < 24; ++i)
    for (int j = 1; j <= 10; ++j) {
      const double uu = 2 * std::numbers::pi * i / 24;
      // Lemon sheet: tube centre on the far side of the axis, at -R.
      const double vv = std::asin(R / r) + 0.3 * j / 10.0;  // from the axis crossing outwards
      const Vec3 radial = e1 * std::cos(uu) + e2 * std::sin(uu);
      const Vec3 n = radial * std::sin(vv) + axis * std::cos(vv);
      pts.push_back(c - radial * R + n * r);
      nrm.push_back(n);
    }
  const auto f = fitTorus(pts, nrm);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->prim.radius, -R, 1e-6 * r);
  EXPECT_NEAR(f->prim.radius2, r, 1e-6 * r);
  EXPECT_LT(f->rms, 1e-9 * r);
  for (size_t i = 0; i < pts.size(); i += 17) {
    EXPECT_NEAR(distanceTo(f->prim, pts[i]), 0, 1e-8 * r);
    EXPECT_NEAR(dot(normalAt(f->prim, pts[i]), nrm[i]), 1, 1e-9);
  }
}

TEST(FitTorus, UndeterminedGivesNullopt) {
  EXPECT_FALSE(fitTorus({{0, 0, 0}}, {{0, 0, 1}}));
  std::vector<Vec3> pts(20, Vec3{1, 2, 3}), nrm(20, Vec3{0, 0, 1});
  EXPECT_FALSE(fitTorus(pts, nrm));
  EXPECT_FALSE(fitTorus(pts, {}));
  EXPECT_THROW(fitTorus(pts, {{0, 0, 1}}), Error);
}

// Vertices exactly on a torus (a fillet band of five rows, as a CAD mesher
// leaves them) with rough normals (the start's axis is off): the steps
// (analytic Jacobian) reach the surface to round-off, so the exact-type
// test of typing can see it.
TEST(FitTorus, ExactBandFitsToRoundOff) {
  std::mt19937 rng(11);
  std::normal_distribution<double> tilt(0, 0.05);
  const double R = 40, r = 2.5;
  const Vec3 c{-3, 7, 12};
  const Vec3 axis = normalized(Vec3{0.3, -0.4, 1});
  const Vec3 e1 = normalized(cross(axis, {1, 0, 0})), e2 = cross(axis, e1);
  std::vector<Vec3> pts, nrm;
  for (int i = 0; i < 90; ++i)
    for (int j = 0; j < 5; ++j) {
      const double uu = 2 * std::numbers::pi * i / 90, vv = 0.5 * std::numbers::pi * j / 4;
      const Vec3 radial = e1 * std::cos(uu) + e2 * std::sin(uu);
      const Vec3 n = radial * std::cos(vv) + axis * std::sin(vv);
      pts.push_back(c + radial * R + n * r);
      nrm.push_back(normalized(n + Vec3{tilt(rng), tilt(rng), tilt(rng)}));
    }
  const auto f = fitTorus(pts, nrm);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->prim.radius, R, 1e-9 * R);
  EXPECT_NEAR(f->prim.radius2, r, 1e-9 * R);
  EXPECT_LT(f->rms, 1e-10 * R);
  EXPECT_LT(f->max_dev, 1e-9 * R);
}

// The torus residual's analytic gradient matches central differences of the
// distance in the fit's own local parameters (perturbTorus), on a ring torus
// and on a spindle torus's inner sheet (R < 0).
TEST(FitTorus, ResidualGradientMatchesDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const double R : {3.0, -0.8}) {
    fit::TorusParams t{{0.1, -0.2, 0.3}, Eigen::Vector3d(0.2, -0.1, 1).normalized(), R, 1.2};
    Eigen::Vector3d fu, fv;
    fit::torusFrame(t.d, fu, fv);
    EXPECT_NEAR(fu.dot(t.d), 0, 1e-15);
    EXPECT_NEAR(fv.dot(t.d), 0, 1e-15);
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d p(3 * u(rng), 3 * u(rng), 2 * u(rng));
      double e;
      Eigen::Matrix<double, 7, 1> J;
      ASSERT_TRUE(fit::torusResidualGradient(t, fu, fv, p, e, J));
      EXPECT_DOUBLE_EQ(e, fit::torusDistance(t, p));
      const double h = 1e-6;
      for (int k = 0; k < 7; ++k) {
        Eigen::Matrix<double, 7, 1> x = Eigen::Matrix<double, 7, 1>::Zero();
        x(k) = h;
        const double plus = fit::torusDistance(fit::perturbTorus(t, x), p);
        x(k) = -h;
        const double minus = fit::torusDistance(fit::perturbTorus(t, x), p);
        EXPECT_NEAR(J(k), (plus - minus) / (2 * h), 1e-7) << "R " << R << " point " << i << " parameter " << k;
      }
    }
  }
  // On the axis the residual has no gradient.
  fit::TorusParams t{{0, 0, 0}, {0, 0, 1}, 3, 1};
  double e;
  Eigen::Matrix<double, 7, 1> J;
  EXPECT_FALSE(fit::torusResidualGradient(t, {1, 0, 0}, {0, 1, 0}, {0, 0, 2}, e, J));
}

// axis_from: the fit starts from that primitive's axis line instead of the
// normal lines' (here each normal tilted by about 15 degrees): from an axis
// a little off, a narrow band of a roll's inner side ends on its torus.
TEST(FitTorus, StartsFromAGivenAxisLine) {
  std::mt19937 rng(5);
  std::normal_distribution<double> tilt(0, 0.25);
  const double R = 14.32, r = 3;
  std::vector<Vec3> pts, nrm;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 4; ++j) {
      const double u = 3.3 * i / 39, v = (20.0 * std::numbers::pi / 180.0) * j / 3;
      const Vec3 radial{std::cos(u), std::sin(u), 0};
      const Vec3 n = radial * -std::cos(v) + Vec3{0, 0, -std::sin(v)};
      pts.push_back(Vec3{0, 0, 61} + radial * R + n * r);
      nrm.push_back(normalized(n + Vec3{tilt(rng), tilt(rng), tilt(rng)}));
    }
  Primitive axis;
  axis.type = SurfaceType::Cone;
  axis.point = {0.05, -0.03, 70};
  axis.axis = normalized(Vec3{0.01, 0.005, 1});
  const auto f = fitTorus(pts, nrm, &axis);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->prim.radius, R, 1e-7 * R);
  EXPECT_NEAR(f->prim.radius2, r, 1e-7 * R);
  EXPECT_LT(f->max_dev, 1e-8 * R);
}
