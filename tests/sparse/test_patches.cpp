// Paper §4.1 (src/sparse/patches.cpp): planar patches of analytic solids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/synth.h"
#include "sparse/internal.h"

namespace cadseg {
namespace {

sparse_detail::Patches patchesOf(const Mesh& m, const SparseParams& p = {}) {
  const FaceMetrics fm = faceMetrics(m);
  return sparse_detail::buildPatches(m, buildAdjacency(m), std::vector<uint8_t>(m.numFaces(), 0), fm.normal,
                                     fm.area, p);
}

TEST(Patches, BoxHasSixFacesOfTwoTriangles) {
  const Fixture f = box(40, 30, 20);
  const sparse_detail::Patches P = patchesOf(f.mesh);
  ASSERT_EQ(P.size(), 6u);
  EXPECT_EQ(P.num_sparse, 6u);
  double area = 0;
  for (size_t q = 0; q < P.size(); ++q) {
    EXPECT_EQ(P.faces[q].size(), 2u);
    EXPECT_EQ(P.nbrs[q].size(), 4u);  // every box face touches four others
    EXPECT_NEAR(std::fabs(P.normal[q].x) + std::fabs(P.normal[q].y) + std::fabs(P.normal[q].z), 1.0, 1e-12);
    area += P.area[q];
  }
  EXPECT_NEAR(area, 2 * (40 * 30 + 40 * 20 + 30 * 20), 1e-9);
  for (size_t fc = 0; fc < f.mesh.numFaces(); ++fc) EXPECT_GE(P.patch_of_face[fc], 0);
}

TEST(Patches, PrismSidesAreOnePatchEachAndDenseFacesStayOut) {
  const Fixture f = prism(8, 20, 30);
  EXPECT_EQ(patchesOf(f.mesh).size(), 10u);  // 8 sides + 2 caps
  SparseParams p;
  p.dense_patches = false;
  const FaceMetrics fm = faceMetrics(f.mesh);
  std::vector<uint8_t> dense(f.mesh.numFaces(), 1);
  const sparse_detail::Patches none =
      sparse_detail::buildPatches(f.mesh, buildAdjacency(f.mesh), dense, fm.normal, fm.area, p);
  EXPECT_EQ(none.size(), 0u);
}

// The compressed lists (IdLists) against patch_of_face and the mesh's
// adjacency: each patch lists exactly its faces, ascending; its neighbours
// are the patches across its edges, ascending, unique, and symmetric.
TEST(Patches, ListsAgreeWithFacesAndAdjacency) {
  const Fixture f = filletedBlock();
  const Adjacency adj = buildAdjacency(f.mesh);
  const sparse_detail::Patches P = patchesOf(f.mesh);
  ASSERT_GT(P.size(), 20u);
  ASSERT_EQ(P.faces.size(), P.size());
  ASSERT_EQ(P.nbrs.size(), P.size());
  size_t listed = 0;
  for (uint32_t q = 0; q < P.size(); ++q) {
    const auto faces = P.faces[q];
    ASSERT_FALSE(faces.empty());
    listed += faces.size();
    for (size_t i = 0; i < faces.size(); ++i) {
      EXPECT_EQ(P.patch_of_face[faces[i]], int32_t(q));
      if (i) {
        EXPECT_LT(faces[i - 1], faces[i]);
      }
    }
    std::vector<uint32_t> expect;
    for (uint32_t fc : faces)
      adj.forEachNeighbour(fc, [&](uint32_t g, uint32_t, uint32_t) {
        if (P.patch_of_face[g] != int32_t(q)) expect.push_back(uint32_t(P.patch_of_face[g]));
      });
    std::sort(expect.begin(), expect.end());
    expect.erase(std::unique(expect.begin(), expect.end()), expect.end());
    const auto nb = P.nbrs[q];
    EXPECT_EQ(std::vector<uint32_t>(nb.begin(), nb.end()), expect) << "patch " << q;
    for (uint32_t b : nb) {
      const auto back = P.nbrs[b];
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), q)) << q << " -> " << b;
    }
  }
  EXPECT_EQ(listed, f.mesh.numFaces());  // every face of this all-sparse input in one patch
}

}  // namespace
}  // namespace cadseg
