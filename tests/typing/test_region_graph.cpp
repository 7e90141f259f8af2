// The region graph of the typing merges (src/typing/region_graph.cpp) on a
// box: six planes, twelve edges with known lengths and right angles.
#include <gtest/gtest.h>

#include <cmath>

#include "cadseg/synth.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

// A 40 x 30 x 20 box, its sides as regions, typed, with its graph.
struct BoxGraph {
  test::PassRig rig{normalized(box(40, 30, 20).mesh), box(40, 30, 20).segment};
  typing::RegionGraph& g;
  BoxGraph() : g(build(rig)) {}
  static typing::RegionGraph& build(test::PassRig& r) {
    r.typeAll();
    typing::buildGraph(r.cx(), *r.st);
    return *r.st->graph;
  }
};

}  // namespace

TEST(RegionGraph, BoxBoundariesAreTheTwelveEdgesAtRightAngles) {
  BoxGraph bg;
  test::PassRig& rig = bg.rig;
  typing::RegionGraph& g = bg.g;
  ASSERT_EQ(g.size(), 6);
  const auto bs = g.boundaries(rig.adj, rig.fm, rig.st->rof, rig.st->body);
  ASSERT_EQ(bs.size(), 12u);
  double total = 0;
  for (size_t i = 0; i < bs.size(); ++i) {
    EXPECT_LT(bs[i].a, bs[i].c);
    EXPECT_NEAR(bs[i].turn, M_PI / 2, 1e-9);
    if (i > 0) { EXPECT_LE(bs[i - 1].neg_len, bs[i].neg_len); }  // longest first
    total -= bs[i].neg_len;
  }
  // Scaled frame: edges 1, 0.75, 0.5, four of each.
  EXPECT_NEAR(total, 4 * (1.0 + 0.75 + 0.5), 1e-12);
  EXPECT_NEAR(-bs.front().neg_len, 1.0, 1e-12);
  EXPECT_NEAR(-bs.back().neg_len, 0.5, 1e-12);
}

TEST(RegionGraph, UniteKeepsTheChosenRootAndAccumulates) {
  BoxGraph bg;
  test::PassRig& rig = bg.rig;
  typing::RegionGraph& g = bg.g;
  const auto bs = g.boundaries(rig.adj, rig.fm, rig.st->rof, rig.st->body);
  const int32_t a = bs[0].a, c = bs[0].c;  // two faces sharing an edge of length 1
  const double area = g.area[a] + g.area[c];
  const size_t nfaces = g.faces[a].size() + g.faces[c].size();
  // The larger index becomes the root: UnionFind::unite would pick the smaller.
  g.unite(a, c);
  EXPECT_EQ(g.find(a), c);
  EXPECT_EQ(g.find(c), c);
  EXPECT_DOUBLE_EQ(g.area[c], area);
  EXPECT_EQ(g.faces[c].size(), nfaces);
  EXPECT_TRUE(g.faces[a].empty());
  EXPECT_EQ(g.united[c].size(), 2u);
  EXPECT_NEAR(g.size(c), std::sqrt(1.0 + 0.75 * 0.75 + 0.5 * 0.5), 1e-12);  // two adjacent sides span the box
  // Their shared edge is gone, and the two end faces touching both now have one boundary each with c.
  const auto after = g.boundaries(rig.adj, rig.fm, rig.st->rof, rig.st->body);
  EXPECT_EQ(after.size(), 9u);
  for (const auto& b : after) EXPECT_TRUE(b.a != a && b.c != a);
}
