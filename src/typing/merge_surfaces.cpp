// Same-surface merging (beyond the paper) over the region adjacency graph:
// pairs in order of decreasing shared boundary length; the smaller side's
// vertices are tested against the larger side's primitive; smooth coaxial
// rows go to the torus-row chains (row_chains.cpp); unions of cylinder or
// cone pieces that are a torus or sphere to CAD precision take it, and the
// rounds run again.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <unordered_map>

#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

namespace {

bool curved(const Primitive& q) { return q.type != SurfaceType::Plane && q.type != SurfaceType::Freeform; }

// The smaller side lies on the larger side's surface (any type: a blend's
// planar grid quad or a freeform fragment of it).
bool onLargerSurface(const Context& cx, RegionGraph& g, int32_t big, int32_t small) {
  const TypingParams& p = cx.p;
  const Primitive& pb = g.prim[big];
  const Primitive& ps = g.prim[small];
  if (pb.type == SurfaceType::Freeform || !(ps.type == pb.type || ps.type == SurfaceType::Freeform || curved(pb)))
    return false;
  const std::vector<uint32_t>& faces = g.faces[small];
  // Only largest distances decide (maxDeviation: no vertex sample to build,
  // the first vertex off the surface ends the test).
  const double tol = p.merge_factor * tolerance(p, g.size(big));
  const double dev = maxDeviation(cx.m, faces, pb, tol);
  if (dev > tol) return false;
  // A smaller side on its own surface of another type, to CAD precision,
  // that the larger's surface only approximates stays apart (a thin annulus
  // beside the torus fillet it is tangent to). A tiny region (a grid quad
  // is planar on any surface) is not tested.
  if (ps.type != SurfaceType::Freeform && ps.type != pb.type && faces.size() > p.tiny_region_faces) {
    const double exact = exactTolerance(p, bounds(cx.m, faces).diagonal());
    if (dev > exact && maxDeviation(cx.m, faces, ps, exact) <= exact) return false;
  }
  return !(pb.type == SurfaceType::Plane && !planeNormalsAgree(cx.fm, faces, pb.axis, p.plane_normal_deg)) &&
         maxFacetSpan(cx.m, faces, pb) <= p.max_facet_span_deg;
}

// The larger side, a cone or cylinder, lies on the smaller side's torus or
// sphere to CAD precision, and the smaller lies on it too: the larger is
// rows of that surface (two coaxial circles lie on a cone as well) and joins
// it, the union keeping the torus or sphere. A piece of a torus's rows that
// its own fit found exact would otherwise cut the rows' chain
// (row_chains.cpp). Not a plane: a disk's vertices are all on its rim, and
// the rim is a circle of the fillet beside it.
bool onSmallerBlend(const Context& cx, RegionGraph& g, int32_t big, int32_t small) {
  const Primitive& ps = g.prim[small];
  const SurfaceType tb = g.prim[big].type;
  if (ps.type != SurfaceType::Torus && ps.type != SurfaceType::Sphere) return false;
  if ((tb != SurfaceType::Cone && tb != SurfaceType::Cylinder) || g.faces[small].size() <= cx.p.tiny_region_faces)
    return false;
  // The larger side first: its first vertex off the surface ends the test.
  const double tol = exactTolerance(cx.p, g.size(big));
  if (maxDeviation(cx.m, g.faces[big], ps, tol) > tol) return false;
  const double own = exactTolerance(cx.p, g.size(small));
  return maxDeviation(cx.m, g.faces[small], ps, own) <= own;
}

// Pairs of roots (a, c) whose surface tests failed, with the two roots'
// versions then: unchanged roots fail again (the tests read only the two
// roots' faces, areas, boxes and surfaces), so later rounds skip them.
using FailedPairs = std::unordered_map<uint64_t, uint64_t>;

// One round over the current boundaries; returns whether anything merged.
bool mergeRound(const Context& cx, State& st, FailedPairs& failed, RowMemo& memo) {
  const TypingParams& p = cx.p;
  RegionGraph& g = *st.graph;
  const std::vector<Boundary> pairs = g.boundaries(cx.adj, cx.fm, st.rof, st.body);
  RowNeighbours row_nbr;
  if (p.merge_coaxial_rows) row_nbr = rowNeighbours(cx, g, pairs);
  bool changed = false;
  for (const Boundary& bd : pairs) {
    const int32_t a = g.find(bd.a), c = g.find(bd.c);
    if (a == c) continue;
    const int32_t big = g.area[a] >= g.area[c] ? a : c, small = big == a ? c : a;
    const uint64_t key = uint64_t(uint32_t(a)) << 32 | uint32_t(c);
    const uint64_t ver = uint64_t(g.version[a]) << 32 | g.version[c];
    const auto seen = failed.find(key);
    if (seen == failed.end() || seen->second != ver) {
      if (onLargerSurface(cx, g, big, small)) {
        g.unite(small, big);
        changed = true;
        continue;
      }
      if (onSmallerBlend(cx, g, big, small)) {
        g.unite(big, small);  // the root keeps the smaller side's surface
        changed = true;
        continue;
      }
      failed[key] = ver;
    }
    // Rows of a torus found as cones: their shared boundary must turn less
    // than an exporter's facets do (a torus's rows are one chord angle
    // apart); a countersink's cone and its hole's cylinder, which three
    // coaxial circles also fit as a torus, meet at a crease.
    const Primitive& pb = g.prim[big];
    const Primitive& ps = g.prim[small];
    if (p.merge_coaxial_rows && rowLike(pb) && rowLike(ps) && coaxial(pb, ps, p) &&
        bd.turn * 180.0 / M_PI <= p.row_turn_deg)
      if (mergeRowChain(cx, g, big, small, row_nbr, memo)) changed = true;
  }
  return changed;
}

}  // namespace

