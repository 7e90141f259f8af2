// src/dense/kdtree.cpp: PointIndex radius queries and the WindowSumTree's
// flat-kernel window sums against brute force.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "dense/kdtree.h"

using namespace cadseg;

TEST(PointIndex, RadiusMatchesBruteForceAscending) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::array<double, 4>> pts(2000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng), u(rng)};
  const dense::PointIndex<4> index(pts);
  EXPECT_EQ(index.size(), pts.size());
  std::vector<uint32_t> got;
  for (int q = 0; q < 100; ++q) {
    const std::array<double, 4> c = {u(rng), u(rng), u(rng), u(rng)};
    const double r = 0.05 + 0.25 * u(rng);
    index.radius(c, r, got);
    std::vector<uint32_t> want;
    for (size_t i = 0; i < pts.size(); ++i) {
      double d2 = 0;
      for (int k = 0; k < 4; ++k) d2 += (pts[i][k] - c[k]) * (pts[i][k] - c[k]);
      if (d2 <= r * r) want.push_back(uint32_t(i));
    }
    EXPECT_EQ(got, want) << "query " << q;  // same set, ascending
  }
}

TEST(PointIndex, ThreeDimensionsEmptyAndNegativeRadius) {
  const dense::PointIndex<3> index({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}});
  std::vector<uint32_t> got{99};
  index.radius({0, 0, 0}, 1.5, got);
  EXPECT_EQ(got, (std::vector<uint32_t>{0, 1}));
  index.radius({0, 0, 0}, -1, got);
  EXPECT_TRUE(got.empty());
  const dense::PointIndex<3> none({});
  none.radius({0, 0, 0}, 10, got);
  EXPECT_TRUE(got.empty());
}

TEST(WindowSumTree, WindowSumsMatchBruteForce) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1), cu(-5, 5);
  std::vector<Vec3> P(3000);
  std::vector<double> c(P.size());
  for (size_t i = 0; i < P.size(); ++i) {
    P[i] = {u(rng), u(rng), u(rng)};
    c[i] = cu(rng);
  }
  // Whatever the c scale the tree splits by (the mean shift passes
  // h_g / h_c): the same sums.
  for (double c_scale : {0.05, 1.0, 20.0}) {
    const dense::WindowSumTree tree(P, c, c_scale);
    for (int q = 0; q < 100; ++q) {
      const Vec3 y{u(rng), u(rng), u(rng)};
      const double yc = cu(rng), hg = 0.05 + 0.3 * u(rng), hc = 0.2 + 2 * u(rng);
      const auto s = tree.window(y, yc, hg, hc);
      double cnt = 0, sc = 0;
      Vec3 sp{};
      for (size_t i = 0; i < P.size(); ++i)
        if (norm2(P[i] - y) <= hg * hg && std::abs(c[i] - yc) <= hc) {
          cnt += 1;
          sp += P[i];
          sc += c[i];
        }
      ASSERT_EQ(s.count, cnt) << "query " << q;  // every point inside both windows, once
      EXPECT_NEAR(s.p.x, sp.x, 1e-9 * (1 + cnt));
      EXPECT_NEAR(s.p.y, sp.y, 1e-9 * (1 + cnt));
      EXPECT_NEAR(s.p.z, sp.z, 1e-9 * (1 + cnt));
      EXPECT_NEAR(s.c, sc, 1e-9 * (1 + cnt));
    }
    // A window holding everything sums every point.
    const auto all = tree.window({0.5, 0.5, 0.5}, 0, 10, 10);
    EXPECT_EQ(all.count, double(P.size()));
  }
  const dense::WindowSumTree none({}, {}, 1.0);
  EXPECT_EQ(none.window({0, 0, 0}, 0, 1, 1).count, 0.0);
}
