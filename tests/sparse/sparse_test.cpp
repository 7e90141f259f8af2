// Paper §4 sparse segmentation on analytic fixtures (exact answers).
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "cadseg/error.h"

#include "cadseg/adjacency.h"
#include "cadseg/sparse.h"
#include "sparse/fixtures.h"

using namespace cadseg;
using namespace cadseg::testfix;

namespace {

SparseResult run(const Builder& B, const SparseParams& p = {}) {
  const Mesh m = normalized(B.mesh);
  const Adjacency adj = buildAdjacency(m);
  return segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 0), p);
}

size_t countType(const SparseResult& r, SurfaceType t) {
  size_t n = 0;
  for (const Region& g : r.regions) n += g.type == t;
  return n;
}

}  // namespace

TEST(Sparse, PrismEightFacets) {
  Builder B;
  frustum(B, {0, 0, 0}, {0, 0, 1}, 1.0, 1.0, 2.0, 8, SurfaceType::Plane);
  const SparseResult r = run(B);
  EXPECT_EQ(r.regions.size(), 10u);
  EXPECT_EQ(countType(r, SurfaceType::Plane), 10u);
  EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
  EXPECT_TRUE(r.unassigned_sparse.empty());
}

TEST(Sparse, Cylinder256Facets) {
  Builder B;
  frustum(B, {0, 0, 0}, normalized(Vec3{1, 1, 0}), 1.0, 1.0, 3.0, 256, SurfaceType::Cylinder);
  const SparseResult r = run(B);
  ASSERT_EQ(r.regions.size(), 3u);
  EXPECT_EQ(countType(r, SurfaceType::Cylinder), 1u);
  EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
  for (const Region& g : r.regions)
    if (g.type == SurfaceType::Cylinder) {
      EXPECT_LT(g.rms, 1e-9);
      EXPECT_NEAR(std::fabs(dot(g.fit.axis, normalized(Vec3{1, 1, 0}))), 1.0, 1e-9);
    }
}

TEST(Sparse, ConesIncludingSmallHalfAngle) {
  for (double half_deg : {30.0, 1.5, 0.8}) {
    Builder B;
    const double h = 1.0, r0 = 1.0, r1 = r0 - h * std::tan(half_deg * M_PI / 180);
    frustum(B, {0, 0, 0}, {0, 0, 1}, r0, r1, h, 48, SurfaceType::Cone);
    const SparseResult r = run(B);
    ASSERT_EQ(r.regions.size(), 3u) << half_deg;
    ASSERT_EQ(countType(r, SurfaceType::Cone), 1u) << half_deg;
    EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
    for (const Region& g : r.regions)
      if (g.type == SurfaceType::Cone) { EXPECT_NEAR(g.fit.angle * 180 / M_PI, half_deg, 0.01); }
  }
}

TEST(Sparse, PlateWithHoles) {
  const Builder B = holePlate(6, 4, 0.3, 24, 0.5);
  const SparseResult r = run(B);
  EXPECT_EQ(countType(r, SurfaceType::Cylinder), 24u);
  EXPECT_EQ(countType(r, SurfaceType::Plane), 6u);
  EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
}

TEST(Sparse, CountersunkPlate) {
  const Builder B = holePlate(5, 3, 0.2, 32, 0.5, 0.35, 0.15);
  const SparseResult r = run(B);
  EXPECT_EQ(countType(r, SurfaceType::Cylinder), 15u);
  EXPECT_EQ(countType(r, SurfaceType::Cone), 15u);
  EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
  const double expect = std::atan2(0.15, 0.15) * 180 / M_PI;  // 45°
  for (const Region& g : r.regions)
    if (g.type == SurfaceType::Cone) { EXPECT_NEAR(g.fit.angle * 180 / M_PI, expect, 0.5); }
}

TEST(Sparse, ManyCylindersOnDifferentAxes) {
  Builder B;
  std::mt19937_64 g(3);
  auto u = [&] { return double(g() >> 11) / double(1ull << 53); };
  for (int i = 0; i < 120; ++i) {
    const Vec3 a = normalized(Vec3{2 * u() - 1, 2 * u() - 1, 2 * u() - 1});
    frustum(B, {10 * u(), 10 * u(), 10 * u()}, a, 0.2, 0.2, 0.5, 24, SurfaceType::Cylinder);
  }
  const SparseResult r = run(B);
  EXPECT_EQ(countType(r, SurfaceType::Cylinder), 120u);
  EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
}

TEST(Sparse, DeterministicAndSeedIndependent) {
  const Builder B = holePlate(4, 4, 0.25, 24, 0.4, 0.35, 0.1);
  const SparseResult a = run(B), b = run(B);
  EXPECT_EQ(a.region_of_face, b.region_of_face);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].fit.radius, b.regions[i].fit.radius);
    EXPECT_EQ(a.regions[i].rms, b.regions[i].rms);
  }
  SparseParams p;
  p.seed = 12345;
  const SparseResult c = run(B, p);
  EXPECT_EQ(a.region_of_face, c.region_of_face);
}

TEST(Sparse, PaperModeStillSegmentsPlate) {
  // The paper's algorithm alone (uniform sampling, |ρ| typing, no extras).
  const SparseParams p = paperSparseParams();
  const Builder B = holePlate(3, 2, 0.3, 24, 0.5);
  const SparseResult r = run(B, p);
  EXPECT_EQ(countType(r, SurfaceType::Cylinder), 6u);
  EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
}

TEST(Sparse, RejectsBadInput) {
  Builder B;
  frustum(B, {0, 0, 0}, {0, 0, 1}, 1.0, 1.0, 2.0, 8, SurfaceType::Plane);
  const Mesh m = normalized(B.mesh);
  const Adjacency adj = buildAdjacency(m);
  EXPECT_THROW(segmentSparse(m, adj, std::vector<uint8_t>(3, 0)), Error);
  const std::vector<uint8_t> sparse(m.numFaces(), 0);
  EXPECT_NO_THROW(segmentSparse(m, adj, sparse));
  SparseParams few;
  few.blend_refit_points = 5;  // a fit needs more points than that
  EXPECT_THROW(segmentSparse(m, adj, sparse, few), Error);
  few = {};
  few.fit_max_points = 5;
  EXPECT_THROW(segmentSparse(m, adj, sparse, few), Error);
  few = {};
  few.recover_whole_retry_share = 1.5;  // a share
  EXPECT_THROW(segmentSparse(m, adj, sparse, few), Error);
  // Empty mesh: no regions, no crash.
  Mesh e;
  const SparseResult r = segmentSparse(e, buildAdjacency(e), {});
  EXPECT_TRUE(r.regions.empty());
}
