// Paper §3 (src/cluster/split.cpp): the driver: overrides, rules, parameter
// checks, degenerate faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/split.h"
#include "cadseg/synth.h"
#include "cadseg/weld.h"
#include "cluster/split_rules.h"

using namespace cadseg;

namespace {

// A strip of n long thin triangles (sparse-like) next to a fan of small
// regular triangles (dense-like), in the unit box; plus degenerate faces.
Mesh mixedMesh() {
  Mesh m;
  // Sparse: a 1 x 0.1 strip split into 2 long triangles per cell, 10 cells along y.
  auto add = [&](Vec3 a, Vec3 b, Vec3 c) {
    const uint32_t i = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(a); m.positions.push_back(b); m.positions.push_back(c);
    m.triangles.push_back({i, i + 1, i + 2});
  };
  for (int j = 0; j < 10; ++j) {
    const double y0 = 0.02 * j, y1 = y0 + 0.02;
    add({0, y0, 0}, {1, y0, 0}, {1, y1, 0});
    add({0, y0, 0}, {1, y1, 0}, {0, y1, 0});
  }
  // Dense: a grid of small near-equilateral-ish triangles, 0.01 cells.
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = 0.5 + 0.01 * i, y = 0.5 + 0.01 * j;
      add({x, y, 0.1}, {x + 0.01, y, 0.1}, {x + 0.01, y + 0.01, 0.1});
      add({x, y, 0.1}, {x + 0.01, y + 0.01, 0.1}, {x, y + 0.01, 0.1});
    }
  return m;
}

}  // namespace

TEST(Split, OverridesAndRules) {
  const Mesh m = mixedMesh();
  Adjacency adj;
  adj.pair.assign(3 * m.numFaces(), kNone);
  adj.edge_of.assign(3 * m.numFaces(), kNone);
  adj.edge_offsets = {0};
  for (SplitRule rule : {SplitRule::Paper, SplitRule::Robust}) {
    SplitParams p;
    p.rule = rule;
    p.tiny_area = 0;
    const SplitResult r = splitSparseDense(m, adj, p);
    ASSERT_EQ(r.dense.size(), m.numFaces());
    for (size_t f = 0; f < 20; ++f) EXPECT_EQ(r.dense[f], 0) << f;
    for (size_t f = 20; f < m.numFaces(); ++f) EXPECT_EQ(r.dense[f], 1) << f;
    EXPECT_EQ(r.dense_count, 200u);
    EXPECT_EQ(r.threshold_index, 200u);
    EXPECT_GT(r.threshold_log_m, std::log(0.5e-4));
    EXPECT_LT(r.threshold_log_m, std::log(0.01));
  }
  SplitParams p;
  p.tiny_area = 0;
  p.log_m_threshold = -100.0;
  SplitResult r = splitSparseDense(m, adj, p);
  EXPECT_EQ(r.dense_count, 0u);
  p.log_m_threshold = 100.0;
  r = splitSparseDense(m, adj, p);
  EXPECT_EQ(r.dense_count, m.numFaces());
  EXPECT_EQ(r.threshold_index, m.numFaces());
  p.log_m_threshold.reset();
  p.no_split = true;
  r = splitSparseDense(m, adj, p);
  EXPECT_EQ(r.dense_count, 0u);
  // Paper default tiny_area 1e-5: the dense cells (area 5e-5) stay in.
  p = SplitParams{};
  r = splitSparseDense(m, adj, p);
  EXPECT_TRUE(r.tiny.empty());
  EXPECT_EQ(r.dense_count, 200u);
}

TEST(Split, RejectsBadParams) {
  const Mesh m = mixedMesh();
  Adjacency adj;
  adj.pair.assign(3 * m.numFaces(), kNone);
  adj.edge_of.assign(3 * m.numFaces(), kNone);
  SplitParams p;
  p.tiny_area = -1;
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  p = SplitParams{};
  p.log_m_threshold = std::nan("");
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  for (double bad : {-0.1, std::nan(""), HUGE_VAL}) {
    p = SplitParams{};
    p.doubly_curved_ratio = bad;
    EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  }
  p = SplitParams{};
  p.doubly_curved_min_deg = 90;
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  p = SplitParams{};
  p.doubly_curved_smooth_deg = 0;
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  for (double bad : {-1.0, 90.0, std::nan("")}) {
    p = SplitParams{};
    p.doubly_curved_plane_deg = bad;
    EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  }
  Adjacency wrong;
  EXPECT_THROW(splitSparseDense(m, wrong, SplitParams{}), Error);
}

TEST(Split, DegenerateFaceTakesNeighboursSide) {
  // A grid of small dense cells with one collapsed triangle sharing their
  // edges, and a far strip of long sparse faces.
  Mesh m = mixedMesh();
  // Collapsed face on the dense grid's corner edge (vertices of face 20).
  const Tri t = m.triangles[20];
  m.triangles.push_back({t[1], t[0], t[0]});
  const Adjacency adj = buildAdjacency(m);
  for (bool by_nb : {false, true}) {
    SplitParams p;
    p.tiny_by_neighbours = by_nb;
    const SplitResult r = splitSparseDense(m, adj, p);
    ASSERT_EQ(r.degenerate.size(), 1u);
    EXPECT_EQ(r.degenerate[0], m.numFaces() - 1);
    EXPECT_EQ(r.dense.back(), 1);
    for (double v : r.log_m) EXPECT_TRUE(std::isfinite(v));
  }
}

// A manual line moves the robust rule's Otsu line only: the rule's own
// value given by hand gives the automatic split (flat and doubly-curved
// tests included), on every catalogue part.
TEST(Split, ManualLineAtTheAutomaticValueGivesTheAutomaticSplit) {
  size_t flat_parts = 0, doubly_parts = 0;
  for (const FixtureEntry& e : fixtureCatalog()) {
    if (e.name == "plate_1m") continue;  // a benchmark, 1M triangles
    const Mesh s = normalized(e.make().mesh);
    const Adjacency adj = buildAdjacency(s);
    SplitParams p;
    const SplitResult a = splitSparseDense(s, adj, p);
    p.log_m_threshold = a.threshold_log_m;
    const SplitResult m = splitSparseDense(s, adj, p);
    EXPECT_EQ(m.dense, a.dense) << e.name;
    EXPECT_EQ(m.threshold_index, a.threshold_index) << e.name;
    EXPECT_EQ(m.flat_sparse, a.flat_sparse) << e.name;
    EXPECT_EQ(m.doubly_curved, a.doubly_curved) << e.name;
    flat_parts += a.flat_sparse > 0;
    doubly_parts += !a.doubly_curved.empty();
  }
  // The extra tests did change some parts' split, so the check has teeth.
  EXPECT_GT(flat_parts, 0u);
  EXPECT_GT(doubly_parts, 0u);
}
