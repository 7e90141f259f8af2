// Per-region typing (beyond the paper): the simplest primitive that fits a
// region's vertices and facet normals, or freeform.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg {

using namespace typing;

Region typeFaces(const Mesh& m, const FaceMetrics& fm, const std::vector<uint32_t>& faces, const TypingParams& p,
                 const Primitive& hint) {
  Region r;
  r.faces = faces;
  const Sample s = sampleFaces(m, fm, faces);
  r.area = s.area;
  const double tol = tolerance(p, s.size);
  auto finish = [&](const FitResult& f) {
    r.type = f.prim.type;
    r.fit = f.prim;
    r.rms = f.rms;
    return r;
  };
  // A hint from §4 (a Gauss-map cylinder or cone) is kept when it still fits:
  // small regions cannot determine their surface on their own.
  if (hint.type != SurfaceType::Freeform && hint.type != SurfaceType::Plane) {
    const FitResult e = evaluateFit(hint, s.pts);
    auto planeFits = [&] {
      if (s.pts.size() < 3) return false;
      const auto pl = fitPlane(s.pts);
      return pl && accepts(*pl, tol, p) && planeNormalsAgree(fm, faces, pl->prim.axis, p.plane_normal_deg);
    };
    if (accepts(e, tol, p) && maxFacetSpan(m, faces, hint) <= p.max_facet_span_deg &&
        meanNormalDeviation(fm, faces, hint) <= p.curved_normal_deg && !planeFits()) {
      // Refit with the hint's axis when the region can carry it.
      if (s.pts.size() >= minPoints(hint.type))
        if (auto f = fitType(hint.type, s, hint.axis); f && accepts(*f, tol, p)) return finish(*f);
      return finish(e);
    }
  }
  for (SurfaceType t : {SurfaceType::Plane, SurfaceType::Cylinder, SurfaceType::Cone, SurfaceType::Sphere,
                        SurfaceType::Torus}) {
    if (s.pts.size() < minPoints(t)) continue;
    auto f = fitType(t, s, t == hint.type ? hint.axis : Vec3{});
    if (!f || !accepts(*f, tol, p)) continue;
    if (t == SurfaceType::Plane && !planeNormalsAgree(fm, faces, f->prim.axis, p.plane_normal_deg)) continue;
    if (maxFacetSpan(m, faces, f->prim) > p.max_facet_span_deg) continue;
    if (t != SurfaceType::Plane && meanNormalDeviation(fm, faces, f->prim) > p.curved_normal_deg) continue;
    return finish(*f);
  }
  r.type = SurfaceType::Freeform;
  r.fit = Primitive{};
  r.rms = 0;
  return r;
}

namespace typing {

void typeRegions(const Context& cx, State& st) {
  // Regions are typed independently (in parallel; results by index).
  const int32_t n = st.size();
  st.typed.assign(n, Region{});
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 1), [&](const tbb::blocked_range<int32_t>& range) {
    for (int32_t r = range.begin(); r < range.end(); ++r) {
      const int32_t o = st.origin[r];
      const Primitive hint = size_t(o) < st.input.size() ? st.input[o].fit : Primitive{};
      st.typed[r] = cx.type(st.faces[r], hint);
    }
  });
}

void State::replaceByPieces(int32_t r, std::vector<std::vector<uint32_t>>& pieces, std::vector<Region>& tp) {
  for (size_t i = 0; i < pieces.size(); ++i) {
    int32_t id = r;
    if (i > 0) {
      id = size();
      faces.emplace_back();
      typed.emplace_back();
    }
    faces[id] = std::move(pieces[i]);
    typed[id] = std::move(tp[i]);
    for (uint32_t f : faces[id]) rof[f] = id;
  }
}

}  // namespace typing
}  // namespace cadseg
