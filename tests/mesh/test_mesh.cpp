// Mesh basics (src/mesh/mesh.cpp): the box of a set of faces.
#include <gtest/gtest.h>

#include "cadseg/mesh.h"
#include "cadseg/synth.h"

using namespace cadseg;

// A box's faces on one side span that side only; all faces span the box;
// no faces, an empty box.
TEST(MeshBounds, BoxOfSomeFacesIsTheirCorners) {
  const Mesh m = box(4, 3, 2).mesh;
  const Bounds all = bounds(m);
  std::vector<uint32_t> every(m.numFaces()), top;
  for (uint32_t f = 0; f < m.numFaces(); ++f) {
    every[f] = f;
    bool up = true;
    for (int c = 0; c < 3; ++c) up = up && m.corner(f, c).z == all.max.z;
    if (up) top.push_back(f);
  }
  ASSERT_FALSE(top.empty());
  const Bounds b = bounds(m, every);
  EXPECT_EQ(b.min, all.min);
  EXPECT_EQ(b.max, all.max);
  const Bounds t = bounds(m, top);
  EXPECT_FALSE(t.empty);
  EXPECT_EQ(t.min.z, all.max.z);
  EXPECT_EQ(t.max.z, all.max.z);
  EXPECT_DOUBLE_EQ(t.longestEdge(), 4);
  EXPECT_DOUBLE_EQ(t.diagonal(), 5);
  EXPECT_TRUE(bounds(m, {}).empty);
  EXPECT_EQ(bounds(m, {}).diagonal(), 0.0);
}
