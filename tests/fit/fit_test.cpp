// Primitive fits (src/fit/fit.cpp) and distances (primitive.cpp) on exact
// synthetic points, with and without noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cadseg/fit.h"

using namespace cadseg;

namespace {

void frame(const Vec3& a, Vec3& e1, Vec3& e2) {
  const Vec3 t = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  e1 = normalized(cross(a, t));
  e2 = cross(a, e1);
}

// Points on a cylinder / cone patch spanning `span` radians, with normals.
void cylinderPoints(const Vec3& c, const Vec3& a, double r, double len, double span, double noise,
                    std::vector<Vec3>& p, std::vector<Vec3>& n, uint64_t seed = 7) {
  std::mt19937_64 g(seed);
  auto u = [&] { return double(g() >> 11) / double(1ull << 53); };
  Vec3 e1, e2;
  frame(a, e1, e2);
  for (int i = 0; i < 400; ++i) {
    const double t = span * u(), h = len * u();
    const Vec3 rad = e1 * std::cos(t) + e2 * std::sin(t);
    p.push_back(c + a * h + rad * (r + noise * (2 * u() - 1)));
    n.push_back(rad);
  }
}

void conePoints(const Vec3& apex, const Vec3& a, double half, double h0, double h1, double noise,
                std::vector<Vec3>& p, std::vector<Vec3>& n) {
  std::mt19937_64 g(11);
  auto u = [&] { return double(g() >> 11) / double(1ull << 53); };
  Vec3 e1, e2;
  frame(a, e1, e2);
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * M_PI * u(), h = h0 + (h1 - h0) * u();
    const Vec3 rad = e1 * std::cos(t) + e2 * std::sin(t);
    const Vec3 nn = normalized(rad * std::cos(half) - a * std::sin(half));
    p.push_back(apex + a * h + rad * (h * std::tan(half)) + nn * (noise * (2 * u() - 1)));
    n.push_back(nn);
  }
}

}  // namespace

TEST(Primitive, NamesRoundTrip) {
  for (SurfaceType t : {SurfaceType::Plane, SurfaceType::Cylinder, SurfaceType::Cone, SurfaceType::Sphere,
                        SurfaceType::Torus, SurfaceType::Freeform})
    EXPECT_EQ(parseSurfaceType(toString(t)), t);
  EXPECT_FALSE(parseSurfaceType("blob").has_value());
}

TEST(Primitive, Distances) {
  Primitive pl{SurfaceType::Plane, {}, {0, 0, 1}, 0, 0, 0, 2.0};
  EXPECT_NEAR(distanceTo(pl, {5, 1, 3}), 1.0, 1e-15);
  Primitive cy{SurfaceType::Cylinder, {1, 0, 0}, {0, 0, 1}, 2.0, 0, 0, 0};
  EXPECT_NEAR(distanceTo(cy, {1, 3, 7}), 1.0, 1e-15);
  EXPECT_NEAR(dot(normalAt(cy, {1, 3, 7}), Vec3{0, 1, 0}), 1.0, 1e-15);
  Primitive co{SurfaceType::Cone, {0, 0, 0}, {0, 0, 1}, 0, 0, M_PI / 4, 0};
  EXPECT_NEAR(distanceTo(co, {1, 0, 1}), 0.0, 1e-15);
  EXPECT_NEAR(distanceTo(co, {0, 0, -2}), 2.0, 1e-15);  // behind the apex
  EXPECT_NEAR(distanceTo(co, {2, 0, 0}), std::sqrt(2.0), 1e-12);
  Primitive sp{SurfaceType::Sphere, {0, 0, 1}, {}, 1.0, 0, 0, 0};
  EXPECT_NEAR(distanceTo(sp, {0, 0, 3}), 1.0, 1e-15);
  Primitive to{SurfaceType::Torus, {0, 0, 0}, {0, 0, 1}, 3.0, 1.0, 0, 0};
  EXPECT_NEAR(distanceTo(to, {4, 0, 0}), 0.0, 1e-15);
  EXPECT_NEAR(distanceTo(to, {3, 0, 2}), 1.0, 1e-15);
  EXPECT_NEAR(std::fabs(normalAt(to, {3, 0, 2}).z), 1.0, 1e-15);
}

