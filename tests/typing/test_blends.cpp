// Blend growing (src/typing/blends.cpp): a sphere given as one freeform
// region grows back whole; developable regions (a box) seed nothing.
#include <gtest/gtest.h>


#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

using test::allFaces;

TEST(TypingBlends, SphereGrowsWholeFromOneSeed) {
  Normalization nz;
  test::PassRig rig(normalized(sphere(10).mesh, &nz), {});
  const auto pieces = typing::blendPieces(rig.cx(), allFaces(rig.s));
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0], allFaces(rig.s));
  const Region r = rig.cx().type(pieces[0]);
  EXPECT_EQ(r.type, SurfaceType::Sphere);
  EXPECT_NEAR(r.fit.radius, 10 * nz.scale, 1e-6);
}

TEST(TypingBlends, SphereTooLargeForABlendIsNotGrown) {
  // The scaled sphere's radius is about 0.5; a spindle torus of that minor
  // radius fits it too.
  TypingParams p;
  p.blend_max_sphere_radius = 0.4;
  p.blend_max_torus_radius = 0.4;
  test::PassRig rig(normalized(sphere(10).mesh), {}, p);
  EXPECT_TRUE(typing::blendPieces(rig.cx(), allFaces(rig.s)).empty());
}

TEST(TypingBlends, DevelopableBoxSeedsNothing) {
  test::PassRig rig(normalized(box().mesh), {});
  EXPECT_TRUE(typing::blendPieces(rig.cx(), allFaces(rig.s)).empty());
}
