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
