// src/dense/bvh.cpp: the triangle AABB tree's box and ball queries against
// brute force over every triangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "dense/bvh.h"
#include "dense_fixtures.h"
#include "mesh_builder.h"

using namespace cadseg;

namespace {

// Distance from c to the exact (double) bounding box of triangle f.
double boxDistance(const Mesh& m, size_t f, const Vec3& c) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({m.corner(f, 0)[k], m.corner(f, 1)[k], m.corner(f, 2)[k]});
    const double hi = std::max({m.corner(f, 0)[k], m.corner(f, 1)[k], m.corner(f, 2)[k]});
    const double e = std::max({lo - c[k], c[k] - hi, 0.0});
    d2 += e * e;
  }
  return std::sqrt(d2);
}

// Random triangles in the unit cube, edges up to 0.1 (a soup, fixed seed).
Mesh randomSoup(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), d(-0.05, 0.05);
  std::vector<std::array<Vec3, 3>> tris(n);
  for (auto& t : tris) {
    const Vec3 a{u(rng), u(rng), u(rng)};
    t = {a, a + Vec3{d(rng), d(rng), d(rng)}, a + Vec3{d(rng), d(rng), d(rng)}};
  }
  return test::soup(tris);
}

}  // namespace

TEST(TriangleBvh, BallQueryMatchesBruteForce) {
  const Mesh m = randomSoup(3000, 7);
  const dense::TriangleBvh bvh(m);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.1, 1.1), rad(0.0, 0.3);
  std::vector<uint32_t> got;
  for (int q = 0; q < 200; ++q) {
    const Vec3 c{u(rng), u(rng), u(rng)};
    const double r = rad(rng);
    got.clear();
    bvh.queryBall(c, r, got);
    const std::set<uint32_t> s(got.begin(), got.end());
    ASSERT_EQ(s.size(), got.size()) << "duplicates";
    for (size_t f = 0; f < m.numFaces(); ++f) {
      const double dist = boxDistance(m, f, c);
      // Every triangle whose box meets the ball is found; the float boxes
      // are rounded outwards, so only boxes within float rounding of the
      // ball may come in addition.
      if (dist <= r) {
        EXPECT_TRUE(s.count(uint32_t(f))) << "query " << q << " misses face " << f;
      }
      if (s.count(uint32_t(f))) {
        EXPECT_LE(dist, r + 1e-6) << "query " << q << " returns far face " << f;
      }
    }
  }
}

// Whole subtrees inside the ball are listed at once: the list keeps the
// tree order that the box query (which tests every triangle) gives.
TEST(TriangleBvh, BallQueryKeepsTreeOrder) {
  const Mesh m = randomSoup(3000, 7);
  const dense::TriangleBvh bvh(m);
  std::vector<uint32_t> tree;
  bvh.query({-1, -1, -1}, {2, 2, 2}, tree);
  ASSERT_EQ(tree.size(), m.numFaces());
  std::vector<size_t> pos(m.numFaces());
  for (size_t i = 0; i < tree.size(); ++i) pos[tree[i]] = i;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.2, 0.8), rad(0.1, 0.5);
  size_t longest = 0;
  for (int q = 0; q < 100; ++q) {
    std::vector<uint32_t> got;
    bvh.queryBall({u(rng), u(rng), u(rng)}, rad(rng), got);
    for (size_t i = 1; i < got.size(); ++i) ASSERT_LT(pos[got[i - 1]], pos[got[i]]) << "query " << q;
    longest = std::max(longest, got.size());
  }
  EXPECT_GT(longest, 1000u);  // balls that hold whole subtrees
}

TEST(TriangleBvh, BallQueryWithLimitStopsOnlyAboveIt) {
  // With a limit the query says whether the whole set is larger than it;
  // when it is not, the set is the unlimited one, in the same order.
  const Mesh m = randomSoup(3000, 7);
  const dense::TriangleBvh bvh(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 1.1), rad(0.0, 0.3);
  std::uniform_int_distribution<size_t> lim(0, 400);
  int stopped = 0, whole = 0;
  for (int q = 0; q < 300; ++q) {
    const Vec3 c{u(rng), u(rng), u(rng)};
    const double r = rad(rng);
    const size_t limit = lim(rng);
    std::vector<uint32_t> all, some;
    EXPECT_TRUE(bvh.queryBall(c, r, all));
    const bool complete = bvh.queryBall(c, r, some, limit);
    EXPECT_EQ(complete, all.size() <= limit) << "query " << q;
    if (complete) {
      EXPECT_EQ(some, all);
      ++whole;
    } else {
      EXPECT_GT(some.size(), limit);
      ++stopped;
    }
  }
  EXPECT_GT(stopped, 20);
  EXPECT_GT(whole, 20);
}

