// Re-segmentation of freeform regions (src/typing/resegment.cpp): the
// pieces a Resegment callback returns, then the connected leftovers; and §4
// carving a box given as one region.
#include <gtest/gtest.h>


#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

TEST(TypingResegment, PiecesThenLeftoversByFirstFace) {
  const Fixture fx = box();
  const Mesh s = normalized(fx.mesh);
  const std::vector<uint32_t> all = test::allFaces(s);
  // A callback that finds only GT segment 2 (as piece id 7: ids need not be dense).
  size_t calls = 0;
  const Resegment seg2 = [&](const Mesh& sub, const Adjacency&) {
    ++calls;
    EXPECT_EQ(sub.numFaces(), all.size());
    std::vector<int32_t> out(sub.numFaces(), -1);
    for (size_t i = 0; i < out.size(); ++i)
      if (fx.segment[all[i]] == 2) out[i] = 7;
    return out;
  };
  const auto pieces = typing::resegmentPieces(s, all, seg2);
  EXPECT_EQ(calls, 1u);
  ASSERT_EQ(pieces.size(), 2u);  // segment 2, and the other five sides (connected)
  size_t total = 0;
  for (const auto& pc : pieces) {
    EXPECT_TRUE(std::is_sorted(pc.begin(), pc.end()));
    total += pc.size();
  }
  EXPECT_EQ(total, all.size());
  EXPECT_LT(pieces[0].front(), pieces[1].front());
  const auto& p2 = fx.segment[pieces[0].front()] == 2 ? pieces[0] : pieces[1];
  EXPECT_EQ(p2.size(), 2u);
  for (uint32_t f : p2) EXPECT_EQ(fx.segment[f], 2);
}

TEST(TypingResegment, FreeformBoxSplitsIntoItsSixPlanes) {
  const Fixture fx = box();
  test::PassRig rig(normalized(fx.mesh), std::vector<int32_t>(fx.mesh.numFaces(), 0));
  rig.typeAll();
  ASSERT_EQ(rig.st->typed[0].type, SurfaceType::Freeform);
  typing::resegmentFreeform(rig.cx(), *rig.st);
  ASSERT_EQ(rig.st->size(), 6);
  for (int32_t r = 0; r < 6; ++r) {
    EXPECT_EQ(rig.st->typed[r].type, SurfaceType::Plane);
    EXPECT_EQ(rig.st->faces[r].size(), 2u);
  }
  // A callback that finds nothing leaves the region whole.
  test::PassRig none(normalized(fx.mesh), std::vector<int32_t>(fx.mesh.numFaces(), 0));
  none.typeAll();
  none.resegment = [](const Mesh& sub, const Adjacency&) { return std::vector<int32_t>(sub.numFaces(), -1); };
  typing::resegmentFreeform(none.cx(), *none.st);
  EXPECT_EQ(none.st->size(), 1);
}
