// Same-surface merging (src/typing/merge_surfaces.cpp) and the final refit
// (src/typing/refit.cpp): the two half faces of a closed cylinder merge into
// one cylinder; its caps stay planes.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cadseg/fit.h"
#include "cadseg/synth.h"
#include "mesh_builder.h"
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

// Four rows of a torus (R 41, r 4, the tube turning 8 degrees a row) all
// around the axis, 64 columns; columns 0-7 of all rows are one region (a
// piece cutting across the rows: it lies exactly on the torus), the rest
// of each row a region of its own (one row: two circles, typed a cone).
// Each row's chain through its neighbours meets the torus piece beside the
// next row, so the chain gives up (row_chains.cpp); the rows lie exactly on
// the piece's torus and join it: one torus region (bench/modes' mode3_hub).
TEST(TypingMergeSurfaces, ConeRowsJoinTheExactTorusPieceTheyLieOn) {
  test::MeshBuilder B;
  const double R = 41, r = 4;
  auto at = [&](int i, int j) {
    const double u = 2 * M_PI * (i % 64) / 64, v = (8.0 * M_PI / 180.0) * (j + 1);
    const double rho = R + r * std::cos(v);
    return Vec3{rho * std::cos(u), rho * std::sin(u), r * std::sin(v)};
  };
  std::vector<int32_t> labels;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 4; ++j) {
      B.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      labels.insert(labels.end(), 2, i < 8 ? 0 : 1 + j);
    }
  test::PassRig rig(normalized(B.mesh), labels);
  rig.typeAll();
  ASSERT_EQ(rig.st->size(), 5);
  for (int32_t k = 0; k < rig.st->size(); ++k)  // the piece (face 0's) a torus, the rows cones
    ASSERT_EQ(rig.st->typed[k].type, k == rig.st->rof[0] ? SurfaceType::Torus : SurfaceType::Cone) << k;
  const std::vector<Region> rs = rig.mergeWith(typing::mergeSurfaces);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].type, SurfaceType::Torus);
}

// Two rows of a torus near its outer equator, typed as the cylinder they
// are within the tolerance (as §4 leaves a fine torus's rows), merge into a
// union that is the torus to CAD precision; the narrow slice beside them
// across the tube lies on that torus but not on the rows' cylinder, and
// joins once the union has taken the torus.
TEST(TypingMergeSurfaces, SliceJoinsRowsOnceTheirUnionIsTheTorus) {
  test::MeshBuilder B;
  const double R = 24, r = 1.5;
  auto at = [&](double udeg, double vdeg) {
    const double u = udeg * M_PI / 180, v = vdeg * M_PI / 180, rho = R + r * std::cos(v);
    return Vec3{rho * std::cos(u), rho * std::sin(u), r * std::sin(v)};
  };
  const double band[] = {-3, -1.5, 0, 1.5, 3};
  const double slice[] = {-90, -60, -30, -3, -1.5, 0, 1.5, 3, 30, 60, 90};
  std::vector<int32_t> labels;
  for (int i = 0; i < 36; ++i)
    for (int j = 0; j < 4; ++j) {
      B.quad(at(5 * i, band[j]), at(5 * i + 5, band[j]), at(5 * i + 5, band[j + 1]), at(5 * i, band[j + 1]));
      labels.insert(labels.end(), 2, j < 2 ? 0 : 1);
    }
  for (int j = 0; j + 1 < int(std::size(slice)); ++j) {
    B.quad(at(180, slice[j]), at(181, slice[j]), at(181, slice[j + 1]), at(180, slice[j + 1]));
    labels.insert(labels.end(), 2, 2);
  }
  const Mesh s = normalized(B.mesh);
  test::PassRig rig(s, labels);
  rig.typeAll();
  ASSERT_EQ(rig.st->size(), 3);
  // The rows as the cylinder about the torus's axis that holds both.
  std::vector<Vec3> pts;
  for (size_t f = 0; f < labels.size(); ++f)
    if (labels[f] < 2)
      for (uint32_t v : s.triangles[f]) pts.push_back(s.positions[v]);
  const auto cyl = fitCylinder(pts, {}, Vec3{0, 0, 1});
  ASSERT_TRUE(cyl);
  for (int k = 0; k < 2; ++k) {
    rig.st->typed[k].type = SurfaceType::Cylinder;
    rig.st->typed[k].fit = cyl->prim;
  }
  const std::vector<Region> rs = rig.mergeWith(typing::mergeSurfaces);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].type, SurfaceType::Torus);
}