TEST(TriangleBvh, BoxQueryMatchesBruteForce) {
  const Mesh m = randomSoup(2000, 3);
  const dense::TriangleBvh bvh(m, 2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 1.1), ext(0.0, 0.3);
  std::vector<uint32_t> got;
  for (int q = 0; q < 200; ++q) {
    const Vec3 lo{u(rng), u(rng), u(rng)};
    const Vec3 hi = lo + Vec3{ext(rng), ext(rng), ext(rng)};
    got.clear();
    bvh.query(lo, hi, got);
    const std::set<uint32_t> s(got.begin(), got.end());
    ASSERT_EQ(s.size(), got.size()) << "duplicates";
    for (size_t f = 0; f < m.numFaces(); ++f) {
      // Separation of the triangle's exact box from the query box (0 when they meet).
      double gap = 0;
      for (int k = 0; k < 3; ++k) {
        const double tlo = std::min({m.corner(f, 0)[k], m.corner(f, 1)[k], m.corner(f, 2)[k]});
        const double thi = std::max({m.corner(f, 0)[k], m.corner(f, 1)[k], m.corner(f, 2)[k]});
        gap = std::max({gap, tlo - hi[k], lo[k] - thi});
      }
      if (gap <= 0) {
        EXPECT_TRUE(s.count(uint32_t(f))) << "query " << q << " misses face " << f;
      }
      if (s.count(uint32_t(f))) {
        EXPECT_LE(gap, 1e-6) << "query " << q << " returns far face " << f;
      }
    }
  }
}

TEST(TriangleBvh, SphereNeighbourhoodAndEmptyMesh) {
  // Icosphere R = 1: a ball of radius 0.3 about a surface point holds every
  // triangle with a corner inside it, and none wholly farther than 0.3 + edge.
  const Mesh m = testing_dense::icosphere(1.0, 12);
  const dense::TriangleBvh bvh(m);
  const Vec3 p = normalized(Vec3{1, 2, 3});
  std::vector<uint32_t> got;
  bvh.queryBall(p, 0.3, got);
  const std::set<uint32_t> s(got.begin(), got.end());
  for (size_t f = 0; f < m.numFaces(); ++f) {
    double nearest = 1e300;
    for (int c = 0; c < 3; ++c) nearest = std::min(nearest, norm(m.corner(f, c) - p));
    if (nearest <= 0.3) { EXPECT_TRUE(s.count(uint32_t(f))); }
    if (nearest > 0.3 + 0.2) { EXPECT_FALSE(s.count(uint32_t(f))); }
  }
  // Deterministic: the same query twice gives the same order.
  std::vector<uint32_t> again;
  bvh.queryBall(p, 0.3, again);
  EXPECT_EQ(got, again);

  const dense::TriangleBvh none{Mesh{}};
  got.clear();
  none.queryBall({0, 0, 0}, 1.0, got);
  none.query({0, 0, 0}, {1, 1, 1}, got);
  EXPECT_TRUE(got.empty());
}

TEST(TriangleBvh, SubsetReturnsOnlyItsFaces) {
  const Mesh m = randomSoup(2000, 5);
  std::vector<uint32_t> subset;
  for (uint32_t f = 0; f < m.numFaces(); f += 3) subset.push_back(f);
  const dense::TriangleBvh bvh(m, subset);
  const dense::TriangleBvh full(m);
  std::vector<uint32_t> got, want;
  for (int q = 0; q < 50; ++q) {
    const Vec3 c{0.02 * q, 0.5, 0.5};
    got.clear();
    want.clear();
    bvh.queryBall(c, 0.2, got);
    full.queryBall(c, 0.2, want);
    std::sort(got.begin(), got.end());
    std::vector<uint32_t> expect;
    for (uint32_t f : want)
      if (f % 3 == 0) expect.push_back(f);
    std::sort(expect.begin(), expect.end());
    ASSERT_EQ(got, expect) << "query " << q;
  }
}
