// Vertex samples and tolerances of typing (src/typing/sample.cpp) on a box.
#include <gtest/gtest.h>

#include <cmath>

#include "cadseg/synth.h"
#include "typing/sample.h"
#include "typing/typing_util.h"

using namespace cadseg;
using namespace cadseg::typing;

TEST(TypingSample, BoxSampleHasItsEightCornersAreaAndDiagonal) {
  const Mesh s = normalized(box(40, 30, 20).mesh);
  const FaceMetrics fm = faceMetrics(s);
  const std::vector<uint32_t> all = test::allFaces(s);
  const Sample smp = sampleFaces(s, fm, all);
  EXPECT_EQ(smp.pts.size(), 8u);
  EXPECT_NEAR(smp.area, 2 * (1.0 * 0.75 + 1.0 * 0.5 + 0.75 * 0.5), 1e-12);
  EXPECT_NEAR(smp.size, std::sqrt(1.0 + 0.5625 + 0.25), 1e-12);
  for (const Vec3& n : smp.nrm) EXPECT_NEAR(norm(n), 1.0, 1e-12);
  // A corner's area-weighted normal points out along the diagonal's octant.
  for (size_t i = 0; i < smp.pts.size(); ++i) {
    const Vec3 out = smp.pts[i] - Vec3{0.5, 0.375, 0.25};
    EXPECT_GT(dot(out, smp.nrm[i]), 0);
  }
  EXPECT_EQ(sampleFaces(s, fm, {}).pts.size(), 0u);
  EXPECT_EQ(sampleFaces(s, fm, {}).size, 0.0);
}

TEST(TypingSample, TolerancesTakeTheLargerOfFloorAndRelative) {
  TypingParams p;
  p.fit_abs_tol = 1e-5;
  p.fit_rel_tol = 3e-4;
  EXPECT_DOUBLE_EQ(tolerance(p, 1.0), 3e-4);
  EXPECT_DOUBLE_EQ(tolerance(p, 0.01), 1e-5);
  p.exact_abs_tol = 1e-7;
  p.row_fit_rel_tol = 1e-5;
  EXPECT_DOUBLE_EQ(exactTolerance(p, 1.0), 1e-5);
  EXPECT_DOUBLE_EQ(exactTolerance(p, 1e-3), 1e-7);
  EXPECT_EQ(minPoints(SurfaceType::Plane), 3u);
  EXPECT_EQ(minPoints(SurfaceType::Torus), 10u);
  EXPECT_EQ(minPoints(SurfaceType::Freeform), 0u);
}

// The side of a cylinder cut into rows: its vertices lie on rows + 1 circles
// of n; the two rims and the circle next to each are not deep.
TEST(TypingSample, DeepInteriorVerticesOfACylinderSideAreItsMiddleCircles) {
  for (int rows : {2, 3, 4, 6}) {
    const Fixture fx = cylinder(20, 40, 32, rows);
    std::vector<uint32_t> side;
    for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f)
      if (fx.segment_prim[fx.segment[f]].type == SurfaceType::Cylinder) side.push_back(f);
    EXPECT_EQ(deepInteriorVertices(fx.mesh, side), size_t(32 * std::max(0, rows - 3))) << rows;
  }
  // A closed surface has no rim: every vertex is deep.
  const Mesh b = box().mesh;
  const std::vector<uint32_t> all = test::allFaces(b);
  EXPECT_EQ(deepInteriorVertices(b, all), 8u);
  EXPECT_EQ(deepInteriorVertices(b, {}), 0u);
}

// The order-free tests' shortcut agrees with the sample: the same largest
// distance and box diagonal, and a stop beyond the limit says "beyond".
TEST(TypingSample, MaxDeviationAndBoxDiagonalAgreeWithTheSample) {
  const Fixture fx = cylinder(20, 40, 32, 4);
  const FaceMetrics fm = faceMetrics(fx.mesh);
  std::vector<uint32_t> side;
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f)
    if (fx.segment_prim[fx.segment[f]].type == SurfaceType::Cylinder) side.push_back(f);
  const Sample smp = sampleFaces(fx.mesh, fm, side);
  EXPECT_EQ(bounds(fx.mesh, side).diagonal(), smp.size);
  // A cylinder of radius 21 on the same axis: every vertex is 1 off it.
  Primitive off;
  off.type = SurfaceType::Cylinder;
  off.point = {0, 0, 0};
  off.axis = {0, 0, 1};
  off.radius = 21;
  const double full = evaluateFit(off, smp.pts).max_dev;
  EXPECT_NEAR(full, 1.0, 1e-9);
  EXPECT_EQ(maxDeviation(fx.mesh, side, off, 10.0), full);
  EXPECT_GT(maxDeviation(fx.mesh, side, off, 0.5), 0.5);
  EXPECT_EQ(maxDeviation(fx.mesh, {}, off, 0.5), 0.0);
}
