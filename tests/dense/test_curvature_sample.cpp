// Paper §5.1 (beyond it): H sampled on a grid of faces and interpolated
// where the samples agree (src/dense/curvature_sample.cpp), against the
// exact value of every face and the torus's true mean curvature.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "cadseg/adjacency.h"
#include "cadseg/dense.h"
#include "dense/dense_fixtures.h"

using namespace cadseg;
using namespace cadseg::testing_dense;

namespace {

std::vector<uint32_t> allFaces(const Mesh& m) {
  std::vector<uint32_t> faces(m.numFaces());
  for (uint32_t f = 0; f < m.numFaces(); ++f) faces[f] = f;
  return faces;
}

}  // namespace

// A torus (R 3, a 1) of 0.31 x 0.03 strips around the tube (an exporter's
// fine blend: about 45 triangles per sphere, above sample_min_ball_faces):
// most faces take H from the exact faces around them, within
// sample_tolerance / r of their own exact value and as close to the true
// mean curvature as those are; a tighter tolerance leaves more of them
// exact; any subset of faces gives the same values.
TEST(DenseCurvatureSample, SmoothCurvatureIsSampledWithinItsTolerance) {
  const double R = 3.0, a = 1.0;
  const Mesh m = torus(R, a, 600, 20);
  const std::vector<uint32_t> faces = allFaces(m);
  const std::vector<int32_t> group(m.numFaces(), 0);
  CurvatureParams exact;
  exact.sample_min_ball_faces = 0;
  const CurvatureParams sampled;
  const auto e = meanCurvature(m, Adjacency{}, faces, group, exact);
  const auto s = meanCurvature(m, Adjacency{}, faces, group, sampled);
  double mean_side = 0;  // r = β_r l_r, l_r the group's mean side
  for (uint32_t f = 0; f < m.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) mean_side += std::sqrt(norm2(m.corner(f, (c + 1) % 3) - m.corner(f, c)));
  const double r = sampled.beta_r * mean_side / (3.0 * m.numFaces());
  size_t changed = 0;
  double worst = 0, err_s = 0, err_e = 0;
  for (uint32_t f = 0; f < m.numFaces(); ++f) {
    const Vec3 c = faceCentroid(m, f);
    const double rho = std::hypot(c.x, c.y), cos_v = (rho - R) / std::hypot(rho - R, c.z);
    const double want = 0.5 * (1 / a + cos_v / (R + a * cos_v));
    const double d = std::abs(s[f] - e[f]) * r;
    changed += d > 0;
    worst = std::max(worst, d);
    err_s += std::abs(s[f] - want) * r;
    err_e += std::abs(e[f] - want) * r;
  }
  err_s /= double(m.numFaces());
  err_e /= double(m.numFaces());
  std::printf("[curvature] sampled torus: %zu of %zu faces sampled, |dH| r <= %.3g, "
              "mean |H - H0| r %.4f (exact %.4f)\n",
              changed, m.numFaces(), worst, err_s, err_e);
  EXPECT_GT(changed, m.numFaces() / 2);
  EXPECT_LE(worst, sampled.sample_tolerance);
  EXPECT_LE(err_s, err_e + 0.002);
  // Samples that differ by more than the tolerance leave a face exact.
  CurvatureParams tight;
  tight.sample_tolerance = 1e-3;
  const auto t = meanCurvature(m, Adjacency{}, faces, group, tight);
  size_t changed_tight = 0;
  for (uint32_t f = 0; f < m.numFaces(); ++f) changed_tight += t[f] != e[f];
  EXPECT_LT(changed_tight, changed / 2);
  std::vector<uint32_t> some;
  for (uint32_t f = 0; f < m.numFaces(); f += 37) some.push_back(f);
  const auto part = meanCurvature(m, Adjacency{}, some, group, sampled);
  for (size_t i = 0; i < some.size(); ++i) EXPECT_EQ(0, std::memcmp(&part[i], &s[some[i]], sizeof(double)));
}

// Groups smaller than sample_min_group_faces, or whose spheres hold few
// triangles, are computed exactly, bit for bit.
TEST(DenseCurvatureSample, SmallOrCoarseGroupsAreExact) {
  const Mesh fine = torus(3.0, 1.0, 600, 20);    // ~45 triangles per sphere
  const Mesh coarse = torus(3.0, 1.0, 120, 40);  // regular: ~11 per sphere
  CurvatureParams exact;
  exact.sample_min_ball_faces = 0;
  CurvatureParams big_groups;
  big_groups.sample_min_group_faces = 30000;  // above the fine torus's 24,000 faces
  for (const auto& [m, cp] : {std::pair{&fine, big_groups}, std::pair{&coarse, CurvatureParams{}}}) {
    const std::vector<uint32_t> faces = allFaces(*m);
    const std::vector<int32_t> group(m->numFaces(), 0);
    const auto e = meanCurvature(*m, Adjacency{}, faces, group, exact);
    const auto s = meanCurvature(*m, Adjacency{}, faces, group, cp);
    EXPECT_EQ(0, std::memcmp(e.data(), s.data(), e.size() * sizeof(double)));
  }
}
