// Facet chains (src/typing/facet_chains.cpp): the 2-triangle sides of a
// 32-gon prism (11.25 degree turns) chain into one region, refitted as the
// circumscribed cylinder; an octagonal prism's 45 degree turns do not chain.
#include <gtest/gtest.h>

#include <cmath>

#include "cadseg/synth.h"
#include "mesh_builder.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

std::vector<Region> chainSides(const Fixture& fx, const TypingParams& p) {
  test::PassRig rig(normalized(fx.mesh), fx.segment, p);
  rig.typeAll();
  return rig.mergeWith(typing::chainFacets);
}

}  // namespace

TEST(TypingFacetChains, FinePrismSidesBecomeOneCylinder) {
  const Fixture fx = prism(32, 20, 30);
  ASSERT_EQ(fx.numSegments(), 34u);
  const auto rs = chainSides(fx, {});
  ASSERT_EQ(rs.size(), 3u);
  size_t cylinders = 0;
  for (const Region& r : rs)
    if (r.type == SurfaceType::Cylinder) {
      ++cylinders;
      EXPECT_EQ(r.faces.size(), 64u);
    } else {
      EXPECT_EQ(r.type, SurfaceType::Plane);
    }
  EXPECT_EQ(cylinders, 1u);
  TypingParams one;
  one.facet_max_faces = 1;  // the sides have two faces: no facets
  EXPECT_EQ(chainSides(fx, one).size(), 34u);
}

TEST(TypingFacetChains, CoarsePrismSidesStayPlanes) {
  EXPECT_EQ(chainSides(prism(8, 20, 30), {}).size(), 10u);
}

namespace {

// A narrow band of a 45-degree cone (apex at the origin, axis z), `rows`
// rows from radius 20 to 21 over a 36-degree arc of `cols` columns; a
// region per `width` columns (the chord pieces a fine tessellation's
// coplanar tests give). prism: the same grid on a cylinder's circumscribed
// polygon instead (each column an exact plane).
Fixture bandPieces(uint32_t rows, uint32_t cols, uint32_t width, bool prism) {
  test::MeshBuilder b;
  const double arc = 36.0 * M_PI / 180.0;
  auto at = [&](uint32_t i, uint32_t j) {
    const double r = 20.0 + double(i) / rows;
    const double t = arc * double(j) / cols;
    if (!prism) return Vec3{r * std::cos(t), r * std::sin(t), r};
    return Vec3{20.0 * std::cos(t), 20.0 * std::sin(t), 20.0 + double(i) / rows};
  };
  Fixture fx;
  for (uint32_t j = 0; j < cols; ++j)
    for (uint32_t i = 0; i < rows; ++i) {
      b.quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
      fx.segment.push_back(int32_t(j / width));
      fx.segment.push_back(int32_t(j / width));
    }
  fx.mesh = b.mesh;
  return fx;
}

std::vector<Region> chainPieces(const Fixture& fx, const TypingParams& p, size_t* planes_before) {
  test::PassRig rig(normalized(fx.mesh), fx.segment, p);
  rig.typeAll();
  *planes_before = 0;
  for (const Region& r : rig.st->typed) *planes_before += r.type == SurfaceType::Plane;
  return rig.mergeWith(typing::chainFacets);
}

}  // namespace

// Chord pieces of 24 faces (2 columns of a 6-row cone band, 0.75 degrees
// each, typed planes within the tolerance) are a facet chain: their
// vertices are off their planes by more than CAD precision.
TEST(TypingFacetChains, FineConeBandPiecesChainIntoOneRegion) {
  const Fixture fx = bandPieces(6, 96, 2, false);
  size_t planes = 0;
  const auto rs = chainPieces(fx, {}, &planes);
  ASSERT_EQ(planes, 48u);  // the case: every piece a plane of more than facet_max_faces faces
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].faces.size(), 96u * 6 * 2);
  EXPECT_NE(rs[0].type, SurfaceType::Plane);
}

// A fine polygonal prism's sides, each an exact plane of 12 faces meeting
// the next at 0.75 degrees, are faces of their own.
TEST(TypingFacetChains, ExactNarrowPlanesStayApart) {
  const Fixture fx = bandPieces(6, 48, 1, true);
  size_t planes = 0;
  const auto rs = chainPieces(fx, {}, &planes);
  ASSERT_EQ(planes, 48u);
  EXPECT_EQ(rs.size(), 48u);
}
