// Tiny regions with no surface of their own (src/typing/absorb_tiny.cpp):
// on a freeform sheet, a single triangle (typed plane: any triangle is
// planar) and a four-face piece typed freeform join the sheet; a two-face
// planar piece on a flat land beside it, and the same single triangle with
// the pass disabled, stay apart.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_builder.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

// A 16 x 16 grid of a doubly curved sheet z = 0.08 sin(5x) cos(4y) on
// [0, 1] x [0, 1], two triangles per cell, then a flat land x in [1, 1.25]
// at the sheet's edge height, as one row of two-triangle cells.
Mesh sheetWithLand() {
  test::MeshBuilder B;
  auto z = [](double x, double y) { return 0.08 * std::sin(5 * x) * std::cos(4 * y); };
  const int n = 16;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = double(i) / n, x1 = double(i + 1) / n, y0 = double(j) / n, y1 = double(j + 1) / n;
      B.quad({x0, y0, z(x0, y0)}, {x1, y0, z(x1, y0)}, {x1, y1, z(x1, y1)}, {x0, y1, z(x0, y1)});
    }
  return B.mesh;
}

// Labels: every face region 0 but the listed ones, each list its own region.
std::vector<int32_t> labels(size_t faces, const std::vector<std::vector<uint32_t>>& pieces) {
  std::vector<int32_t> l(faces, 0);
  for (size_t k = 0; k < pieces.size(); ++k)
    for (uint32_t f : pieces[k]) l[f] = int32_t(k + 1);
  return l;
}

std::vector<Region> absorbed(const Mesh& m, const std::vector<int32_t>& l, const TypingParams& p = {}) {
  test::PassRig rig(normalized(m), l, p);
  rig.typeAll();
  return rig.mergeWith(typing::absorbTiny);
}

}  // namespace

TEST(TypingAbsorbTiny, OneTriangleAndATinyFreeformPieceJoinTheSheet) {
  const Mesh m = sheetWithLand();
  // Face 2 * (16 i + j) + t: cell (i, j), triangle t. One triangle in the
  // middle; four faces (two cells) elsewhere in the middle.
  const uint32_t one = 2 * (16 * 8 + 8);
  const std::vector<uint32_t> four = {2 * (16 * 4 + 11), 2 * (16 * 4 + 11) + 1, 2 * (16 * 5 + 11),
                                      2 * (16 * 5 + 11) + 1};
  const auto l = labels(m.numFaces(), {{one}, four});
  test::PassRig rig(normalized(m), l);
  rig.typeAll();
  ASSERT_EQ(rig.st->typed[rig.st->rof[0]].fit.type, SurfaceType::Freeform);
  ASSERT_EQ(rig.st->typed[rig.st->rof[one]].fit.type, SurfaceType::Plane);
  const std::vector<Region> rs = absorbed(m, l);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].faces.size(), m.numFaces());
  EXPECT_EQ(rs[0].type, SurfaceType::Freeform);
  TypingParams off;
  off.tiny_region_faces = 0;
  EXPECT_EQ(absorbed(m, l, off).size(), 3u);
}

TEST(TypingAbsorbTiny, PiecesWithASurfaceOrMoreAreaStayApart) {
  test::MeshBuilder B;
  const Mesh sheet = sheetWithLand();
  for (size_t f = 0; f < sheet.numFaces(); ++f) B.tri(sheet.corner(f, 0), sheet.corner(f, 1), sheet.corner(f, 2));
  // A flat two-triangle cell beside the sheet's edge x = 1 (a plane of two
  // faces: four vertices over-determine it), and a large single triangle
  // beyond it, larger than the sheet.
  const double zy0 = 0.08 * std::sin(5.0) * std::cos(0.0), zy1 = 0.08 * std::sin(5.0) * std::cos(4.0 / 16);
  const Vec3 a{1, 0, zy0}, b{1.25, 0, zy0}, c{1.25, 1.0 / 16, zy1}, d{1, 1.0 / 16, zy1};
  B.quad(a, b, c, d);
  // The sliver on the sheet's edge y = 0 between x = 0.5 and 0.5625, its
  // apex 40 away: 1.25 in area against the sheet's 1.05.
  const auto zs = [](double x) { return 0.08 * std::sin(5 * x); };
  B.tri({0.5625, 0, zs(0.5625)}, {0.5, 0, zs(0.5)}, {0.53, -40, 0});
  const Mesh m = B.mesh;
  const uint32_t land0 = uint32_t(sheet.numFaces()), sliver = land0 + 2;
  const auto l = labels(m.numFaces(), {{land0, land0 + 1}, {sliver}});
  test::PassRig rig(normalized(m), l);
  rig.typeAll();
  ASSERT_EQ(rig.st->typed[rig.st->rof[land0]].fit.type, SurfaceType::Plane);
  ASSERT_EQ(rig.st->typed[rig.st->rof[sliver]].fit.type, SurfaceType::Plane);
  EXPECT_EQ(absorbed(m, l).size(), 3u);
}
