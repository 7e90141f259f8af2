// Region-boundary chains and corners on the box fixture.
#include <gtest/gtest.h>

#include "brep/internal.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"

using namespace cadseg;

TEST(BrepTopology, BoxHasTwelveChainsBetweenEightCorners) {
  const Fixture fx = box(40, 30, 20);
  std::vector<int32_t> region(fx.segment.begin(), fx.segment.end());
  const brep::Topology t = brep::buildTopology(fx.mesh, region, 6);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.chains.size(), 12u);
  size_t corners = 0;
  for (uint8_t c : t.corner) corners += c;
  EXPECT_EQ(corners, 8u);
  for (const brep::Chain& ch : t.chains) {
    EXPECT_EQ(ch.verts.size(), 2u);
    EXPECT_LT(ch.left, ch.right);
    EXPECT_FALSE(ch.closed);
  }
}

TEST(BrepTopology, CylinderCapsAreClosedLoops) {
  const Fixture fx = cylinder(20, 40, 64);
  std::vector<int32_t> region(fx.segment.begin(), fx.segment.end());
  const brep::Topology t = brep::buildTopology(fx.mesh, region, 3);
  ASSERT_EQ(t.chains.size(), 2u);
  for (const brep::Chain& ch : t.chains) {
    EXPECT_TRUE(ch.closed);
    EXPECT_EQ(ch.verts.size(), 65u);
  }
}

TEST(BrepProject, CornerOfThreePlanesAndAPointOnPlaneAndCylinder) {
  Primitive px{SurfaceType::Plane, {}, {1, 0, 0}, 0, 0, 0, 2.0};
  Primitive py{SurfaceType::Plane, {}, {0, 1, 0}, 0, 0, 0, 3.0};
  Primitive pz{SurfaceType::Plane, {}, {0, 0, 1}, 0, 0, 0, -1.0};
  const Vec3 c = brep::projectOnto({&px, &py, &pz}, {2.3, 2.6, -0.8}, 20, 1e-3);
  EXPECT_NEAR(c.x, 2, 1e-12);
  EXPECT_NEAR(c.y, 3, 1e-12);
  EXPECT_NEAR(c.z, -1, 1e-12);
  Primitive cyl{SurfaceType::Cylinder, {0, 0, 0}, {0, 0, 1}, 5, 0, 0, 0};
  const Vec3 q = brep::projectOnto({&cyl, &pz}, {4.9, 0.3, -0.9}, 20, 1e-3);
  EXPECT_NEAR(std::hypot(q.x, q.y), 5, 1e-10);
  EXPECT_NEAR(q.z, -1, 1e-10);
}
