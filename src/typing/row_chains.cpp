// Torus-row chains (beyond the paper): §4 finds a torus's grid rows as
// cones. Two coaxial circles lie on a cone and three on a torus, so a pair
// of rows proves nothing: the chain of smooth coaxial cone (or torus)
// neighbours through the merging pair is ordered along the profile; its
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

// The distinct roots next to root r that are rows coaxial with axis_of.
std::vector<int32_t> chainNbrs(const Context& cx, RegionGraph& g, int32_t r, const Primitive& axis_of,
                               const RowNeighbours& nbr) {
  std::vector<int32_t> out;
  for (int32_t k : g.united[r]) {
    const auto it = nbr.of.find(k);
    if (it == nbr.of.end()) continue;
    for (int32_t o : it->second) {
      const int32_t q = g.find(o);
      if (q == r || std::find(out.begin(), out.end(), q) != out.end()) continue;
      if (rowLike(g.prim[q]) && coaxial(axis_of, g.prim[q], cx.p)) out.push_back(q);
    }
  }
  return out;
}

// The chain through big and small, walked both ways from their link up to
// row_max_chain pieces a side; empty on a branching chain. ib: big's position
// (small follows it).
std::vector<int32_t> walkChain(const Context& cx, RegionGraph& g, int32_t big, int32_t small,
                               const RowNeighbours& nbr, size_t& ib) {
  const Primitive axis_of = g.prim[big];
  std::vector<int32_t> left{big}, right{small};
  for (std::vector<int32_t>* side : {&left, &right}) {
    int32_t prev = side == &left ? small : big;
    int32_t cur = side->back();
    while (side->size() < cx.p.row_max_chain) {
      std::vector<int32_t> nx = chainNbrs(cx, g, cur, axis_of, nbr);
      nx.erase(std::remove(nx.begin(), nx.end(), prev), nx.end());
      if (nx.size() > 1) return {};
      if (nx.empty() || std::find(left.begin(), left.end(), nx[0]) != left.end() ||
          std::find(right.begin(), right.end(), nx[0]) != right.end())
        break;
      prev = cur;
      cur = nx[0];
      side->push_back(cur);
    }
  }
  std::vector<int32_t> chain(left.rbegin(), left.rend());
  chain.insert(chain.end(), right.begin(), right.end());
  ib = left.size() - 1;
  return chain;
}

}  // namespace

bool mergeRowChain(const Context& cx, RegionGraph& g, int32_t big, int32_t small, const RowNeighbours& nbr) {
  const TypingParams& p = cx.p;
  size_t ib = 0;
  const std::vector<int32_t> chain = walkChain(cx, g, big, small, nbr, ib);
  if (chain.empty()) return false;
  const size_t is = ib + 1;
  auto rowsOf = [&](int32_t r) { return g.prim[r].type == SurfaceType::Torus ? 3 : 1; };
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
      nfaces += g.faces[chain[k]].size();
    }
    if (nrows < 3 || nfaces > p.row_max_faces) continue;
    std::vector<uint32_t> uf;
    for (size_t k = i; k <= j; ++k) uf.insert(uf.end(), g.faces[chain[k]].begin(), g.faces[chain[k]].end());
    const Region u = cx.type(uf, g.prim[big].type == SurfaceType::Torus ? g.prim[big] : g.prim[small]);
    if (u.type != SurfaceType::Torus && u.type != SurfaceType::Sphere) continue;
    // Exact: a tessellated torus's vertices lie on it to float noise; a
    // true cone row tangent to a torus fillet only comes close.
    if (!(u.rms <= exactTolerance(p, sampleFaces(cx.m, cx.fm, uf).size))) continue;
    int32_t root = chain[i];
    for (size_t k = i; k <= j; ++k)
      if (g.area[chain[k]] > g.area[root]) root = chain[k];
    for (size_t k = i; k <= j; ++k)
      if (chain[k] != root) g.unite(chain[k], root);
    g.prim[root] = u.fit;
    return true;
  }
  return false;
}

}  // namespace cadseg::typing
