// Tiny regions with no surface of their own (beyond the paper): after the
// merging, a region of at most tiny_region_faces faces that is no evidence
// of a surface apart from the freeform region beside it joins that region.
// Such a region is freeform, doubly curved (sphere, torus: what a freeform
// surface looks like on a few faces), or a plane of one face (any triangle
// is planar: its three vertices do not over-determine a plane). They are
// what is left of a finely meshed B-spline face after §4 and §5 (single
// sliver triangles typed plane): on the shared data none of them matched a
// ground-truth face, while two-face planes and tiny cylinders often did
// (bench/README.md). Run after the merging so that no merge is decided on
// the grown region (joined earlier, in tiny.cpp, they changed which
// neighbours merged: real seg_miou -0.0007).
#include "typing/passes.h"

namespace cadseg::typing {

namespace {

bool noSurfaceOfItsOwn(const Primitive& pr, size_t faces) {
  switch (pr.type) {
    case SurfaceType::Freeform:
    case SurfaceType::Sphere:
    case SurfaceType::Torus: return true;
    case SurfaceType::Plane: return faces == 1;
    default: return false;
  }
}

}  // namespace

void absorbTiny(const Context& cx, State& st) {
  RegionGraph& g = *st.graph;
  const size_t tiny = cx.p.tiny_region_faces;
  auto joins = [&](int32_t r) {
    return !g.faces[r].empty() && g.faces[r].size() <= tiny && noSurfaceOfItsOwn(g.prim[r], g.faces[r].size());
  };
  auto hosts = [&](int32_t q) { return g.faces[q].size() > tiny && g.prim[q].type == SurfaceType::Freeform; };
  // Each joining root's host: the freeform root it shares the longest
  // boundary with (boundaries come longest first, then by ids), when that
  // root has the larger area: a piece of a surface is smaller than it (a
  // few large triangles beside a small freeform patch are not its piece).
  std::vector<int32_t> host(g.size(), -1);
  for (const Boundary& bd : g.boundaries(cx.adj, cx.fm, st.rof, st.body)) {
    const int32_t a = g.find(bd.a), c = g.find(bd.c);
    if (joins(a) && host[a] < 0 && hosts(c) && g.area[a] < g.area[c]) host[a] = c;
    if (joins(c) && host[c] < 0 && hosts(a) && g.area[c] < g.area[a]) host[c] = a;
  }
  // The host's surface is refitted without them (refit.cpp): a piece of
  // nothing in particular must not turn a freeform union into a torus.
  st.absorbed.assign(size_t(st.size()), 0);
  for (int32_t r = 0; r < g.size(); ++r)
    if (host[r] >= 0) {
      for (int32_t m : g.united[r]) st.absorbed[m] = 1;
      g.unite(r, host[r]);
    }
}

}  // namespace cadseg::typing
