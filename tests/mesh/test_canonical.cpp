// Canonical order (src/mesh/canonical.cpp): any order of the same triangles
// gives the same canonical mesh, and the map back is a permutation that
// keeps each triangle and its orientation.
#include <gtest/gtest.h>

#include <algorithm>

#include "cadseg/canonical.h"
#include "cadseg/synth.h"
#include "test_util.h"

using namespace cadseg;

namespace {

bool sameCorners(const Mesh& a, const Tri& ta, const Mesh& b, const Tri& tb) {
  for (int c = 0; c < 3; ++c)
    if (!(a.positions[ta[c]] == b.positions[tb[c]])) return false;
  return true;
}

}  // namespace

TEST(CanonicalOrder, AnyInputOrderGivesTheSameMesh) {
  const Mesh base = makeFixture("plate_mixed").mesh;
  const CanonicalMesh c0 = canonicalOrder(base);
  for (uint64_t seed : {1u, 2u, 3u}) {
    std::vector<uint32_t> face_of;
    const Mesh m = test::reordered(base, seed, &face_of);
    const CanonicalMesh c = canonicalOrder(m);
    ASSERT_EQ(c.mesh.triangles, c0.mesh.triangles) << "seed " << seed;
    ASSERT_EQ(c.mesh.positions.size(), c0.mesh.positions.size());
    for (size_t v = 0; v < c.mesh.positions.size(); ++v) ASSERT_TRUE(c.mesh.positions[v] == c0.mesh.positions[v]);
    // Each canonical face is the same input face under either order.
    for (size_t f = 0; f < c.input_face.size(); ++f) ASSERT_EQ(face_of[c.input_face[f]], c0.input_face[f]);
  }
}

TEST(CanonicalOrder, KeepsEachTriangleAndItsOrientation) {
  const Mesh m = test::reordered(makeFixture("filleted_block").mesh, 7, nullptr);
  const CanonicalMesh c = canonicalOrder(m);
  ASSERT_EQ(c.mesh.numFaces(), m.numFaces());
  std::vector<uint32_t> seen = c.input_face;
  std::sort(seen.begin(), seen.end());
  for (size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], i);
  for (size_t f = 0; f < c.mesh.numFaces(); ++f) {
    const Tri& t = m.triangles[c.input_face[f]];
    const Tri& u = c.mesh.triangles[f];
    const bool rotation = sameCorners(c.mesh, u, m, t) || sameCorners(c.mesh, u, m, {t[1], t[2], t[0]}) ||
                          sameCorners(c.mesh, u, m, {t[2], t[0], t[1]});
    ASSERT_TRUE(rotation) << "canonical face " << f;
  }
}

TEST(CanonicalOrder, NearbyFacesStayNearby) {
  // The Morton key: consecutive canonical faces are close on average, far
  // closer than in a shuffled order.
  const Mesh shuffled = test::reordered(makeFixture("plate_holes").mesh, 11, nullptr);
  const CanonicalMesh c = canonicalOrder(shuffled);
  auto meanStep = [](const Mesh& m) {
    double s = 0;
    for (size_t f = 1; f < m.numFaces(); ++f) s += norm(faceCentroid(m, f) - faceCentroid(m, f - 1));
    return s / double(m.numFaces() - 1);
  };
  EXPECT_LT(meanStep(c.mesh), 0.1 * meanStep(shuffled));
}

TEST(CanonicalOrder, IdenticalTrianglesKeepInputOrderAndUnusedVerticesGo) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  m.triangles = {{1, 2, 0}, {0, 1, 2}, {2, 0, 1}};  // one triangle three times, rotated
  const CanonicalMesh c = canonicalOrder(m);
  EXPECT_EQ(c.input_face, (std::vector<uint32_t>{0, 1, 2}));
  ASSERT_EQ(c.mesh.positions.size(), 3u);  // (5,5,5) is used by no face
  for (const Tri& t : c.mesh.triangles) EXPECT_EQ(t, (Tri{0, 1, 2}));
  EXPECT_TRUE(canonicalOrder(Mesh{}).mesh.triangles.empty());
}
