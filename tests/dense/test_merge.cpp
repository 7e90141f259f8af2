// src/dense/merge.cpp: the §5 merge of touching regions of similar mean
// curvature and the neck split, on analytic meshes with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "dense/merge.h"
#include "dense_fixtures.h"
#include "mesh_builder.h"

using namespace cadseg;

namespace {

// Capsule R = 1, L = 4 (z in [0, 4]): faces below z = 0 or above z = 4 are
// the sphere caps (H = 1 / R), the rest the cylinder (H = 1 / 2R), cut into
// four bands by z. Region ids: caps 0 (bottom) and 5 (top), bands 1..4.
struct CutCapsule {
  Mesh mesh = testing_dense::capsule(1.0, 4.0, 0.2);
  std::vector<int32_t> region;
  std::vector<double> curvature;
  CutCapsule() {
    const FaceMetrics fm = faceMetrics(mesh);
    for (size_t f = 0; f < mesh.numFaces(); ++f) {
      const double z = fm.centroid(f).z;
      const bool cap = z < 0 || z > 4;
      region.push_back(z < 0 ? 0 : z > 4 ? 5 : 1 + std::min(3, int(z)));
      curvature.push_back(cap ? 1.0 : 0.5);
    }
  }
};

// Faces of each final region: the original labels it holds.
std::set<std::set<int32_t>> partition(const std::vector<int32_t>& before, const std::vector<int32_t>& after) {
  std::map<int32_t, std::set<int32_t>> m;
  for (size_t f = 0; f < before.size(); ++f) m[after[f]].insert(before[f]);
  std::set<std::set<int32_t>> out;
  for (auto& [k, v] : m) out.insert(v);
  return out;
}

}  // namespace

TEST(DenseMerge, EqualCurvatureBandsMergeCapsStaySeparate) {
  const CutCapsule c;
  const Adjacency adj = buildAdjacency(c.mesh);
  const FaceMetrics fm = faceMetrics(c.mesh);
  const std::vector<int32_t> group(c.mesh.numFaces(), 0);
  std::vector<int32_t> region = c.region;
  // tol 0.25 lies between 0 (band to band) and 0.5 (band to cap).
  const size_t n = dense::mergeSimilarRegions(c.mesh, adj, c.curvature, fm.area, group, {0.25}, region);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(partition(c.region, region), (std::set<std::set<int32_t>>{{0}, {1, 2, 3, 4}, {5}}));
  // Renumbered by first face.
  int32_t next = 0;
  std::map<int32_t, int32_t> seen;
  for (int32_t r : region)
    if (seen.try_emplace(r, next).second) { EXPECT_EQ(r, next++); }
}

TEST(DenseMerge, LargeToleranceMergesAllTouchingNeverAcrossGroups) {
  const CutCapsule c;
  const Adjacency adj = buildAdjacency(c.mesh);
  const FaceMetrics fm = faceMetrics(c.mesh);
  std::vector<int32_t> region = c.region;
  std::vector<int32_t> group(c.mesh.numFaces(), 0);
  EXPECT_EQ(dense::mergeSimilarRegions(c.mesh, adj, c.curvature, fm.area, group, {10.0}, region), 1u);
  // The top cap in a group of its own: it stays apart whatever the tolerance.
  for (size_t f = 0; f < group.size(); ++f) group[f] = c.region[f] == 5 ? 1 : 0;
  region = c.region;
  EXPECT_EQ(dense::mergeSimilarRegions(c.mesh, adj, c.curvature, fm.area, group, {10.0, 10.0}, region), 2u);
  EXPECT_EQ(partition(c.region, region), (std::set<std::set<int32_t>>{{0, 1, 2, 3, 4}, {5}}));
}

TEST(DenseMerge, RegionsThatDoNotTouchStayApart) {
  // Two unit spheres 5 apart, each cut into hemispheres: the halves of one
  // sphere merge (equal curvature), the two spheres never (no shared edge).
  Mesh m = testing_dense::icosphere(1.0, 6);
  const Mesh b = testing_dense::icosphere(1.0, 6, {5, 0, 0});
  const uint32_t off = uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (Tri t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  const Adjacency adj = buildAdjacency(m);
  const FaceMetrics fm = faceMetrics(m);
  std::vector<int32_t> region(m.numFaces());
  for (size_t f = 0; f < m.numFaces(); ++f)
    region[f] = 2 * (fm.centroid(f).x > 2.5) + (fm.centroid(f).z > 0);
  const std::vector<int32_t> before = region;
  const std::vector<double> H(m.numFaces(), 1.0);
  EXPECT_EQ(dense::mergeSimilarRegions(m, adj, H, fm.area, std::vector<int32_t>(m.numFaces(), 0), {1.0}, region), 2u);
  EXPECT_EQ(partition(before, region), (std::set<std::set<int32_t>>{{0, 1}, {2, 3}}));
}

TEST(DenseNecks, DumbbellIsCutAtItsNeck) {
  // Two 10 x 10 grids of unit quads joined by one quad (x in [10, 11],
  // y in [5, 6]): one region. Erosion removes the neck; the two squares'
  // cores remain, and each face goes to the nearer core.
  test::MeshBuilder B;
  for (int x = 0; x < 21; ++x)
    for (int y = 0; y < 10; ++y) {
      if (x == 10 && y != 5) continue;
      B.quad({double(x), double(y), 0}, {x + 1.0, double(y), 0}, {x + 1.0, y + 1.0, 0}, {double(x), y + 1.0, 0});
    }
  const Adjacency adj = buildAdjacency(B.mesh);
  const FaceMetrics fm = faceMetrics(B.mesh);
  std::vector<int32_t> region(B.mesh.numFaces(), 0);
  EXPECT_EQ(dense::splitNecks(B.mesh, adj, 1, 10, region), 2u);
  for (size_t f = 0; f < region.size(); ++f) {
    const double x = fm.centroid(f).x;
    if (x < 10) {
      EXPECT_EQ(region[f], 0) << f;
    }
    if (x > 11) {
      EXPECT_EQ(region[f], 1) << f;
    }
  }
  // A core needs min_core faces: with a larger bar nothing is cut.
  std::vector<int32_t> whole(B.mesh.numFaces(), 0);
  EXPECT_EQ(dense::splitNecks(B.mesh, adj, 1, 1000, whole), 1u);
  EXPECT_EQ(whole, std::vector<int32_t>(B.mesh.numFaces(), 0));
}
