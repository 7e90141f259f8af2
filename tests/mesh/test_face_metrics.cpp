// The per-face metrics table equals the per-face functions to the bit.
#include <gtest/gtest.h>

#include "cadseg/face_metrics.h"

namespace cadseg {
namespace {

TEST(FaceMetrics, MatchesPerFaceFunctionsExactly) {
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 3}, {1e-9, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 4, 4}};  // the last has zero area
  const FaceMetrics fm = faceMetrics(m);
  ASSERT_EQ(fm.size(), 3u);
  for (size_t f = 0; f < 3; ++f) {
    EXPECT_EQ(fm.normal[f], faceNormal(m, f));
    EXPECT_EQ(fm.area[f], faceArea(m, f));
    EXPECT_EQ(fm.centroid(f), faceCentroid(m, f));
  }
  EXPECT_EQ(fm.normal[0], (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(fm.area[0], 1.0);
  EXPECT_EQ(fm.normal[2], Vec3{});  // zero-area face: zero normal, never NaN
  // Edge 0 runs corner 0 -> 1, edge 1 corner 1 -> 2, edge 2 corner 2 -> 0.
  EXPECT_DOUBLE_EQ(fm.edge2(0)[0], 4.0);
  EXPECT_DOUBLE_EQ(fm.edge2(0)[1], 5.0);
  EXPECT_DOUBLE_EQ(fm.edge2(0)[2], 1.0);
}

TEST(FaceMetrics, EmptyMesh) { EXPECT_EQ(faceMetrics(Mesh{}).size(), 0u); }

}  // namespace
}  // namespace cadseg
