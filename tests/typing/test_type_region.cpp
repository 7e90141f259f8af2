// Per-region typing (src/typing/type_region.cpp): the faces of each analytic
// surface type as it, with its exact radius (scaled frame).
#include <gtest/gtest.h>

#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

TEST(TypingTypeRegion, EachSegmentOfACylinderTypesAsItself) {
  const Fixture fx = cylinder(20, 40, 64);
  const Mesh s = normalized(fx.mesh);
  const FaceMetrics fm = faceMetrics(s);
  for (size_t g = 0; g < fx.numSegments(); ++g) {
    std::vector<uint32_t> faces;
    for (uint32_t f = 0; f < s.numFaces(); ++f)
      if (fx.segment[f] == int32_t(g)) faces.push_back(f);
    const Region r = typeFaces(s, fm, faces, {});
    EXPECT_EQ(r.type, fx.segment_prim[g].type) << g;
    EXPECT_EQ(r.faces, faces);
    if (r.type == SurfaceType::Cylinder) { EXPECT_NEAR(r.fit.radius, 0.5, 1e-6); }
  }
}

TEST(TypingTypeRegion, BoxAsOneRegionIsFreeformAndASideIsAPlane) {
  const Fixture fx = box();
  const Mesh s = normalized(fx.mesh);
  const FaceMetrics fm = faceMetrics(s);
  std::vector<uint32_t> all(s.numFaces()), side;
  for (uint32_t f = 0; f < s.numFaces(); ++f) {
    all[f] = f;
    if (fx.segment[f] == 0) side.push_back(f);
  }
  EXPECT_EQ(typeFaces(s, fm, all, {}).type, SurfaceType::Freeform);
  const Region r = typeFaces(s, fm, side, {});
  EXPECT_EQ(r.type, SurfaceType::Plane);
  EXPECT_NEAR(r.area, fx.segment_area[0] / (40.0 * 40.0), 1e-12);
}

// A narrow strip across a finely meshed torus's tube fits a cylinder within
// fit_rel_tol; its vertices lie on the torus exactly, so it types as the torus
// (exact_type_tol), and as the cylinder with that rule off.
TEST(TypingTypeRegion, FineTorusStripTypesAsTheTorusItLiesOnExactly) {
  const Fixture fx = torus(30, 10, 0.3);
  const Mesh s = normalized(fx.mesh);
  const FaceMetrics fm = faceMetrics(s);
  std::vector<uint32_t> strip;
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f) {
    const Vec3 c = (fx.mesh.corner(f, 0) + fx.mesh.corner(f, 1) + fx.mesh.corner(f, 2)) / 3.0;
    if (std::fabs(std::atan2(c.y, c.x)) < 1.0 * M_PI / 180.0) strip.push_back(f);
  }
  ASSERT_GT(strip.size(), 200u);
  const Region exact = typeFaces(s, fm, strip, {});
  EXPECT_EQ(exact.type, SurfaceType::Torus);
  TypingParams off;
  off.exact_type_tol = 0;
  EXPECT_EQ(typeFaces(s, fm, strip, off).type, SurfaceType::Cylinder);
}
