// Bodies (src/typing/bodies.cpp): regions split by body and by connected
// piece, on boxes with known shells.
#include <gtest/gtest.h>

#include <set>

#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

TEST(TypingBodies, DuplicatedBoxIsTwoBodiesAndTheRegionSplits) {
  // Two identical copies of a box: every edge is shared by four faces; each
  // copy is a shell of its own.
  Mesh m = box().mesh;
  const size_t nf = m.numFaces();
  for (size_t f = 0; f < nf; ++f) m.triangles.push_back(m.triangles[f]);
  test::PassRig rig(normalized(m), std::vector<int32_t>(2 * nf, 0));
  typing::splitBodies(rig.cx(), *rig.st);
  const typing::State& st = *rig.st;
  EXPECT_EQ(std::set<int32_t>(st.body.begin(), st.body.end()).size(), 2u);
  for (size_t f = 0; f < nf; ++f) {
    EXPECT_NE(st.body[f], st.body[f + nf]) << f;
    EXPECT_EQ(st.body[f], st.body[0]) << f;  // a copy stays whole
  }
  ASSERT_EQ(st.size(), 2);
  EXPECT_EQ(st.origin, (std::vector<int32_t>{0, 0}));
  EXPECT_EQ(st.faces[0].size(), nf);
  EXPECT_EQ(st.faces[1].size(), nf);
}

TEST(TypingBodies, DisconnectedPartsOfARegionBecomeRegions) {
  // Opposite sides of one box given one label: two pieces; the rest unlabelled.
  const Fixture fx = box();
  std::vector<int32_t> labels(fx.mesh.numFaces(), -1);
  const Vec3 n0 = faceNormal(fx.mesh, 0);
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f)
    if (std::abs(std::abs(dot(faceNormal(fx.mesh, f), n0)) - 1) < 1e-12) labels[f] = 3;
  test::PassRig rig(normalized(fx.mesh), labels);
  typing::splitBodies(rig.cx(), *rig.st);
  const typing::State& st = *rig.st;
  EXPECT_EQ(std::set<int32_t>(st.body.begin(), st.body.end()).size(), 1u);
  ASSERT_EQ(st.size(), 2);
  EXPECT_EQ(st.origin, (std::vector<int32_t>{3, 3}));
  EXPECT_EQ(st.faces[0].size(), 2u);
  EXPECT_EQ(st.faces[1].size(), 2u);
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f) EXPECT_EQ(st.rof[f] >= 0, labels[f] >= 0);
}
