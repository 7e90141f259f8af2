// Paper §5: dense segmentation end to end on analytic fixtures.
#include <gtest/gtest.h>

#include <cstring>
#include <cstdio>
#include <map>

#include "cadseg/error.h"

#include "cadseg/adjacency.h"
#include "cadseg/dense.h"
#include "dense/dense_fixtures.h"

using namespace cadseg;
using namespace cadseg::testing_dense;

namespace {
// Best IoU (by face count) of the faces with gt == g against any region.
double bestIou(const std::vector<int>& gt, int g, const std::vector<int32_t>& pred) {
  std::map<int32_t, size_t> inter, size;
  size_t ng = 0;
  for (size_t f = 0; f < gt.size(); ++f) {
    size[pred[f]]++;
    if (gt[f] == g) { ++ng; inter[pred[f]]++; }
  }
  double best = 0;
  for (auto [r, i] : inter)
    if (r >= 0) best = std::max(best, double(i) / double(ng + size[r] - i));
  return best;
}
}  // namespace

TEST(DenseSegment, CapsuleGivesCylinderAndTwoHemispheres) {
  // The paper's h_c = β_c / l_m separates a cylinder (H = 1/(2R)) from a
  // sphere (H = 1/R) when R is small against the group's box, as for fillets.
  const double R = 1.0, L = 10.0;
  const Mesh m0 = capsule(R, L, 0.1);
  const Mesh m = normalized(m0);
  const Adjacency adj = buildAdjacency(m);
  const std::vector<uint8_t> dense(m.numFaces(), 1);
  const DenseResult r = segmentDense(m, adj, dense);
  EXPECT_EQ(r.groups, 1u);
  std::vector<int> gt(m.numFaces());
  for (size_t f = 0; f < m.numFaces(); ++f) {
    const double z = faceCentroid(m0, f).z;
    gt[f] = z < 0 ? 0 : (z > L ? 2 : 1);
  }
  for (int g = 0; g < 3; ++g) {
    const double iou = bestIou(gt, g, r.region_of_face);
    std::printf("[dense] capsule part %d best IoU %.3f (regions %zu)\n", g, iou, r.num_regions);
    EXPECT_GE(iou, 0.9);
  }
  // Curvature in the scaled frame: the cylinder's H = 1 / (2 R_s).
  const double Rs = R / (L + 2 * R);
  size_t n = 0;
  double err = 0;
  for (size_t f = 0; f < m.numFaces(); ++f) {
    const double z = faceCentroid(m0, f).z;
    if (z < 0.5 || z > L - 0.5) continue;
    err += std::abs(r.curvature[f] * 2 * Rs - 1);
    ++n;
  }
  EXPECT_LE(err / n, 0.05);
}

TEST(DenseSegment, OnlyDenseFacesAreLabelledAndThreadsAgree) {
  const Mesh m = normalized(torus(3, 1, 120, 40));
  const Adjacency adj = buildAdjacency(m);
  std::vector<uint8_t> dense(m.numFaces(), 0);
  for (size_t f = 0; f < m.numFaces(); ++f) dense[f] = faceCentroid(m, f).x < 0.5;
  CurvatureParams c1, c2;
  MeanShiftParams m1, m2;
  c1.threads = m1.threads = 1;
  c2.threads = m2.threads = 2;
  const DenseResult a = segmentDense(m, adj, dense, c1, m1);
  const DenseResult b = segmentDense(m, adj, dense, c2, m2);
  EXPECT_EQ(a.region_of_face, b.region_of_face);
  ASSERT_EQ(a.curvature.size(), b.curvature.size());
  EXPECT_EQ(0, std::memcmp(a.curvature.data(), b.curvature.data(), a.curvature.size() * sizeof(double)));
  for (size_t f = 0; f < m.numFaces(); ++f) {
    EXPECT_EQ(a.region_of_face[f] >= 0, dense[f] != 0);
    if (!dense[f]) { EXPECT_EQ(a.curvature[f], 0.0); }
  }
  // Regions numbered by first face.
  int32_t next = 0;
  for (int32_t r : a.region_of_face)
    if (r >= 0) {
      EXPECT_LE(r, next);
      if (r == next) ++next;
    }
  EXPECT_EQ(static_cast<size_t>(next), a.num_regions);
}

TEST(DenseSegment, EmptyAndMismatchedMasks) {
  const Mesh m = normalized(icosphere(1, 3));
  const Adjacency adj = buildAdjacency(m);
  const DenseResult r = segmentDense(m, adj, std::vector<uint8_t>(m.numFaces(), 0));
  EXPECT_EQ(r.num_regions, 0u);
  EXPECT_THROW(segmentDense(m, adj, {1}), Error);
  // The pipeline's FaceMetrics table must be that of the mesh.
  const FaceMetrics other = faceMetrics(normalized(icosphere(1, 2)));
  EXPECT_THROW(segmentDense(m, adj, other, std::vector<uint8_t>(m.numFaces(), 1)), Error);
}
