// Paper §3 (src/cluster/paper_rule.cpp): the paper's clustering against a
// brute-force reference.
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

TEST(PaperClustering, MatchesBruteForceOnRandomInputs) {
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 400; ++trial) {
    const size_t n = 1 + rng() % 120;
    std::vector<double> v(n);
    const int kind = trial % 4;
    for (auto& x : v) {
      if (kind == 0) x = std::normal_distribution<double>(-8, 3)(rng);                // continuous
      else if (kind == 1) x = std::floor(std::uniform_real_distribution<double>(-5, 5)(rng));  // many ties
      else if (kind == 2) x = 0.5 * static_cast<double>(rng() % 7);                   // equal gaps: distance ties
      else x = (rng() % 3 == 0 ? -14.0 : -3.0) + std::normal_distribution<double>(0, 0.7)(rng);  // bimodal
    }
    std::sort(v.begin(), v.end());
    EXPECT_EQ(paperDividingIndex(v), detail::paperDividingIndexBruteForce(v)) << "trial " << trial << " n " << n;
  }
}

TEST(PaperClustering, SmallCasesAndTwoModes) {
  EXPECT_EQ(paperDividingIndex({}), 0u);
  EXPECT_EQ(paperDividingIndex({1.0}), 0u);
  EXPECT_EQ(paperDividingIndex({1.0, 2.0}), 1u);
  // Two tight groups far apart: the division falls between them.
  std::vector<double> v;
  for (int i = 0; i < 30; ++i) v.push_back(-12 + 0.01 * i);
  for (int i = 0; i < 20; ++i) v.push_back(-4 + 0.01 * i);
  EXPECT_EQ(paperDividingIndex(v), 30u);
  EXPECT_EQ(detail::paperDividingIndexBruteForce(v), 30u);
  // A lone outlier far above: the paper's rule takes it alone as the upper
  // cluster (the failure the robust rule avoids).
  v.push_back(10.0);
  EXPECT_EQ(paperDividingIndex(v), 50u);
  std::vector<double> w(v.size(), 1.0);
  EXPECT_EQ(detail::robustDividingIndex(v, w), 30u);
}

TEST(PaperClustering, RejectsUnsortedOrNonFinite) {
  EXPECT_THROW(paperDividingIndex({2.0, 1.0}), Error);
  EXPECT_THROW(paperDividingIndex({1.0, std::nan("")}), Error);
  EXPECT_THROW(paperDividingIndex({1.0, INFINITY}), Error);
}

namespace {

std::vector<double> randomSorted(std::mt19937_64& rng, size_t n, int kind) {
  std::vector<double> v(n);
  for (auto& x : v) {
    if (kind == 0) x = std::normal_distribution<double>(-8, 3)(rng);
    else if (kind == 1) x = std::floor(std::uniform_real_distribution<double>(-5, 5)(rng));
    else if (kind == 2) x = 0.5 * static_cast<double>(rng() % 7);
    else if (kind == 3) x = (rng() % 3 == 0 ? -14.0 : -3.0) + std::normal_distribution<double>(0, 0.7)(rng);
    else x = -10.0 + 0.1 * static_cast<double>(rng() % 40);  // inexact values with equal gaps
  }
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

// Both implementations behind paperDividingIndex, each against the
// reference: the O(n) local-minimum merging (where it accepts the input) and
// the exact heap (always).
TEST(PaperClustering, ChainAndHeapMatchBruteForce) {
  std::mt19937_64 rng(777);
  int chain_used = 0, chain_refused = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const size_t n = 1 + rng() % 200;
    const auto v = randomSorted(rng, n, trial % 5);
    const size_t ref = detail::paperDividingIndexBruteForce(v);
    EXPECT_EQ(detail::paperDividingIndexHeap(v), ref) << "trial " << trial;
    const size_t k = detail::paperDividingIndexChain(v);
    if (k == detail::kNoIndex) {
      ++chain_refused;
    } else {
      ++chain_used;
      EXPECT_EQ(k, ref) << "trial " << trial;
    }
    EXPECT_EQ(paperDividingIndex(v), ref) << "trial " << trial;
  }
  // Both paths are exercised: continuous values pass the chain, equal
  // values make it hand over to the heap.
  EXPECT_GT(chain_used, 500);
  EXPECT_GT(chain_refused, 50);
}
