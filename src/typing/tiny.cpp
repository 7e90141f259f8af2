// Tiny regions (beyond the paper): regions of at most tiny_region_faces
// faces (often a planar quad that straddles two surfaces) are dissolved face
// by face: a face joins the neighbouring larger region whose primitive holds
// its three vertices (merge_factor x tolerance) and agrees with its normal,
// the best fitting one. Regions in id order, faces ascending: deterministic.
// The faces of a surface split by such a piece become adjacent again for
// the merging.
#include <algorithm>

#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

namespace {

// The region face f of region r joins, or -1. size_of(q): region q's size.
template <class SizeOf>
int32_t hostOf(const Context& cx, const State& st, int32_t r, uint32_t f, SizeOf&& size_of) {
  const TypingParams& p = cx.p;
  int32_t best = -1;
  double best_dev = 0;
  cx.adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
    const int32_t q = st.rof[g];
    if (q < 0 || q == r || st.body[g] != st.body[f] || st.faces[q].size() <= p.tiny_region_faces) return;
    const Primitive& pr = st.typed[q].fit;
    if (pr.type == SurfaceType::Freeform) return;
    const double tol = p.merge_factor * tolerance(p, size_of(q));
    double dev = 0;
    for (uint32_t v : cx.m.triangles[f]) dev = std::max(dev, distanceTo(pr, cx.m.positions[v]));
    if (dev > tol) return;
    const double lim = pr.type == SurfaceType::Plane ? p.plane_normal_deg : p.curved_normal_deg;
    if (faceNormalDeg(cx.fm, f, pr) > lim) return;
    // A chord plane (a shaft's flat) has its corners on the cylinder.
    if (pr.type != SurfaceType::Plane && maxFacetSpan(cx.m, {f}, pr) > p.max_facet_span_deg) return;
    if (best < 0 || dev < best_dev || (dev == best_dev && q < best)) {
      best = q;
      best_dev = dev;
    }
  });
  return best;
}

}  // namespace

void dissolveTiny(const Context& cx, State& st) {
  const TypingParams& p = cx.p;
  std::vector<double> size(st.size(), 0);
  auto sizeOf = [&](int32_t r) {
    // Cached; 1e-300 marks "computed" for a region of zero size.
    if (size[r] == 0 && !st.faces[r].empty()) size[r] = std::max(sampleFaces(cx.m, cx.fm, st.faces[r]).size, 1e-300);
    return size[r];
  };
  for (int32_t r = 0; r < st.size(); ++r) {
    if (st.faces[r].empty() || st.faces[r].size() > p.tiny_region_faces) continue;
    std::vector<uint32_t> keep;
    for (uint32_t f : st.faces[r]) {
      const int32_t best = hostOf(cx, st, r, f, sizeOf);
      if (best < 0) {
        keep.push_back(f);
        continue;
      }
      st.rof[f] = best;
      auto& bf = st.faces[best];
      bf.insert(std::upper_bound(bf.begin(), bf.end(), f), f);
      st.typed[best].area += cx.fm.area[f];
    }
    if (keep.size() == st.faces[r].size()) continue;
    st.faces[r] = keep;
    if (!keep.empty()) st.typed[r] = cx.type(keep, st.typed[r].fit);
    else st.typed[r] = Region{};
  }
}

}  // namespace cadseg::typing
