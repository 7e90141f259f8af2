// Paper §3 (src/cluster/metric.cpp): the metric m and its log per face, and
// the sort by log m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/split.h"
#include "cadseg/weld.h"
#include "cluster/split_rules.h"

using namespace cadseg;

namespace {

Mesh triangleMesh(std::vector<std::array<Vec3, 3>> tris) {
  Mesh m;
  for (auto& t : tris) {
    const uint32_t b = static_cast<uint32_t>(m.positions.size());
    for (auto& p : t) m.positions.push_back(p);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

}  // namespace

TEST(LogMetric, HandMadeTriangles) {
  // Right triangle with legs 1 and 2: area 1, edges 1, 2, sqrt 5: ratio sqrt5.
  // Equilateral with side s: area sqrt3/4 s^2, ratio 1.
  const double s = 0.1;
  Mesh m = triangleMesh({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 2, 0}},
                         {Vec3{0, 0, 0}, Vec3{s, 0, 0}, Vec3{s / 2, s * std::sqrt(3.0) / 2, 0}},
                         {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0.01, 0}}});
  std::vector<uint32_t> deg;
  const auto lm = logMetric(m, &deg);
  ASSERT_EQ(lm.size(), 3u);
  EXPECT_NEAR(lm[0], std::log(1.0 * std::sqrt(5.0)), 1e-12);
  EXPECT_NEAR(lm[1], std::log(std::sqrt(3.0) / 4 * s * s), 1e-12);
  const double hyp = std::hypot(1.0, 0.01);
  EXPECT_NEAR(lm[2], std::log(0.5 * 0.01 * hyp / 0.01), 1e-12);
  EXPECT_TRUE(deg.empty());
}

TEST(LogMetric, DegenerateFacesAreFiniteAndReported) {
  Mesh m = triangleMesh({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},
                         {Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 1, 0}},     // zero-length edge
                         {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}},     // collinear: zero area
                         {Vec3{1, 1, 1}, Vec3{1, 1, 1}, Vec3{1, 1, 1}}});   // a point
  std::vector<uint32_t> deg;
  const auto lm = logMetric(m, &deg);
  for (double v : lm) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(deg, (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(lm[1], kDegenerateLogM);
  EXPECT_EQ(lm[2], kDegenerateLogM);
  EXPECT_EQ(lm[3], kDegenerateLogM);
}

TEST(SortByLogM, SameAsComparisonSort) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const size_t n = rng() % 5000;
    std::vector<double> lm(n);
    for (auto& x : lm) {
      const int k = static_cast<int>(rng() % 4);
      x = k == 0 ? std::floor(std::normal_distribution<double>(0, 4)(rng))  // ties, signs, zeros
          : k == 1 ? kDegenerateLogM
                   : std::normal_distribution<double>(-10, 5)(rng);
    }
    std::vector<uint8_t> left_out(n);
    for (auto& b : left_out) b = rng() % 5 == 0;
    std::vector<uint32_t> expect;
    for (uint32_t f = 0; f < n; ++f)
      if (!left_out[f]) expect.push_back(f);
    std::sort(expect.begin(), expect.end(),
              [&](uint32_t a, uint32_t b) { return lm[a] != lm[b] ? lm[a] < lm[b] : a < b; });
    EXPECT_EQ(detail::sortByLogM(lm, &left_out), expect);
    std::vector<uint32_t> all(n);
    for (uint32_t f = 0; f < n; ++f) all[f] = f;
    std::sort(all.begin(), all.end(), [&](uint32_t a, uint32_t b) { return lm[a] != lm[b] ? lm[a] < lm[b] : a < b; });
    EXPECT_EQ(detail::sortByLogM(lm), all);
  }
}

TEST(LogMetric, SameBitsAsTheDefinitionAndAreas) {
  // m = area * longest / shortest edge, computed plainly; the one-pass
  // metric must give the same doubles, and the same areas as faceAreas.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  Mesh m;
  for (int i = 0; i < 3000; ++i) m.positions.push_back({u(rng), u(rng), 0.01 * u(rng)});
  for (int i = 0; i < 3000; ++i)
    m.triangles.push_back({static_cast<uint32_t>(rng() % 3000), static_cast<uint32_t>(rng() % 3000),
                           static_cast<uint32_t>(rng() % 3000)});
  std::vector<double> lm, area;
  std::vector<uint32_t> deg;
  detail::logMetricAndArea(m, lm, &area, &deg);
  EXPECT_EQ(area, faceAreas(m));
  EXPECT_EQ(lm, logMetric(m));
  for (size_t f = 0; f < m.numFaces(); ++f) {
    const Vec3 &a = m.corner(f, 0), &b = m.corner(f, 1), &c = m.corner(f, 2);
    const double l0 = norm(b - a), l1 = norm(c - b), l2 = norm(a - c);
    const double lmin = std::min({l0, l1, l2}), lmax = std::max({l0, l1, l2});
    const double ar = 0.5 * norm(cross(b - a, c - a));
    const double expect = lmin > 0 && ar > 0 ? std::log(ar) + std::log(lmax / lmin) : kDegenerateLogM;
    EXPECT_EQ(lm[f], expect) << f;
  }
}