void buildGraph(const Context& cx, State& st) { st.graph.emplace(cx.m, st.faces, st.typed); }

void mergeSurfaces(const Context& cx, State& st) {
  FailedPairs failed;
  RowMemo memo;
  auto rounds = [&] {
    bool changed = true;
    for (uint32_t round = 0; changed && round < cx.p.merge_rounds; ++round)
      changed = mergeRound(cx, st, failed, memo);
  };
  rounds();
  if (cx.p.exact_type_tol <= 0) return;
  // A union of cylinder or cone pieces keeps its largest member's surface
  // while it grows; where the union is a torus or sphere to CAD precision
  // (a fine torus's rows, each within the tolerance of a cylinder), it
  // takes that surface, and the merging runs again: the torus's narrow
  // pieces that lie on it exactly (each a cylinder of the tube's radius to
  // CAD precision, never on the rows' approximating cylinder) now join it.
  // A union whose vertices all lie on its own surface to that precision is
  // that surface (not retyped: the simplest exact type wins).
  RegionGraph& g = *st.graph;
  std::vector<int32_t> roots;
  for (int32_t r = 0; r < g.size(); ++r)
    if (g.find(r) == r && g.united[r].size() > 1 &&
        (g.prim[r].type == SurfaceType::Cylinder || g.prim[r].type == SurfaceType::Cone) &&
        maxDeviation(cx.m, g.faces[r], g.prim[r], cx.p.exact_type_tol) > cx.p.exact_type_tol)
      roots.push_back(r);
  std::vector<Region> refit(roots.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, roots.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t i = range.begin(); i < range.end(); ++i) refit[i] = cx.type(g.faces[roots[i]], g.prim[roots[i]]);
  });
  bool retyped = false;
  for (size_t i = 0; i < roots.size(); ++i) {
    const Region& t = refit[i];
    if ((t.type == SurfaceType::Torus || t.type == SurfaceType::Sphere) && t.rms <= cx.p.exact_type_tol) {
      g.setPrim(roots[i], t.fit);
      retyped = true;
    }
  }
  if (retyped) rounds();
}

}  // namespace cadseg::typing
