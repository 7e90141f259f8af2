// Torus-row chains (beyond the paper): §4 finds a torus's grid rows as
// cones. Two coaxial circles lie on a cone and three on a torus, so a pair
// of rows proves nothing: the chain of smooth coaxial cone (or torus)
// neighbours through the merging pair is ordered along the profile (a row
// may come in pieces that lie exactly on one surface, cut apart by a strip
// across the rows); its
// contiguous runs holding both and at least three rows (a merged torus
// counts three), longest first, are tried as one torus or sphere.
#include <algorithm>
#include <cmath>

#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

RowNeighbours rowNeighbours(const Context& cx, const RegionGraph& g, const std::vector<Boundary>& pairs) {
  RowNeighbours out;
  for (const Boundary& bd : pairs) {
    if (bd.turn * 180.0 / M_PI > cx.p.row_turn_deg) continue;
    const Primitive &pa = g.prim[bd.a], &pc = g.prim[bd.c];
    if (!rowLike(pa) || !rowLike(pc) || !coaxial(pa, pc, cx.p)) continue;
    out.of[bd.a].push_back(bd.c);
    out.of[bd.c].push_back(bd.a);
  }
  return out;
}

namespace {

using Group = std::vector<int32_t>;  // one row: its pieces (roots)

// The distinct roots next to the group's roots that are rows coaxial with axis_of.
Group chainNbrs(const Context& cx, RegionGraph& g, const Group& grp, const Primitive& axis_of,
                const RowNeighbours& nbr) {
  Group out;
  for (int32_t r : grp)
    for (int32_t k : g.united[r]) {
      const auto it = nbr.of.find(k);
      if (it == nbr.of.end()) continue;
      for (int32_t o : it->second) {
        const int32_t q = g.find(o);
        if (std::find(grp.begin(), grp.end(), q) != grp.end() || std::find(out.begin(), out.end(), q) != out.end())
          continue;
        if (rowLike(g.prim[q]) && coaxial(axis_of, g.prim[q], cx.p)) out.push_back(q);
      }
    }
  return out;
}

// Pieces of one row (a strip across the rows cut it apart, or §4 found its
// halves apart): every piece's vertices lie on the first's surface to CAD
// precision.
bool oneRow(const Context& cx, RegionGraph& g, const Group& grp) {
  for (size_t k = 1; k < grp.size(); ++k) {
    const Sample s = sampleFaces(cx.m, cx.fm, g.faces[grp[k]]);
    if (!(evaluateFit(g.prim[grp[0]], s.pts).max_dev <= exactTolerance(cx.p, s.size))) return false;
  }
  return true;
}

bool inChain(const std::vector<Group>& side, int32_t q) {
  for (const Group& grp : side)
    if (std::find(grp.begin(), grp.end(), q) != grp.end()) return true;
  return false;
}

// The chain through big and small, walked both ways from their link up to
// row_max_chain rows a side; a row may be several pieces of one surface;
// empty on a branching chain. ib: big's position (small follows it).
std::vector<Group> walkChain(const Context& cx, RegionGraph& g, int32_t big, int32_t small,
                             const RowNeighbours& nbr, size_t& ib) {
  const Primitive axis_of = g.prim[big];
  std::vector<Group> left{{big}}, right{{small}};
  for (std::vector<Group>* side : {&left, &right}) {
    Group prev = side == &left ? Group{small} : Group{big};
    while (side->size() < cx.p.row_max_chain) {
      Group nx = chainNbrs(cx, g, side->back(), axis_of, nbr);
      nx.erase(std::remove_if(nx.begin(), nx.end(),
                              [&](int32_t q) { return std::find(prev.begin(), prev.end(), q) != prev.end(); }),
               nx.end());
      if (nx.size() > 1 && !oneRow(cx, g, nx)) return {};
      const auto seen = [&](int32_t q) { return inChain(left, q) || inChain(right, q); };
      if (nx.empty() || std::any_of(nx.begin(), nx.end(), seen)) break;
      prev = side->back();
      side->push_back(nx);
    }
  }
  std::vector<Group> chain(left.rbegin(), left.rend());
  chain.insert(chain.end(), right.begin(), right.end());
  ib = left.size() - 1;
  return chain;
}

}  // namespace

bool mergeRowChain(const Context& cx, RegionGraph& g, int32_t big, int32_t small, const RowNeighbours& nbr,
                   RowMemo& memo) {
  const TypingParams& p = cx.p;
  size_t ib = 0;
  const std::vector<Group> chain = walkChain(cx, g, big, small, nbr, ib);
  if (chain.empty()) return false;
  const size_t is = ib + 1;
  auto rowsOf = [&](const Group& grp) { return g.prim[grp[0]].type == SurfaceType::Torus ? 3 : 1; };
  // Runs [i, j] containing ib and is, longest first (then leftmost).
  std::vector<std::pair<size_t, size_t>> runs;
  for (size_t i = 0; i <= ib; ++i)
    for (size_t j = is; j < chain.size(); ++j) runs.emplace_back(i, j);
  std::stable_sort(runs.begin(), runs.end(), [](auto x, auto y) { return x.second - x.first > y.second - y.first; });
  for (auto [i, j] : runs) {
    int nrows = 0;
    size_t nfaces = 0;
    for (size_t k = i; k <= j; ++k) {
      nrows += rowsOf(chain[k]);
      for (int32_t r : chain[k]) nfaces += g.faces[r].size();
    }
    if (nrows < 3 || nfaces > p.row_max_faces) continue;
    const int32_t hint = g.prim[big].type == SurfaceType::Torus ? big : small;
    auto tag = [&](int32_t r) { return uint64_t(uint32_t(r)) << 32 | g.version[size_t(r)]; };
    std::vector<uint64_t> key{tag(hint)};
    for (size_t k = i; k <= j; ++k) {
      for (int32_t r : chain[k]) key.push_back(tag(r));
      key.push_back(UINT64_MAX);  // ends a row
    }
    if (memo.failed.count(key)) continue;
    std::vector<uint32_t> uf;
    for (size_t k = i; k <= j; ++k)
      for (int32_t r : chain[k]) uf.insert(uf.end(), g.faces[r].begin(), g.faces[r].end());
    const Region u = cx.type(uf, g.prim[hint]);
    // Exact: a tessellated torus's vertices lie on it to float noise; a
    // true cone row tangent to a torus fillet only comes close.
    if ((u.type != SurfaceType::Torus && u.type != SurfaceType::Sphere) ||
        !(u.rms <= exactTolerance(p, sampleFaces(cx.m, cx.fm, uf).size))) {
      memo.failed.insert(std::move(key));
      continue;
    }
    int32_t root = chain[i][0];
    for (size_t k = i; k <= j; ++k)
      for (int32_t r : chain[k])
        if (g.area[r] > g.area[root]) root = r;
    for (size_t k = i; k <= j; ++k)
      for (int32_t r : chain[k])
        if (r != root) g.unite(r, root);
    g.setPrim(root, u.fit);
    return true;
  }
  return false;
}

}  // namespace cadseg::typing
