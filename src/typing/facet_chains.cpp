// Facet chains (beyond the paper; paper §4.3's α_angle rule): a coarsely
// tessellated smooth surface (a B-spline extrusion, a torus) exported as
// strips of planar quads gives chains of tiny planes meeting at small
// turns. Chains of at least facet_chain_min plane regions of at most
// facet_max_faces faces each, joined across boundaries turning less than
// facet_turn_deg, become one region (refitted by refit.cpp, freeform if
// nothing fits).
#include <cmath>
#include <map>

#include "typing/passes.h"

namespace cadseg::typing {

void chainFacets(const Context& cx, State& st) {
  const TypingParams& p = cx.p;
  RegionGraph& g = *st.graph;
  auto facet = [&](int32_t r) { return g.prim[r].type == SurfaceType::Plane && g.faces[r].size() <= p.facet_max_faces; };
  UnionFind link(static_cast<size_t>(g.size()));  // chains over region roots
  std::vector<uint8_t> linked(g.size(), 0);
  for (const Boundary& bd : g.boundaries(cx.adj, cx.fm, st.rof, st.body)) {
    const int32_t a = g.find(bd.a), c = g.find(bd.c);
    if (a == c || !facet(a) || !facet(c) || bd.turn * 180.0 / M_PI >= p.facet_turn_deg) continue;
    link.unite(uint32_t(a), uint32_t(c));
    linked[a] = linked[c] = 1;
  }
  std::map<uint32_t, std::vector<int32_t>> chains;  // by smallest member, members ascending
  for (int32_t r = 0; r < g.size(); ++r)
    if (linked[r]) chains[link.find(uint32_t(r))].push_back(r);
  for (auto& [head, members] : chains) {
    if (members.size() < p.facet_chain_min) continue;
    int32_t root = members[0];
    for (int32_t r : members)
      if (g.area[r] > g.area[root]) root = r;
    for (int32_t r : members)
      if (r != root) g.unite(r, root);
    g.setPrim(root, Primitive{});  // freeform until refitted
  }
}

}  // namespace cadseg::typing
