// Tiny regions (src/typing/tiny.cpp): a 2-face region straddling a rim of a
// closed cylinder gives each face to the surface that holds it.
#include <gtest/gtest.h>

#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

TEST(TypingTiny, StraddlingPairGoesBackToBothSurfaces) {
  const Fixture fx = cylinder(20, 40, 64);
  const Mesh s = normalized(fx.mesh);
  const Adjacency adj = buildAdjacency(s);
  // Face 0 and a neighbour of another segment form one region.
  uint32_t fb = kNone;
  adj.forEachNeighbour(0, [&](uint32_t g, uint32_t, uint32_t) {
    if (fb == kNone && fx.segment[g] != fx.segment[0]) fb = g;
  });
  ASSERT_NE(fb, kNone);
  std::vector<int32_t> labels(fx.segment.begin(), fx.segment.end());
  labels[0] = labels[fb] = int32_t(fx.numSegments());
  auto run = [&](uint32_t tiny) {
    TypingParams p;
    p.tiny_region_faces = tiny;
    test::PassRig rig(s, labels, p);
    rig.typeAll();
    const int32_t pair = rig.st->rof[0];
    EXPECT_EQ(rig.st->faces[pair].size(), 2u);
    if (tiny > 0) typing::dissolveTiny(rig.cx(), *rig.st);
    bool gt = true;  // the partition is the ground truth's
    for (size_t f = 0; f < s.numFaces(); ++f)
      for (size_t g = f + 1; g < s.numFaces(); ++g)
        gt &= (rig.st->rof[f] == rig.st->rof[g]) == (fx.segment[f] == fx.segment[g]);
    return std::pair{gt, rig.st->faces[pair].size()};
  };
  EXPECT_EQ(run(TypingParams{}.tiny_region_faces), std::pair(true, size_t(0)));
  EXPECT_EQ(run(1), std::pair(false, size_t(2)));  // a 2-face region is not tiny at 1
}
