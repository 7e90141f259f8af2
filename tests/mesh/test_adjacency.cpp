#include <gtest/gtest.h>

#include "cadseg/adjacency.h"
#include "test_util.h"

using namespace cadseg;

TEST(Adjacency, ClosedCubeIsManifold) {
  const Mesh m = test::unitCube();
  const Adjacency a = buildAdjacency(m);
  EXPECT_EQ(a.numEdges(), 18u);
  for (uint32_t he = 0; he < 36; ++he) {
    ASSERT_NE(a.pair[he], kNone);
    EXPECT_EQ(a.pair[a.pair[he]], he);
    // Opposite halfedges run in opposite directions on a consistent mesh.
    const Tri& t = m.triangles[he / 3];
    const Tri& u = m.triangles[a.pair[he] / 3];
    EXPECT_EQ(t[he % 3], u[(a.pair[he] % 3 + 1) % 3]);
  }
  const MeshInfo i = meshInfo(m, a);
  EXPECT_EQ(i.boundary_edges, 0u);
  EXPECT_EQ(i.non_manifold_edges, 0u);
  EXPECT_EQ(i.components, 1u);
  EXPECT_EQ(i.inconsistent_pairs, 0u);
  EXPECT_DOUBLE_EQ(i.total_area, 6.0);
}

TEST(Adjacency, OpenMeshHasBoundaryEdges) {
  const Mesh m = test::unitSquare();
  const Adjacency a = buildAdjacency(m);
  const MeshInfo i = meshInfo(m, a);
  EXPECT_EQ(i.edges, 5u);
  EXPECT_EQ(i.boundary_edges, 4u);
  EXPECT_EQ(a.pair[2], 3u);  // side 2->0 of face 0 meets side 0->2 of face 1
  EXPECT_EQ(a.pair[0], kNone);
}

TEST(Adjacency, NonManifoldFanIsExplicit) {
  // Three triangles on the edge (0,1): a "book" with three pages.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const Adjacency a = buildAdjacency(m);
  const MeshInfo i = meshInfo(m, a);
  EXPECT_EQ(i.non_manifold_edges, 1u);
  EXPECT_EQ(i.boundary_edges, 6u);
  EXPECT_EQ(i.components, 1u);
  EXPECT_EQ(a.pair[0], kNone);
  const uint32_t e = a.edge_of[0];
  EXPECT_EQ(a.valence(e), 3u);
  std::vector<uint32_t> nb;
  a.forEachNeighbour(0, [&](uint32_t g, uint32_t, uint32_t) { nb.push_back(g); });
  EXPECT_EQ(nb, (std::vector<uint32_t>{1, 2}));
}

TEST(Adjacency, DegenerateAndFlippedFaces) {
  Mesh m = test::unitSquare();
  m.triangles[1] = {0, 3, 2};  // flipped against face 0
  m.positions.push_back({2, 0, 0});
  m.triangles.push_back({1, 4, 4});  // repeated vertex
  const Adjacency a = buildAdjacency(m);
  EXPECT_EQ(a.edge_of[3 * 2 + 1], kNone);  // side 4->4 lies on no edge
  const MeshInfo i = meshInfo(m, a);
  EXPECT_EQ(i.inconsistent_pairs, 1u);
  EXPECT_EQ(i.degenerate_triangles, 1u);
  // Face 2 touches face 0 only through the edge (1,4)? No: (1,4) is its own
  // edge, so it is a separate component.
  EXPECT_EQ(i.components, 2u);
}

TEST(Adjacency, ComponentsByKey) {
  const Mesh m = test::unitCube();
  const Adjacency a = buildAdjacency(m);
  std::vector<int32_t> key(12, 0), label;
  key[0] = key[1] = 1;   // bottom face pair
  key[2] = -1;           // left out
  EXPECT_EQ(labelComponents(m, a, key, label), 2u);
  EXPECT_EQ(label[0], 0);
  EXPECT_EQ(label[1], 0);
  EXPECT_EQ(label[2], -1);
  EXPECT_EQ(label[3], 1);
}

TEST(Adjacency, ComponentsByRule) {
  // The unit cube's faces joined only across edges between coplanar
  // triangles: its six sides, numbered by first face.
  const Mesh m = test::unitCube();
  const Adjacency adj = buildAdjacency(m);
  std::vector<int32_t> label;
  auto coplanar = [&](uint32_t f, uint32_t g) { return faceNormal(m, f) == faceNormal(m, g); };
  EXPECT_EQ(labelComponentsIf(m.numFaces(), adj, [](uint32_t) { return true; }, coplanar, label), 6u);
  EXPECT_EQ(label, (std::vector<int32_t>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}));
  // Faces left out (in false) keep label -1 and do not connect others.
  EXPECT_EQ(labelComponentsIf(m.numFaces(), adj, [](uint32_t f) { return f >= 4; }, coplanar, label), 4u);
  EXPECT_EQ(label, (std::vector<int32_t>{-1, -1, -1, -1, 0, 0, 1, 1, 2, 2, 3, 3}));
}

TEST(Adjacency, EmptyMesh) {
  const Mesh m;
  const Adjacency a = buildAdjacency(m);
  EXPECT_EQ(a.numEdges(), 0u);
  EXPECT_EQ(meshInfo(m, a).components, 0u);
}
