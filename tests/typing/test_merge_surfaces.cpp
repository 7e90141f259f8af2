// Same-surface merging (src/typing/merge_surfaces.cpp) and the final refit
// (src/typing/refit.cpp): the two half faces of a closed cylinder merge into
// one cylinder; its caps stay planes.
#include <gtest/gtest.h>

#include <set>

#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

// Regions after the merge (B-rep faces given as regions).
std::vector<Region> mergeBrepFaces(const Fixture& fx, const TypingParams& p) {
  std::vector<int32_t> labels(fx.brep_face.begin(), fx.brep_face.end());
  test::PassRig rig(normalized(fx.mesh), labels, p);
  rig.typeAll();
  const std::vector<Region> rs = rig.mergeWith(typing::mergeSurfaces);
  // Numbered by first face.
  for (size_t i = 0; i < rs.size(); ++i) {
    EXPECT_EQ(rig.st->result[i].id, i);
    EXPECT_EQ(rig.st->rof[rig.st->result[i].faces[0]], int32_t(i));
    if (i > 0) { EXPECT_LT(rig.st->result[i - 1].faces[0], rig.st->result[i].faces[0]); }
  }
  return rs;
}

}  // namespace

TEST(TypingMergeSurfaces, CylinderHalvesMergeIntoOneCylinder) {
  const Fixture fx = cylinder(20, 40, 64);
  ASSERT_EQ(std::set<uint32_t>(fx.brep_face.begin(), fx.brep_face.end()).size(), 4u);
  const auto rs = mergeBrepFaces(fx, {});
  ASSERT_EQ(rs.size(), 3u);
  std::multiset<SurfaceType> t;
  for (const Region& r : rs) t.insert(r.type);
  EXPECT_EQ(t, (std::multiset<SurfaceType>{SurfaceType::Plane, SurfaceType::Plane, SurfaceType::Cylinder}));
  for (const Region& r : rs)
    if (r.type == SurfaceType::Cylinder) {
      EXPECT_EQ(r.faces.size(), 128u);
      EXPECT_NEAR(r.fit.radius, 0.5, 1e-6);
    }
  TypingParams none;
  none.merge_rounds = 0;
  EXPECT_EQ(mergeBrepFaces(fx, none).size(), 4u);
}

TEST(TypingMergeSurfaces, PlanesAtAnEdgeStayApart) {
  const Fixture fx = box();
  EXPECT_EQ(mergeBrepFaces(fx, {}).size(), 6u);
}
