// Facet chains (beyond the paper; paper §4.3's α_angle rule): a coarsely
// tessellated smooth surface (a B-spline extrusion, a torus) exported as
// strips of planar quads gives chains of tiny planes meeting at small
// turns. Chains of at least facet_chain_min plane regions of at most
// facet_max_faces faces each, joined across boundaries turning less than
// facet_turn_deg, become one region (refitted by refit.cpp, freeform if
// nothing fits). A larger plane region counts as a facet too when it is a
// narrow strip (each face has a vertex on the region's rim) whose vertices
// are off its plane by more than CAD precision: a fine tessellation's chord
// pieces of a narrow curved band (a chamfer cone a few rows wide) pass §4's
// coplanar tests a few columns at a time, while a true planar face's
// vertices lie on its plane to float noise (include/cadseg/typing.h).
#include <cmath>
#include <map>

#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

void chainFacets(const Context& cx, State& st) {
  const TypingParams& p = cx.p;
  RegionGraph& g = *st.graph;
  // Narrow: every face has a vertex on the region's rim (a side on a
  // boundary or a face of another root), as in a strip at most two rows wide.
  std::vector<uint32_t> stamp(cx.m.positions.size(), 0);
  uint32_t cur = 0;
  auto narrow = [&](int32_t r) {
    ++cur;
    for (uint32_t f : g.faces[r])
      for (uint32_t c = 0; c < 3; ++c) {
        const uint32_t o = cx.adj.pair[3 * f + c];
        if (o == kNone || st.rof[o / 3] < 0 || g.find(st.rof[o / 3]) != r)
          stamp[cx.m.triangles[f][c]] = stamp[cx.m.triangles[f][(c + 1) % 3]] = cur;
      }
    for (uint32_t f : g.faces[r]) {
      const auto& t = cx.m.triangles[f];
      if (stamp[t[0]] != cur && stamp[t[1]] != cur && stamp[t[2]] != cur) return false;
    }
    return true;
  };
  // is_facet: 1 small, 2 a narrow inexact strip, whose normals spread over
  // spread[r] radians (twice the largest angle to its plane's normal). Not
  // a union: it keeps its largest member's plane, which is not its fit (a
  // coarse cylinder's chord quads merged as one).
  std::vector<uint8_t> is_facet(g.size(), 0);
  std::vector<double> spread(g.size(), 0.0);
  for (int32_t r = 0; r < g.size(); ++r) {
    if (g.find(r) != r || g.prim[r].type != SurfaceType::Plane || g.faces[r].empty()) continue;
    if (g.faces[r].size() <= p.facet_max_faces) {
      is_facet[r] = 1;
    } else if (p.exact_type_tol > 0 && g.united[r].size() == 1 && narrow(r)) {
      const double exact = exactTolerance(p, g.size(r));
      if (maxDeviation(cx.m, g.faces[r], g.prim[r], exact) <= exact) continue;
      is_facet[r] = 2;
      double min_cos = 1;
      for (uint32_t f : g.faces[r])  // a zero-area face has no normal (planeNormalsAgree skips it too)
        if (cx.fm.area[f] > 0) min_cos = std::min(min_cos, std::abs(dot(cx.fm.normal[f], g.prim[r].axis)));
      spread[r] = 2 * std::acos(std::min(1.0, min_cos));
    }
  }
  auto facet = [&](int32_t r) { return is_facet[r] != 0; };
  // Chord strips of one arc turn at a join by about their own span (the
  // span plus one facet step, at most twice the span): a strip meeting a
  // neighbour at a sharper turn is a real face's chord, not a piece of this.
  auto strip_joins = [&](int32_t r, double turn) { return is_facet[r] != 2 || turn <= 2 * spread[r]; };
  UnionFind link(static_cast<size_t>(g.size()));  // chains over region roots
  std::vector<uint8_t> linked(g.size(), 0);
  for (const Boundary& bd : g.boundaries(cx.adj, cx.fm, st.rof, st.body)) {
    const int32_t a = g.find(bd.a), c = g.find(bd.c);
    if (a == c || !facet(a) || !facet(c) || bd.turn * 180.0 / M_PI >= p.facet_turn_deg) continue;
    if (!strip_joins(a, bd.turn) || !strip_joins(c, bd.turn)) continue;
    if ((is_facet[a] == 2 || is_facet[c] == 2) &&
        std::max(g.area[a], g.area[c]) > p.facet_strip_area_ratio * std::min(g.area[a], g.area[c]))
      continue;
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
