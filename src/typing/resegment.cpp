// Re-segmentation of freeform regions (beyond the paper): a freeform region
// may hold several surfaces (small features meshed densely); it is
// re-segmented on its own by paper §4 (through the Resegment callback that
// src/pipeline.cpp hands in) and the split kept when a piece fits.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "typing/passes.h"

namespace cadseg::typing {

Pieces resegmentPieces(const Mesh& m, const std::vector<uint32_t>& faces, const Resegment& resegment) {
  Mesh sub;
  std::unordered_map<uint32_t, uint32_t> vmap;
  sub.triangles.reserve(faces.size());
  for (uint32_t f : faces) {
    Tri t;
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = m.triangles[f][c];
      auto it = vmap.find(v);
      if (it == vmap.end()) {
        it = vmap.emplace(v, uint32_t(sub.positions.size())).first;
        sub.positions.push_back(m.positions[v]);
      }
      t[c] = it->second;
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

// A blend's grid quads are planar too: a plane piece is a true plane only
// when it is plane_area_ratio times larger than every face next to it in
// the region (paper §4.3's α_area rule), or when most of its boundary
// inside the region is a sharp edge (the box's faces), which a blend's
// quads never have. piece_of: per face, its piece in the region or -1.
bool keepPlane(const Context& cx, const std::vector<uint32_t>& piece, int32_t i, double area,
               const std::vector<int32_t>& piece_of) {
  double nb = 0, blen = 0, sharp = 0;
  const double cs = std::cos(cx.p.plane_sharp_deg * M_PI / 180.0);
  for (uint32_t f : piece)
    cx.adj.forEachNeighbour(f, [&](uint32_t g, uint32_t hf, uint32_t) {
      if (piece_of[g] < 0 || piece_of[g] == i) return;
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
// connected parts and retyped. apply false: the region stays whole.
Split splitOne(const Context& cx, const std::vector<uint32_t>& faces) {
  Split out;
  Pieces pieces = resegmentPieces(cx.m, faces, cx.resegment);
  if (pieces.size() <= 1) return out;
  std::vector<Region> tp;
  for (const auto& pc : pieces) tp.push_back(cx.type(pc));
  const size_t nf = cx.m.numFaces();
  std::vector<int32_t> piece_of(nf, -1);
  for (size_t i = 0; i < pieces.size(); ++i)
    for (uint32_t f : pieces[i]) piece_of[f] = int32_t(i);
  std::vector<uint8_t> keep(pieces.size(), 0);
  bool any = false;
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (tp[i].type == SurfaceType::Freeform) continue;
    if (tp[i].type == SurfaceType::Plane && !keepPlane(cx, pieces[i], int32_t(i), tp[i].area, piece_of)) continue;
    keep[i] = 1;
    any = true;
  }
  if (!any) return out;
  std::vector<int32_t> key(nf, -1), comp;
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (keep[i]) {
      out.pieces.push_back(std::move(pieces[i]));
      out.tp.push_back(std::move(tp[i]));
    } else {
      for (uint32_t f : pieces[i]) key[f] = 0;
    }
  }
  const uint32_t nc = labelComponents(cx.m, cx.adj, key, comp);
  Pieces pool(nc);
  for (uint32_t f : faces)
    if (comp[f] >= 0) pool[comp[f]].push_back(f);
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
