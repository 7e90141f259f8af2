// Facet chains (src/typing/facet_chains.cpp): the 2-triangle sides of a
// 32-gon prism (11.25 degree turns) chain into one region, refitted as the
// circumscribed cylinder; an octagonal prism's 45 degree turns do not chain.
#include <gtest/gtest.h>

#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

std::vector<Region> chainSides(const Fixture& fx, const TypingParams& p) {
  test::PassRig rig(normalized(fx.mesh), fx.segment, p);
  rig.typeAll();
  return rig.mergeWith(typing::chainFacets);
}

}  // namespace

TEST(TypingFacetChains, FinePrismSidesBecomeOneCylinder) {
  const Fixture fx = prism(32, 20, 30);
  ASSERT_EQ(fx.numSegments(), 34u);
  const auto rs = chainSides(fx, {});
  ASSERT_EQ(rs.size(), 3u);
  size_t cylinders = 0;
  for (const Region& r : rs)
    if (r.type == SurfaceType::Cylinder) {
      ++cylinders;
      EXPECT_EQ(r.faces.size(), 64u);
    } else {
      EXPECT_EQ(r.type, SurfaceType::Plane);
    }
  EXPECT_EQ(cylinders, 1u);
  TypingParams one;
  one.facet_max_faces = 1;  // the sides have two faces: no facets
  EXPECT_EQ(chainSides(fx, one).size(), 34u);
}

TEST(TypingFacetChains, CoarsePrismSidesStayPlanes) {
  EXPECT_EQ(chainSides(prism(8, 20, 30), {}).size(), 10u);
}
