#include <gtest/gtest.h>

#include "cadseg/error.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

using test::soup;

TEST(Weld, ExactMatchRecoversSharedVertices) {
  WeldResult w = weld(soup(test::unitCube()));
  EXPECT_EQ(w.mesh.numVertices(), 8u);
  EXPECT_EQ(w.mesh.numFaces(), 12u);
  // Numbered by first use; the first triangle keeps ids 0, 1, 2.
  EXPECT_EQ(w.mesh.triangles[0], (Tri{0, 1, 2}));
}

TEST(Weld, NegativeZeroIsZero) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(weld(m).mesh.numVertices(), 4u);
}

TEST(Weld, ExactDoesNotMergeNearbyButToleranceDoes) {
  Mesh m = soup(test::unitCube());
  m.positions[5].x += 1e-7;
  EXPECT_EQ(weld(m).mesh.numVertices(), 9u);
  WeldParams p;
  p.tolerance = 1e-6;
  EXPECT_EQ(weld(m, p).mesh.numVertices(), 8u);
  p.tolerance = -1;
  EXPECT_THROW(weld(m, p), Error);
}

TEST(Weld, UnusedVerticesAreDropped) {
  Mesh m = test::unitSquare();
  m.positions.push_back({5, 5, 5});
  WeldResult w = weld(m);
  EXPECT_EQ(w.mesh.numVertices(), 4u);
  EXPECT_EQ(w.vertex_map[4], kNoVertex);
}