TEST(Fit, PlaneExactAndDegenerate) {
  std::vector<Vec3> p = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  auto f = fitPlane(p);
  ASSERT_TRUE(f);
  EXPECT_NEAR(std::fabs(f->prim.axis.z), 1.0, 1e-12);
  EXPECT_NEAR(f->prim.offset * f->prim.axis.z, 1.0, 1e-12);
  EXPECT_LT(f->rms, 1e-12);
  EXPECT_FALSE(fitPlane({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}));
  EXPECT_FALSE(fitPlane({{0, 0, 0}, {1, 1, 1}}));
}

TEST(Fit, CylinderExactNoisyPartial) {
  const Vec3 a = normalized(Vec3{1, 2, 3}), c{0.3, -0.2, 0.5};
  for (double noise : {0.0, 1e-4}) {
    for (double span : {2 * M_PI, M_PI / 3}) {
      std::vector<Vec3> p, n;
      cylinderPoints(c, a, 0.25, 1.0, span, noise, p, n);
      auto f = fitCylinder(p, n);
      ASSERT_TRUE(f) << noise << " " << span;
      EXPECT_NEAR(f->prim.radius, 0.25, 1e-9 + 5 * noise);
      EXPECT_GT(std::fabs(dot(f->prim.axis, a)), 1 - 1e-8 - 100 * noise);
      const Vec3 d = f->prim.point - c;
      EXPECT_LT(norm(d - a * dot(d, a)), 1e-8 + 20 * noise);
      EXPECT_LT(f->rms, 1e-9 + noise);
    }
  }
  // Without normals the principal directions are tried.
  std::vector<Vec3> p, n;
  cylinderPoints(c, a, 0.25, 2.0, 2 * M_PI, 0, p, n);
  auto f = fitCylinder(p, {});
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->prim.radius, 0.25, 1e-7);
  // Degenerate input.
  EXPECT_FALSE(fitCylinder({{0, 0, 0}, {1, 0, 0}}, {}));
  std::vector<Vec3> same(10, Vec3{1, 1, 1});
  auto g = fitCylinder(same, {});
  if (g) { EXPECT_TRUE(std::isfinite(g->rms) && std::isfinite(g->prim.radius)); }
}

TEST(Fit, ConeExactNoisyAndSmallAngle) {
  const Vec3 a = normalized(Vec3{-1, 0.5, 2}), apex{0.1, 0.2, -0.3};
  for (double half_deg : {45.0, 20.0, 1.5, 0.5}) {
    for (double noise : {0.0, 1e-5}) {
      const double half = half_deg * M_PI / 180;
      std::vector<Vec3> p, n;
      // Keep radii around 0.2 whatever the angle.
      const double h0 = 0.2 / std::tan(half), h1 = h0 + 0.3;
      conePoints(apex, a, half, h0, h1, noise, p, n);
      auto f = fitCone(p, n);
      ASSERT_TRUE(f) << half_deg;
      EXPECT_NEAR(f->prim.angle * 180 / M_PI, half_deg, 1e-6 + 2e3 * noise) << half_deg;
      EXPECT_GT(dot(f->prim.axis, a), 1 - 1e-8 - 1e3 * noise) << half_deg;
      EXPECT_LT(f->rms, 1e-9 + noise);
      if (half_deg >= 20) { EXPECT_LT(norm(f->prim.point - apex), 1e-6 + 1e3 * noise); }
    }
  }
  // A cylinder fitted as a cone: never NaN.
  std::vector<Vec3> p, n;
  cylinderPoints({0, 0, 0}, {0, 0, 1}, 1.0, 1.0, 2 * M_PI, 0, p, n);
  auto f = fitCone(p, n);
  if (f) {
    EXPECT_TRUE(std::isfinite(f->rms));
    EXPECT_TRUE(std::isfinite(f->prim.angle));
  }
}

TEST(Fit, EvaluateFit) {
  Primitive pl{SurfaceType::Plane, {}, {0, 0, 1}, 0, 0, 0, 0};
  auto r = evaluateFit(pl, {{0, 0, 1}, {0, 0, -1}, {0, 0, 0}, {0, 0, 0}});
  EXPECT_NEAR(r.rms, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(r.max_dev, 1.0, 1e-15);
  EXPECT_EQ(evaluateFit(pl, {}).rms, 0.0);
}
