// Exact surfaces claiming their faces (src/typing/claim_exact.cpp): a
// cylinder exact to CAD precision takes back the two columns a looser
// neighbour holds, but not the chord flat beside them whose corners lie on
// the cylinder too.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_builder.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

// A cylinder (radius 1, height 2, axis z) of 48 columns of 6.25 degrees and
// 4 rows over 300 degrees, closed by a flat (one column of 4 rows, its
// corners on the cylinder) over the last 60. Labels: columns 0-45 region
// 0; columns 46-47 and the flat region 1. flat_faces: the flat's faces.
Mesh cylinderWithFlat(std::vector<int32_t>& labels, std::vector<uint32_t>& flat_faces) {
  test::MeshBuilder b;
  const int kCols = 48, kRows = 4;
  auto at = [](double deg, int row) {
    const double t = deg * M_PI / 180.0;
    return Vec3{std::cos(t), std::sin(t), 2.0 * row / kRows};
  };
  for (int j = 0; j <= kCols; ++j) {
    const bool flat = j == kCols;
    const double t0 = 6.25 * j, t1 = flat ? 360.0 : 6.25 * (j + 1);
    for (int i = 0; i < kRows; ++i) {
      if (flat) flat_faces.push_back(uint32_t(b.mesh.triangles.size())), flat_faces.push_back(flat_faces.back() + 1);
      b.quad(at(t0, i), at(t1, i), at(t1, i + 1), at(t0, i + 1));
      labels.push_back(j < kCols - 2 ? 0 : 1);
      labels.push_back(j < kCols - 2 ? 0 : 1);
    }
  }
  return b.mesh;
}

// The final regions before and after the pass.
std::vector<Region> claimed(const Mesh& m, const std::vector<int32_t>& labels, std::vector<Region>& before) {
  test::PassRig rig(normalized(m), labels);
  rig.typeAll();
  before = rig.mergeWith(+[](const typing::Context&, typing::State&) {});
  typing::claimExact(rig.cx(), *rig.st);
  return rig.st->result;
}

}  // namespace

TEST(TypingClaimExact, ExactCylinderTakesItsColumnsButNotTheFlat) {
  std::vector<int32_t> labels;
  std::vector<uint32_t> flat;
  const Mesh m = cylinderWithFlat(labels, flat);
  std::vector<Region> before;
  const auto rs = claimed(m, labels, before);
  // The case: the cylinder's part exact, its neighbour not a cylinder.
  ASSERT_EQ(before.size(), 2u);
  ASSERT_EQ(before[0].type, SurfaceType::Cylinder);
  ASSERT_LE(before[0].rms, TypingParams{}.exact_type_tol);
  ASSERT_NE(before[1].type, SurfaceType::Cylinder);
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(rs[0].type, SurfaceType::Cylinder);
  EXPECT_EQ(rs[0].faces.size(), 48u * 4 * 2);
  EXPECT_LE(rs[0].rms, TypingParams{}.exact_type_tol);
  EXPECT_EQ(rs[1].faces, flat);
  EXPECT_EQ(rs[1].type, SurfaceType::Plane);
}
