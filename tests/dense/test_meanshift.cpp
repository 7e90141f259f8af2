// Paper §5.2: flat-kernel mean shift on synthetic fields with known clusters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "cadseg/dense.h"
#include "cadseg/error.h"

using namespace cadseg;

namespace {

// Grid of points in the square [x0, x0+s] x [0, s] at z = 0 with value c.
void addPatch(std::vector<Vec3>& P, std::vector<double>& c, double x0, double s, int n, double value) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      P.push_back({x0 + s * (i + 0.5) / n, s * (j + 0.5) / n, 0});
      c.push_back(value);
    }
}

// The paper's algorithm, naively: every point a seed, O(n) window sums
// (their count added to *windows when given).
std::vector<std::array<double, 4>> naiveModes(const std::vector<Vec3>& P, const std::vector<double>& c, double hg,
                                              double hc, const MeanShiftParams& mp, size_t* windows = nullptr) {
  std::vector<std::array<double, 4>> modes;
  for (size_t s = 0; s < P.size(); ++s) {
    Vec3 y = P[s];
    double yc = c[s];
    for (int it = 0; it < mp.max_iterations; ++it) {
      Vec3 sp{};
      double sc = 0, n = 0;
      for (size_t i = 0; i < P.size(); ++i)
        if (norm(P[i] - y) <= hg && std::abs(c[i] - yc) <= hc) { sp += P[i]; sc += c[i]; n += 1; }
      if (windows) ++*windows;
      const Vec3 ny = sp / n;
      const double nc = sc / n;
      const bool done = norm(ny - y) <= mp.tolerance * hg && std::abs(nc - yc) <= mp.tolerance * hc;
      y = ny;
      yc = nc;
      if (done) break;
    }
    modes.push_back({y.x, y.y, y.z, yc});
  }
  return modes;
}

}  // namespace

TEST(DenseMeanShift, SeparatesCurvatureLevelsOnAdjacentPatches) {
  std::vector<Vec3> P;
  std::vector<double> c;
  addPatch(P, c, 0.0, 1.0, 20, 1.0);
  addPatch(P, c, 1.0, 1.0, 20, 2.0);  // touching patch, different curvature
  const auto r = meanShift(P, c, 0.3 * 2.0, 0.5, {});
  ASSERT_EQ(r.num_clusters, 2u);
  for (size_t i = 0; i < P.size(); ++i) EXPECT_EQ(r.cluster[i], i < 400 ? 0 : 1);
}

TEST(DenseMeanShift, SameCurvatureFarApartAreDifferentModes) {
  std::vector<Vec3> P;
  std::vector<double> c;
  addPatch(P, c, 0.0, 0.2, 10, 1.0);
  addPatch(P, c, 2.0, 0.2, 10, 1.0);
  addPatch(P, c, 4.0, 0.2, 10, 1.0);
  const auto r = meanShift(P, c, 0.5, 0.5, {});
  ASSERT_EQ(r.num_clusters, 3u);
  for (size_t i = 0; i < P.size(); ++i) EXPECT_EQ(r.cluster[i], static_cast<int32_t>(i / 100));
}

TEST(DenseMeanShift, LongUniformStripIsOneCluster) {
  // A strip 10 long, window 0.6: modes spread along it, chained into one.
  std::vector<Vec3> P;
  std::vector<double> c;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 4; ++j) { P.push_back({10.0 * (i + 0.5) / 400, 0.1 * j, 0}); c.push_back(3.0); }
  const auto r = meanShift(P, c, 0.6, 0.5, {});
  EXPECT_EQ(r.num_clusters, 1u);
}

TEST(DenseMeanShift, EqualsNaiveKernelBelowTheCap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> P;
  std::vector<double> c;
  for (int i = 0; i < 600; ++i) {
    const Vec3 p{u(rng), u(rng), 0.1 * u(rng)};
    P.push_back(p);
    c.push_back((p.x < 0.5 ? 1.0 : 3.0) + 0.2 * u(rng));
  }
  const MeanShiftParams mp;
  const auto r = meanShift(P, c, 0.3, 0.8, mp);
  EXPECT_EQ(r.seeds, P.size());
  const auto modes = naiveModes(P, c, 0.3, 0.8, mp);
  // Clusters of the naive modes with the same rule (transitive closure).
  std::vector<int32_t> lab(P.size(), -1);
  int32_t next = 0;
  for (size_t s = 0; s < P.size(); ++s) {
    if (lab[s] >= 0) continue;
    std::vector<size_t> st{s};
    lab[s] = next;
    while (!st.empty()) {
      const size_t a = st.back();
      st.pop_back();
      for (size_t b = 0; b < P.size(); ++b) {
        if (lab[b] >= 0) continue;
        const double dg = std::sqrt(std::pow(modes[a][0] - modes[b][0], 2) + std::pow(modes[a][1] - modes[b][1], 2) +
                                    std::pow(modes[a][2] - modes[b][2], 2));
        if (dg <= mp.mode_merge * 0.3 && std::abs(modes[a][3] - modes[b][3]) <= mp.mode_merge * 0.8) {
          lab[b] = next;
          st.push_back(b);
        }
      }
    }
    ++next;
  }
  EXPECT_EQ(r.cluster, lab);
  EXPECT_GE(r.num_clusters, 2u);  // the two curvature levels never share a cluster
  for (size_t i = 0; i < P.size(); ++i)
    for (size_t j = 0; j < P.size(); ++j)
      if (r.cluster[i] == r.cluster[j]) { ASSERT_EQ(c[i] < 2, c[j] < 2); }
}

