// fit/basis.h: the perpendicular pair is orthonormal, right-handed and
// axis-aligned for axis-aligned input.
#include <gtest/gtest.h>

#include <cmath>

#include "fit/basis.h"

namespace cadseg {
namespace {

TEST(Basis, OrthonormalRightHandedForManyDirections) {
  for (int i = 0; i < 200; ++i) {
    const double t = 0.37 * i, s = 0.11 * i;
    const Vec3 a = normalized({std::cos(t) * std::sin(s + 0.1), std::sin(t) * std::sin(s + 0.1), std::cos(s + 0.1)});
    const fit::PerpendicularPair b = fit::perpendicularPair(a);
    EXPECT_NEAR(norm(b.e1), 1.0, 1e-15);
    EXPECT_NEAR(norm(b.e2), 1.0, 1e-15);
    EXPECT_NEAR(dot(a, b.e1), 0.0, 1e-15);
    EXPECT_NEAR(dot(a, b.e2), 0.0, 1e-15);
    EXPECT_NEAR(dot(b.e1, b.e2), 0.0, 1e-15);
    EXPECT_GT(dot(cross(a, b.e1), b.e2), 0.999999);  // right-handed
  }
}

TEST(Basis, AxisAlignedGivesExactAxes) {
  const fit::PerpendicularPair z = fit::perpendicularPair({0, 0, 1});
  EXPECT_EQ(z.e1, (Vec3{0, 1, 0}));
  EXPECT_EQ(z.e2, (Vec3{-1, 0, 0}));
  const fit::PerpendicularPair x = fit::perpendicularPair({1, 0, 0});  // |a.x| >= 0.9: the y axis helper
  EXPECT_EQ(x.e1, (Vec3{0, 0, 1}));
  EXPECT_EQ(x.e2, (Vec3{0, -1, 0}));
  const fit::PerpendicularPair zero = fit::perpendicularPair({0, 0, 0});
  EXPECT_EQ(zero.e1, (Vec3{}));
  EXPECT_EQ(zero.e2, (Vec3{}));
}

}  // namespace
}  // namespace cadseg
