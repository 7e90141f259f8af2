// Bodies (beyond the paper): a body is a connected component through
// two-sided edges (a solid's shell); touching bodies of an assembly meet at
// non-manifold edges, and a region never spans two of them.
#include <algorithm>
#include <cmath>
#include <map>

#include "fit/basis.h"
#include "typing/accept.h"
#include "typing/passes.h"

namespace cadseg::typing {

namespace {

// At non-manifold edge e, each face continues into the face met first when
// turning about the edge into the solid behind it (radial order); mutual
// choices connect, as a two-sided edge does. Adds those links to extra.
// sheet_rank: per face, the smallest input index in its sheet (component
// through two-sided edges).
void linkAroundEdge(const Context& cx, uint32_t e, const std::vector<uint32_t>& sheet_rank,
                    std::vector<std::vector<uint32_t>>& extra) {
  const Mesh& m = cx.m;
  const Adjacency& adj = cx.adj;
  const double eps = cx.p.coincident_rad;
  const uint32_t k = adj.valence(e), b = adj.edge_offsets[e];
  const uint32_t h0 = adj.edge_he[b];
  const Tri& t0 = m.triangles[h0 / 3];
  uint32_t lo = t0[h0 % 3], hi = t0[(h0 % 3 + 1) % 3];
  if (lo > hi) std::swap(lo, hi);
  const Vec3 d = normalized(m.positions[hi] - m.positions[lo]);
  const auto [e1, e2] = fit::perpendicularPair(d);
  std::vector<std::pair<double, uint32_t>> around;  // (angle, face)
  std::vector<int> towards(k, 0);                    // +1: inside lies at larger angles
  for (uint32_t i = 0; i < k; ++i) {
    const uint32_t h = adj.edge_he[b + i], f = h / 3;
    const Vec3 w = m.corner(f, int((h % 3 + 2) % 3)) - m.positions[lo];
    const double th = std::atan2(dot(w, e2), dot(w, e1));
    around.emplace_back(th, i);
    const Vec3 tang = cross(d, w);
    towards[i] = dot(tang, cx.fm.normal[f]) < 0 ? +1 : -1;
  }
  // Coincident faces (touching bodies) share an angle: order them so that
  // each face's inside side faces away from its twin's (angle + ε·towards).
  for (auto& [th, i] : around)
    if (th < -M_PI + eps) th += 2 * M_PI;
  std::sort(around.begin(), around.end(), [&](const auto& x, const auto& y) {
    if (std::fabs(x.first - y.first) > eps) return x.first < y.first;
    if (towards[x.second] != towards[y.second]) return towards[x.second] < towards[y.second];
    const uint32_t fx = adj.edge_he[b + x.second] / 3, fy = adj.edge_he[b + y.second] / 3;
    if (sheet_rank[fx] != sheet_rank[fy]) return sheet_rank[fx] < sheet_rank[fy];
    return cx.inputRank(fx) < cx.inputRank(fy);
  });
  // Stacks: runs of faces at one angle facing the same way (identical
  // copies of a face, as duplicated bodies give). A face continues into the
  // face of the same rank in the neighbouring stack, so copy k stays with
  // copy k. Nothing in the geometry tells exact copies apart: ranks follow
  // the input file, which lists bodies one after another, by sheet (the
  // smallest input index in the face's sheet) then by face. A body that is
  // one sheet so keeps its copy number in any order of its faces.
  std::vector<uint32_t> stack_of(k), rank(k), first;
  for (uint32_t r = 0; r < k; ++r) {
    const bool same = r > 0 && std::fabs(around[r].first - around[r - 1].first) <= eps &&
                      towards[around[r].second] == towards[around[r - 1].second];
    if (!same) first.push_back(r);
    stack_of[around[r].second] = uint32_t(first.size() - 1);
    rank[around[r].second] = r - first.back();
  }
  const uint32_t ns = uint32_t(first.size());
  auto stackSize = [&](uint32_t st) { return (st + 1 < ns ? first[st + 1] : k) - first[st]; };
  auto choice = [&](uint32_t i) {
    const uint32_t st = (stack_of[i] + (towards[i] > 0 ? 1 : ns - 1)) % ns;
    const uint32_t rk = std::min(rank[i], stackSize(st) - 1);
    return around[first[st] + rk].second;
  };
  for (uint32_t i = 0; i < k; ++i) {
    const uint32_t j = choice(i);
    if (j != i && choice(j) == i && i < j) {
      const uint32_t fi = adj.edge_he[b + i] / 3, fj = adj.edge_he[b + j] / 3;
      extra[fi].push_back(fj);
      extra[fj].push_back(fi);
    }
  }
}

// Per face: its component through two-sided edges and, when given, the
// extra links (numbered by first face).
std::vector<int32_t> components(const Context& cx, const std::vector<std::vector<uint32_t>>* extra) {
  const size_t nf = cx.m.numFaces();
  std::vector<int32_t> comp(nf, -1);
  std::vector<uint32_t> stack;
  int32_t nb = 0;
  for (uint32_t s = 0; s < nf; ++s) {
    if (comp[s] >= 0) continue;
    comp[s] = nb;
    stack.push_back(s);
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      auto visit = [&](uint32_t g) {
        if (comp[g] < 0) {
          comp[g] = nb;
          stack.push_back(g);
        }
      };
      for (uint32_t c = 0; c < 3; ++c)
        if (const uint32_t o = cx.adj.pair[3 * f + c]; o != kNone) visit(o / 3);
      if (extra)
        for (uint32_t g : (*extra)[f]) visit(g);
    }
    ++nb;
  }
  return comp;
}

// Per face: its body id (numbered by first face).
std::vector<int32_t> bodyOfFaces(const Context& cx) {
  std::vector<int32_t> sheet = components(cx, nullptr);
  // Without a non-manifold edge the sheets are the bodies.
  bool touching = false;
  for (uint32_t e = 0; e < cx.adj.numEdges() && !touching; ++e) touching = cx.adj.valence(e) >= 3;
  if (!touching) return sheet;
  std::vector<std::vector<uint32_t>> extra(cx.m.numFaces());
  std::vector<uint32_t> first(cx.m.numFaces(), UINT32_MAX), sheet_rank(cx.m.numFaces());
  for (uint32_t f = 0; f < sheet.size(); ++f) first[sheet[f]] = std::min(first[sheet[f]], cx.inputRank(f));
  for (uint32_t f = 0; f < sheet.size(); ++f) sheet_rank[f] = first[sheet[f]];
  for (uint32_t e = 0; e < cx.adj.numEdges(); ++e)
    if (cx.adj.valence(e) >= 3) linkAroundEdge(cx, e, sheet_rank, extra);
  return components(cx, &extra);
}

}  // namespace

void splitBodies(const Context& cx, State& st) {
  const size_t nf = cx.m.numFaces();
  st.body = bodyOfFaces(cx);
  // Relabel by connected (region, body) pieces; origin[new id] = old id.
  std::map<std::pair<int32_t, int32_t>, int32_t> keys;
  std::vector<int32_t> key(nf, -1), label;
  for (uint32_t f = 0; f < nf; ++f)
    if (st.rof[f] >= 0) key[f] = keys.try_emplace({st.rof[f], st.body[f]}, int32_t(keys.size())).first->second;
  const uint32_t n = labelComponents(cx.m, cx.adj, key, label);
  st.origin.assign(n, -1);
  for (uint32_t f = 0; f < nf; ++f)
    if (label[f] >= 0) st.origin[label[f]] = st.rof[f];
  st.rof = std::move(label);
  st.faces.assign(n, {});
  for (uint32_t f = 0; f < nf; ++f)
    if (st.rof[f] >= 0) st.faces[st.rof[f]].push_back(f);
}

}  // namespace cadseg::typing
