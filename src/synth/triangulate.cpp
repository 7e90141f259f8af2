// Planar-face triangulator of the fixture builder (beyond the paper: issue 2
// item 6, planar faces triangulated from their boundary vertices only, as CAD
// exporters do): hole bridging, ear clipping, Lawson flips.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "builder.h"
#include "cadseg/error.h"

namespace cadseg::synth {

namespace {

double cross2(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
bool same(const P2& a, const P2& b) { return a.x == b.x && a.y == b.y; }
double signedArea(const std::vector<P2>& pts, const std::vector<int>& idx) {
  double s = 0;
  for (size_t i = 0; i < idx.size(); ++i) {
    const P2& a = pts[idx[i]];
    const P2& b = pts[idx[(i + 1) % idx.size()]];
    s += a.x * b.y - a.y * b.x;
  }
  return 0.5 * s;
}

struct Tri2 {
  const std::vector<P2>& pts;
  double eps;  // length scale^2 * 1e-12: tolerance of orientation tests

  bool convex(const P2& a, const P2& b, const P2& c) const {
    const double len = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(c.x - b.x, c.y - b.y);
    return cross2(a, b, c) > 1e-12 * len;
  }
  bool inTriangle(const P2& p, const P2& a, const P2& b, const P2& c) const {
    return cross2(a, b, p) >= -eps && cross2(b, c, p) >= -eps && cross2(c, a, p) >= -eps;
  }
};

// Is direction m - v inside the polygon's interior angle at v (prev a, next b)?
bool inSector(const P2& a, const P2& v, const P2& b, const P2& m) {
  const P2 d{m.x - v.x, m.y - v.y}, da{a.x - v.x, a.y - v.y}, db{b.x - v.x, b.y - v.y};
  auto cr = [](const P2& p, const P2& q) { return p.x * q.y - p.y * q.x; };
  const bool is_convex = cross2(a, v, b) > 0;
  if (is_convex) return cr(db, d) > 0 && cr(d, da) > 0;
  return !(cr(da, d) >= 0 && cr(d, db) >= 0);
}

// Eberly's hole bridge: position in seq of a vertex visible from pts[m].
size_t findBridge(const std::vector<P2>& pts, const std::vector<int>& seq, int m, const Tri2& t) {
  const P2 M = pts[m];
  const size_t n = seq.size();
  double best_x = std::numeric_limits<double>::infinity();
  size_t best_edge = n;
  for (size_t i = 0; i < n; ++i) {
    const P2& p = pts[seq[i]];
    const P2& q = pts[seq[(i + 1) % n]];
    if (!(p.y < q.y) || M.y < p.y || M.y > q.y) continue;  // upward edges only
    const double x = p.x + (M.y - p.y) * (q.x - p.x) / (q.y - p.y);
    if (x < M.x) continue;
    if (x < best_x) {
      best_x = x;
      best_edge = i;
    }
  }
  if (best_edge == n) throw Error("fixture triangulation: a hole is not inside its face (internal error)");
  const size_t i0 = best_edge, i1 = (best_edge + 1) % n;
  const P2 I{best_x, M.y};
  size_t cand = pts[seq[i0]].x > pts[seq[i1]].x ? i0 : i1;
  if (same(pts[seq[i0]], I)) cand = i0;
  if (same(pts[seq[i1]], I)) cand = i1;
  const P2 P = pts[seq[cand]];
  if (!same(P, I)) {
    // A reflex vertex inside triangle (M, I, P) blocks P: take the one of
    // smallest angle to the ray instead.
    double best_cos = -2, best_d = 0;
    size_t best = n;
    for (size_t k = 0; k < n; ++k) {
      const P2& v = pts[seq[k]];
      if (same(v, P)) continue;
      const P2& a = pts[seq[(k + n - 1) % n]];
      const P2& b = pts[seq[(k + 1) % n]];
      if (t.convex(a, v, b)) continue;
      const bool inside = (P.y > M.y) ? t.inTriangle(v, M, I, P) : t.inTriangle(v, M, P, I);
      if (!inside) continue;
      const double dx = v.x - M.x, dy = v.y - M.y, d = std::hypot(dx, dy);
      if (d == 0) continue;
      const double c = dx / d;
      if (c > best_cos + 1e-15 || (std::fabs(c - best_cos) <= 1e-15 && d < best_d)) {
        best_cos = c;
        best_d = d;
        best = k;
      }
    }
    if (best != n) cand = best;
  }
  // A vertex that appears several times (an earlier bridge): take the copy
  // whose interior angle contains the direction towards M.
  const P2 C = pts[seq[cand]];
  for (size_t k = 0; k < n; ++k) {
    if (!same(pts[seq[k]], C)) continue;
    if (inSector(pts[seq[(k + n - 1) % n]], C, pts[seq[(k + 1) % n]], M)) return k;
  }
  return cand;
}

// Appends the holes' vertices to pts and returns the outer boundary (CCW)
// with every hole (CW) spliced in by a bridge edge, right to left.
std::vector<int> bridgeHoles(std::vector<P2>& pts, std::vector<int> seq, const std::vector<std::vector<P2>>& holes,
                             const Tri2& t) {
  std::vector<std::vector<int>> hidx;
  for (const auto& h : holes) {
    std::vector<int> idx(h.size());
    for (size_t i = 0; i < h.size(); ++i) {
      idx[i] = static_cast<int>(pts.size());
      pts.push_back(h[i]);
    }
    if (signedArea(pts, idx) > 0) std::reverse(idx.begin(), idx.end());
    hidx.push_back(std::move(idx));
  }
  // Rightmost vertex of each hole; bridge holes right to left.
  std::vector<std::pair<size_t, size_t>> order;  // (hole, position of its rightmost vertex)
  for (size_t h = 0; h < hidx.size(); ++h) {
    size_t best = 0;
    for (size_t i = 1; i < hidx[h].size(); ++i) {
      const P2& p = pts[hidx[h][i]];
      const P2& b = pts[hidx[h][best]];
      if (p.x > b.x || (p.x == b.x && p.y < b.y)) best = i;
    }
    order.push_back({h, best});
  }
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return pts[hidx[a.first][a.second]].x > pts[hidx[b.first][b.second]].x;
  });
  for (const auto& [h, mi] : order) {
    const std::vector<int>& hole = hidx[h];
    const int m = hole[mi];
    const size_t k = findBridge(pts, seq, m, t);
    std::vector<int> merged;
    merged.reserve(seq.size() + hole.size() + 2);
    merged.insert(merged.end(), seq.begin(), seq.begin() + static_cast<long>(k) + 1);
    for (size_t i = 0; i <= hole.size(); ++i) merged.push_back(hole[(mi + i) % hole.size()]);
    merged.push_back(seq[k]);
    merged.insert(merged.end(), seq.begin() + static_cast<long>(k) + 1, seq.end());
    seq.swap(merged);
  }
  return seq;
}

// Ear clipping over a doubly linked list of sequence positions.
std::vector<std::array<int, 3>> clipEars(const std::vector<P2>& pts, const std::vector<int>& seq, const Tri2& t) {
  const size_t n = seq.size();
  std::vector<size_t> prev(n), next(n);
  for (size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<std::array<int, 3>> out;
  out.reserve(n);
  // Shape of a triangle: 4 sqrt(3) area / sum of squared edges (1 for an
  // equilateral one, about sqrt(3) x the smallest angle for slender ones).
  auto quality = [&](const P2& a, const P2& b, const P2& c) {
    const double e2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (c.x - b.x) * (c.x - b.x) +
                      (c.y - b.y) * (c.y - b.y) + (a.x - c.x) * (a.x - c.x) + (a.y - c.y) * (a.y - c.y);
    return 2 * std::sqrt(3.0) * cross2(a, b, c) / e2;
  };
  // Fans of slender triangles are what CAD exporters write, but an ear
  // whose smallest angle is below ~0.3 degrees is clipped only when a full
  // pass finds nothing better.
  constexpr double kGoodEar = 0.01;
  size_t remaining = n, cur = 0, stall = 0, best = n;
  double best_q = -1;
  auto P = [&](size_t i) -> const P2& { return pts[seq[i]]; };
  auto isEar = [&](size_t i) {
    const size_t a = prev[i], c = next[i];
    if (!t.convex(P(a), P(i), P(c))) return false;
    for (size_t k = next[c]; k != a; k = next[k]) {
      const P2& p = P(k);
      if (same(p, P(a)) || same(p, P(i)) || same(p, P(c))) continue;
      if (t.inTriangle(p, P(a), P(i), P(c))) return false;
    }
    return true;
  };
  while (remaining > 3) {
    size_t clip = n;
    if (isEar(cur)) {
      const double q = quality(P(prev[cur]), P(cur), P(next[cur]));
      if (q >= kGoodEar) {
        clip = cur;
      } else if (q > best_q) {
        best_q = q;
        best = cur;
      }
    }
    if (clip == n && ++stall > remaining) {
      if (best == n)
        throw Error("fixture triangulation: no ear found (the face polygon is not simple; internal error)");
      clip = best;
    }
    if (clip == n) {
      cur = next[cur];
      continue;
    }
    const size_t a = prev[clip], c = next[clip];
    out.push_back({seq[a], seq[clip], seq[c]});
    next[a] = c;
    prev[c] = a;
    --remaining;
    cur = c;
    stall = 0;
    best = n;
    best_q = -1;
  }
  const size_t a = prev[cur], c = next[cur];
  if (!t.convex(P(a), P(cur), P(c)))
    throw Error("fixture triangulation: degenerate last triangle (internal error)");
  out.push_back({seq[a], seq[cur], seq[c]});
  return out;
}

// Lawson flips towards the constrained Delaunay triangulation of the
// boundary vertices (what OCCT's mesher writes on planar faces): same
// vertices, better shaped triangles. Polygon edges are never flipped.
void lawsonFlips(const std::vector<P2>& pts, const std::vector<int>& seq, double scale,
                 std::vector<std::array<int, 3>>& out) {
  auto key = [](int u, int v) {
    return (static_cast<uint64_t>(std::min(u, v)) << 32) | static_cast<uint32_t>(std::max(u, v));
  };
  std::unordered_map<uint64_t, std::array<int, 2>> edge_tris;
  edge_tris.reserve(out.size() * 2);
  for (size_t ti = 0; ti < out.size(); ++ti)
    for (int k = 0; k < 3; ++k) {
      auto [it, ins] = edge_tris.try_emplace(key(out[ti][k], out[ti][(k + 1) % 3]), std::array<int, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = static_cast<int>(ti);
    }
  std::unordered_set<uint64_t> fixed;
  for (size_t i = 0; i < seq.size(); ++i) fixed.insert(key(seq[i], seq[(i + 1) % seq.size()]));
  std::vector<uint64_t> stack;
  for (const auto& [k, tr] : edge_tris)
    if (tr[1] >= 0 && !fixed.count(k)) stack.push_back(k);
  std::sort(stack.begin(), stack.end());  // deterministic order
  const double eps4 = 1e-12 * scale * scale * scale * scale;
  auto incircle = [&](const P2& pa, const P2& pb, const P2& pc, const P2& d) {
    const double ax = pa.x - d.x, ay = pa.y - d.y, bx = pb.x - d.x, by = pb.y - d.y, cx = pc.x - d.x,
                 cy = pc.y - d.y;
    return (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
           (cx * cx + cy * cy) * (ax * by - bx * ay);
  };
  auto apexOf = [](const std::array<int, 3>& tr, int u, int v) {
    for (int k = 0; k < 3; ++k)
      if (tr[k] != u && tr[k] != v) return tr[k];
    return -1;
  };
  auto replaceTri = [&](int u, int v, int from, int to) {
    auto& e = edge_tris[key(u, v)];
    (e[0] == from ? e[0] : e[1]) = to;
  };
  size_t flips = 0;
  const size_t max_flips = 50 * out.size() + 100;  // Lawson terminates; this is a guard
  while (!stack.empty() && flips < max_flips) {
    const uint64_t k = stack.back();
    stack.pop_back();
    const auto tr = edge_tris[k];
    if (tr[1] < 0) continue;
    const int u = static_cast<int>(k >> 32), v = static_cast<int>(k & 0xFFFFFFFFu);
    const int t1 = tr[0], t2 = tr[1];
    const int w1 = apexOf(out[t1], u, v), w2 = apexOf(out[t2], u, v);
    // Orient so that (ea, eb, w1) is CCW.
    int ea = u, eb = v;
    {
      const auto& T = out[t1];
      for (int q = 0; q < 3; ++q)
        if (T[q] == v && T[(q + 1) % 3] == u) std::swap(ea, eb);
    }
    if (incircle(pts[ea], pts[eb], pts[w1], pts[w2]) <= eps4) continue;
    // Both new triangles must stay CCW (strictly convex quad).
    if (!(cross2(pts[ea], pts[w2], pts[w1]) > 0 && cross2(pts[w2], pts[eb], pts[w1]) > 0)) continue;
    out[t1] = {ea, w2, w1};
    out[t2] = {w2, eb, w1};
    edge_tris.erase(k);
    edge_tris[key(w1, w2)] = {t1, t2};
    replaceTri(eb, w1, t1, t2);  // edge eb-w1 moved from t1 to t2
    replaceTri(ea, w2, t2, t1);  // edge ea-w2 moved from t2 to t1
    for (uint64_t e : {key(ea, w2), key(w2, eb), key(eb, w1), key(w1, ea)})
      if (!fixed.count(e)) stack.push_back(e);
    ++flips;
  }
}

}  // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<P2>& outer,
                                                   const std::vector<std::vector<P2>>& holes) {
  std::vector<P2> pts(outer);
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (const P2& p : outer) {
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  }
  const double scale = std::max(maxx - minx, maxy - miny);
  const Tri2 t{pts, 1e-13 * scale * scale};
  std::vector<int> seq(outer.size());
  std::iota(seq.begin(), seq.end(), 0);
  if (signedArea(pts, seq) < 0) std::reverse(seq.begin(), seq.end());

  seq = bridgeHoles(pts, std::move(seq), holes, t);
  std::vector<std::array<int, 3>> out = clipEars(pts, seq, t);
  lawsonFlips(pts, seq, scale, out);
  return out;
}

}  // namespace cadseg::synth
