// Re-segmentation of freeform regions (beyond the paper): a freeform region
// may hold several surfaces (small features meshed densely); it is
// re-segmented on its own by paper §4 (through the Resegment callback that
// src/pipeline.cpp hands in) and the split kept when a piece fits.
#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "typing/passes.h"

namespace cadseg::typing {

Pieces resegmentPieces(const Mesh& m, const std::vector<uint32_t>& faces, const Resegment& resegment) {
  // The region's vertices, numbered in order of first use (sorted ids and
  // a rank lookup: no hash map per corner).
  std::vector<uint32_t> verts;
  verts.reserve(3 * faces.size());
  for (uint32_t f : faces)
    for (uint32_t v : m.triangles[f]) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  std::vector<uint32_t> sub_id(verts.size(), UINT32_MAX);
  Mesh sub;
  sub.positions.reserve(verts.size());
  sub.triangles.reserve(faces.size());
  for (uint32_t f : faces) {
    Tri t;
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = m.triangles[f][c];
      const size_t rank = size_t(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
      if (sub_id[rank] == UINT32_MAX) {
        sub_id[rank] = uint32_t(sub.positions.size());
        sub.positions.push_back(m.positions[v]);
      }
      t[c] = sub_id[rank];
    }
    sub.triangles.push_back(t);
  }
  const Adjacency sadj = buildAdjacency(sub);
  const std::vector<int32_t> piece_of = resegment(sub, sadj);
  int32_t np = 0;
  for (int32_t r : piece_of) np = std::max(np, r + 1);
  Pieces pieces(static_cast<size_t>(np));
  std::vector<int32_t> key(faces.size(), -1), comp;
  for (size_t i = 0; i < faces.size(); ++i) {
    const int32_t r = piece_of[i];
    if (r >= 0) pieces[r].push_back(faces[i]);
    else key[i] = 0;
  }
  const uint32_t nc = labelComponents(sub, sadj, key, comp);
  const size_t base = pieces.size();
  pieces.resize(base + nc);
  for (size_t i = 0; i < faces.size(); ++i)
    if (comp[i] >= 0) pieces[base + comp[i]].push_back(faces[i]);
  std::erase_if(pieces, [](const std::vector<uint32_t>& v) { return v.empty(); });
  for (auto& pc : pieces) std::sort(pc.begin(), pc.end());
  std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return pieces;
}

namespace {

// Position of face f in the ascending list faces, or -1.
int32_t localOf(const std::vector<uint32_t>& faces, uint32_t f) {
  const auto it = std::lower_bound(faces.begin(), faces.end(), f);
  return it != faces.end() && *it == f ? int32_t(it - faces.begin()) : -1;
}

// A blend's grid quads are planar too: a plane piece is a true plane only
// when it is plane_area_ratio times larger than every face next to it in
// the region (paper §4.3's α_area rule), or when most of its boundary
// inside the region is a sharp edge (the box's faces), which a blend's
// quads never have. piece_of: per face of the region (faces, ascending),
// its piece or -1.
bool keepPlane(const Context& cx, const std::vector<uint32_t>& piece, int32_t i, double area,
               const std::vector<uint32_t>& faces, const std::vector<int32_t>& piece_of) {
  double nb = 0, blen = 0, sharp = 0;
  const double cs = std::cos(cx.p.plane_sharp_deg * M_PI / 180.0);
  for (uint32_t f : piece)
    cx.adj.forEachNeighbour(f, [&](uint32_t g, uint32_t hf, uint32_t) {
      const int32_t lg = localOf(faces, g);
      const int32_t pg = lg < 0 ? -1 : piece_of[size_t(lg)];
      if (pg < 0 || pg == i) return;
      nb = std::max(nb, cx.fm.area[g]);
      const double l = std::sqrt(cx.fm.edge2(f, hf % 3));
      blen += l;
      if (dot(cx.fm.normal[f], cx.fm.normal[g]) < cs) sharp += l;
    });
  return !(area <= cx.p.plane_area_ratio * nb) || (blen > 0 && sharp >= cx.p.plane_sharp_share * blen);
}

struct Split {
  bool apply = false;
  Pieces pieces;
  std::vector<Region> tp;
};

// Region `faces`'s split: the fitting pieces kept, the others pooled into
// connected parts and retyped. apply false: the region stays whole. Per
// face arrays are over the region's faces (its ascending list), not the
// mesh: the work follows the region.
Split splitOne(const Context& cx, const std::vector<uint32_t>& faces) {
  Split out;
  Pieces pieces = resegmentPieces(cx.m, faces, cx.resegment);
  if (pieces.size() <= 1) return out;
  std::vector<Region> tp;
  for (const auto& pc : pieces) tp.push_back(cx.type(pc));
  std::vector<int32_t> piece_of(faces.size(), -1);  // per face of the region
  for (size_t i = 0; i < pieces.size(); ++i)
    for (uint32_t f : pieces[i]) piece_of[size_t(localOf(faces, f))] = int32_t(i);
  std::vector<uint8_t> keep(pieces.size(), 0);
  bool any = false;
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (tp[i].type == SurfaceType::Freeform) continue;
    if (tp[i].type == SurfaceType::Plane && !keepPlane(cx, pieces[i], int32_t(i), tp[i].area, faces, piece_of))
      continue;
    keep[i] = 1;
    any = true;
  }
  if (!any) return out;
  std::vector<uint8_t> pooled(faces.size(), 0);
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (keep[i]) {
      out.pieces.push_back(std::move(pieces[i]));
      out.tp.push_back(std::move(tp[i]));
    } else {
      for (uint32_t f : pieces[i]) pooled[size_t(localOf(faces, f))] = 1;
    }
  }
  // The pooled faces' connected parts, numbered by first face (as
  // labelComponents would number them over the whole mesh).
  std::vector<int32_t> comp(faces.size(), -1);
  Pieces pool;
  std::vector<uint32_t> stack;
  for (size_t s = 0; s < faces.size(); ++s) {
    if (!pooled[s] || comp[s] >= 0) continue;
    const int32_t id = int32_t(pool.size());
    pool.emplace_back();
    comp[s] = id;
    stack.push_back(uint32_t(s));
    while (!stack.empty()) {
      const uint32_t a = stack.back();
      stack.pop_back();
      cx.adj.forEachNeighbour(faces[a], [&](uint32_t g, uint32_t, uint32_t) {
        const int32_t lg = localOf(faces, g);
        if (lg < 0 || !pooled[size_t(lg)] || comp[size_t(lg)] >= 0) return;
        comp[size_t(lg)] = id;
        stack.push_back(uint32_t(lg));
      });
    }
  }
  for (size_t s = 0; s < faces.size(); ++s)
    if (comp[s] >= 0) pool[size_t(comp[s])].push_back(faces[s]);
  for (auto& pc : pool) {
    out.tp.push_back(cx.type(pc));
    out.pieces.push_back(std::move(pc));
  }
  out.apply = true;
  return out;
}

}  // namespace

void resegmentFreeform(const Context& cx, State& st) {
  // Each region's split depends on its own faces only: computed in
  // parallel, applied in region order.
  std::vector<int32_t> cand;
  for (int32_t r = 0; r < st.size(); ++r)
    if (st.typed[r].type == SurfaceType::Freeform && st.faces[r].size() >= cx.p.split_min_faces) cand.push_back(r);
  std::vector<Split> splits(cand.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, cand.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t c = range.begin(); c < range.end(); ++c) splits[c] = splitOne(cx, st.faces[cand[c]]);
  });
  for (size_t c = 0; c < cand.size(); ++c)
    if (splits[c].apply) st.replaceByPieces(cand[c], splits[c].pieces, splits[c].tp);
}

}  // namespace cadseg::typing
