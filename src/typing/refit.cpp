// Final refit and renumbering (beyond the paper): merged roots are refitted
// as one region, regions numbered by first face.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

void renumberByFirstFace(std::vector<Region>& regions, std::vector<int32_t>& rof) {
  std::stable_sort(regions.begin(), regions.end(),
                   [](const Region& a, const Region& b) { return a.faces[0] < b.faces[0]; });
  for (size_t i = 0; i < regions.size(); ++i) {
    regions[i].id = uint32_t(i);
    for (uint32_t f : regions[i].faces) rof[f] = int32_t(i);
  }
}

Region typeKeepingSurface(const Context& cx, const std::vector<uint32_t>& faces, const Primitive& surface) {
  Region o = cx.type(faces, surface);
  if (o.type == SurfaceType::Freeform && surface.type != SurfaceType::Freeform) {
    o.type = surface.type;
    o.fit = surface;
    o.rms = evaluateFit(surface, sampleFaces(cx.m, cx.fm, faces).pts).rms;
  }
  return o;
}

void refitAndRenumber(const Context& cx, State& st) {
  RegionGraph& g = *st.graph;
  const size_t nf = cx.m.numFaces();
  const int32_t n = st.size();
  std::vector<int32_t> newid(n, -1);
  std::vector<Region> out;
  std::vector<int32_t> rof2(nf, -1);
  for (uint32_t f = 0; f < nf; ++f) {
    if (st.rof[f] < 0) continue;
    const int32_t root = g.find(st.rof[f]);
    if (newid[root] < 0) {
      newid[root] = int32_t(out.size());
      out.emplace_back();
    }
    rof2[f] = newid[root];
    out[newid[root]].faces.push_back(f);
  }
  // Regions absorbed into a freeform root (absorb_tiny.cpp) take no part in
  // its fit: their faces are added to the refitted region.
  auto absorbed = [&](int32_t r) { return !st.absorbed.empty() && st.absorbed[r]; };
  std::vector<int32_t> members(n, 0);
  for (int32_t r = 0; r < n; ++r)
    if (!st.faces[r].empty() && !absorbed(r)) ++members[g.find(r)];
  std::vector<int32_t> roots;
  for (int32_t r = 0; r < n; ++r)
    if (!st.faces[r].empty() && g.find(r) == r) roots.push_back(r);
  // Roots are refitted independently (in parallel; each writes its own region).
  tbb::parallel_for(tbb::blocked_range<size_t>(0, roots.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t i = range.begin(); i < range.end(); ++i) {
      const int32_t r = roots[i];
      const Primitive& pr = g.prim[r];
      Region& o = out[newid[r]];
      // The absorbed faces' area, added to the region's own.
      double extra = 0;
      if (!st.absorbed.empty())
        for (uint32_t f : o.faces)
          if (absorbed(st.rof[f])) extra += cx.fm.area[f];
      if (members[r] == 1) {
        std::vector<uint32_t> all = std::move(o.faces);
        o = st.typed[r];
        o.faces = std::move(all);
        o.area += extra;
      } else {
        std::vector<uint32_t> all = std::move(o.faces), fs;  // fs: the faces fitted
        fs.reserve(all.size());
        for (uint32_t f : all)
          if (!absorbed(st.rof[f])) fs.push_back(f);
        // Absorbed fragments may spoil the union's fit: the surface is still
        // the one the largest member defined.
        o = typeKeepingSurface(cx, fs, pr);
        o.faces = std::move(all);
        o.area += extra;
      }
      o.id = uint32_t(newid[r]);
    }
  });
  st.rof = std::move(rof2);
  st.result = std::move(out);
}

}  // namespace cadseg::typing