TEST(DenseMeanShift, ThreadCountInvariantWithAndWithoutCap) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> P;
  std::vector<double> c;
  for (int i = 0; i < 5000; ++i) {
    P.push_back({u(rng), u(rng), u(rng)});
    c.push_back(std::floor(4 * u(rng)));
  }
  for (size_t cap : {size_t(100000), size_t(300)}) {
    MeanShiftParams a, b;
    a.threads = 1;
    b.threads = 2;
    a.max_seeds = b.max_seeds = cap;
    const auto ra = meanShift(P, c, 0.2, 0.4, a);
    const auto rb = meanShift(P, c, 0.2, 0.4, b);
    EXPECT_EQ(ra.cluster, rb.cluster);
    EXPECT_EQ(ra.num_clusters, rb.num_clusters);
    if (cap == 300) { EXPECT_LE(ra.seeds, 300u); }
    // Four curvature levels 1 apart with h_c = 0.4: at least four clusters.
    EXPECT_GE(ra.num_clusters, 4u);
  }
}

// Trajectories that reach the same state in the same iteration are followed
// once (src/dense/meanshift.cpp): the clusters are those of every
// trajectory run on its own (the naive kernel's, as above), for fewer
// window sums than the trajectories' iterations added up.
TEST(DenseMeanShift, MeetingTrajectoriesAreFollowedOnce) {
  std::vector<Vec3> P;
  std::vector<double> c;
  addPatch(P, c, 0.0, 1.0, 20, 1.0);
  addPatch(P, c, 1.0, 1.0, 20, 2.0);
  addPatch(P, c, 3.0, 1.0, 20, 1.0);
  const MeanShiftParams mp;
  const auto r = meanShift(P, c, 0.6, 0.5, mp);
  size_t own = 0;  // the iterations of the trajectories run one by one
  naiveModes(P, c, 0.6, 0.5, mp, &own);
  ASSERT_EQ(r.num_clusters, 3u);
  for (size_t i = 0; i < P.size(); ++i) EXPECT_EQ(r.cluster[i], int32_t(i / 400));
  EXPECT_LT(r.windows, 3 * own / 4);  // measured 5184 of 8400
}

TEST(DenseMeanShift, RejectsBadInput) {
  EXPECT_THROW(meanShift({{0, 0, 0}}, {}, 1, 1), Error);
  EXPECT_THROW(meanShift({{0, 0, 0}}, {0.0}, 0, 1), Error);
  EXPECT_THROW(meanShift({{0, 0, 0}}, {NAN}, 1, 1), Error);
  EXPECT_TRUE(meanShift({}, {}, 1, 1).cluster.empty());
}

TEST(DenseMeanShift, IdenticalModesAreOneClusterUnlessModeMergeIsZero) {
  // Two far patches of 3 stacked copies: every trajectory of a patch ends on
  // one bit-identical mode (the patch centre). mode_merge > 0 joins them (one
  // cluster per patch, numbered by first point); 0 joins nothing, so every
  // point keeps its own cluster, as before identical modes were grouped.
  std::vector<Vec3> P;
  std::vector<double> c;
  for (int copy = 0; copy < 3; ++copy) addPatch(P, c, 0.0, 0.2, 4, 1.0);
  for (int copy = 0; copy < 3; ++copy) addPatch(P, c, 5.0, 0.2, 4, 1.0);
  const auto r = meanShift(P, c, 1.0, 0.5, {});
  ASSERT_EQ(r.num_clusters, 2u);
  for (size_t i = 0; i < P.size(); ++i) EXPECT_EQ(r.cluster[i], i < 48 ? 0 : 1);
  MeanShiftParams none;
  none.mode_merge = 0;
  const auto z = meanShift(P, c, 1.0, 0.5, none);
  EXPECT_EQ(z.num_clusters, P.size());
}
