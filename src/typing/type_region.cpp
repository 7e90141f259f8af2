// Per-region typing (beyond the paper): the simplest primitive that fits a
// region's vertices and facet normals, or freeform.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg {

using namespace typing;

namespace {

// A large region's curved fits (the torus retry, the exact tier) run on a
// stride subsample of kSub to 2 x kSub points and are checked on every vertex.
constexpr size_t kSub = 1024;

Sample strided(const Sample& s) {
  Sample sub;
  const size_t stride = s.pts.size() / kSub;
  for (size_t i = 0; i < s.pts.size(); i += stride) sub.pts.push_back(s.pts[i]), sub.nrm.push_back(s.nrm[i]);
  return sub;
}

// The torus fitted from a cone's axis (on a subsample when large), evaluated on every vertex.
std::optional<FitResult> torusFromCone(const Sample& s, const Primitive& cone, bool large) {
  if (!large) return fitTorus(s.pts, s.nrm, &cone);
  const Sample sub = strided(s);
  std::optional<FitResult> alt = fitTorus(sub.pts, sub.nrm, &cone);
  if (alt) alt = evaluateFit(alt->prim, s.pts);
  return alt;
}

}  // namespace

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
  // Fits by type, each computed once (plane .. torus).
  std::optional<FitResult> fits[5];
  bool fitted[5] = {};
  auto fitOnce = [&](SurfaceType t) -> const std::optional<FitResult>& {
    const int i = int(t);
    if (!fitted[i])
      fits[i] = s.pts.size() >= minPoints(t) ? fitType(t, s, t == hint.type ? hint.axis : Vec3{}) : std::nullopt;
    fitted[i] = true;
    return fits[i];
  };
  // A narrow torus band (a few rows of a roll) leaves the normal lines'
  // axis too rough for the torus fit to find its way from; a cone through
  // the band has the torus's axis. Where the plain fit does not hold, the
  // torus is fitted again from the cone's axis, and kept only when it holds
  // the vertices to CAD precision (exact_type_tol: a torus found this way
  // within the looser tolerance is a freeform face's approximation), and
  // only on a region of at least twice minPoints: a few faces of a
  // B-spline lie on some torus to that precision as well.
  const bool large = s.pts.size() > 2 * kSub;
  bool torus_retried = false;
  auto fitOf = [&](SurfaceType t) -> const std::optional<FitResult>& {
    const std::optional<FitResult>& f = fitOnce(t);
    if (t != SurfaceType::Torus || torus_retried || (f && accepts(*f, tol, p))) return f;
    torus_retried = true;
    if (s.pts.size() < 2 * minPoints(SurfaceType::Torus)) return f;
    if (const std::optional<FitResult>& cone = fitOnce(SurfaceType::Cone)) {
      const std::optional<FitResult> alt = torusFromCone(s, cone->prim, large);
      if (alt && p.exact_type_tol > 0 && accepts(*alt, p.exact_type_tol, p)) fits[int(t)] = alt;
    }
    return fits[int(t)];
  };
  // Fit f of type t types the region at tolerance tl: its vertices, facet
  // normals and facet spans agree.
  auto holds = [&](SurfaceType t, const std::optional<FitResult>& f, double tl) {
    if (!f || !accepts(*f, tl, p)) return false;
    if (t == SurfaceType::Plane && !planeNormalsAgree(fm, faces, f->prim.axis, p.plane_normal_deg)) return false;
    if (maxFacetSpan(m, faces, f->prim) > p.max_facet_span_deg) return false;
    return t == SurfaceType::Plane || meanNormalDeviation(fm, faces, f->prim) <= p.curved_normal_deg;
  };
  auto passes = [&](SurfaceType t, double tl) { return holds(t, fitOf(t), tl); };
  // A curved type of a large region is fitted on a strided subsample (1,024
  // points) and checked on every vertex: where it holds them exactly, it is
  // the region's fit (the full fit would only move it within float noise);
  // elsewhere the exact tier costs one pass over the vertices per type.
  const double exact = p.exact_type_tol;
  auto subsampleFit = [&](SurfaceType t) -> std::optional<FitResult> {
    const auto f = fitType(t, strided(s), t == hint.type ? hint.axis : Vec3{});
    if (!f) return std::nullopt;
    return evaluateFit(f->prim, s.pts);
  };
  // A few rows lie exactly on many surfaces (two coaxial circles on a
  // cylinder, a cone and a sphere, three on a torus): a curved type is
  // exact only with vertices deep inside the region to tell.
  std::optional<size_t> interior;
  auto determined = [&](SurfaceType t) {
    if (t == SurfaceType::Plane) return true;
    if (!interior) interior = deepInteriorVertices(m, faces);
    return *interior >= minPoints(t);
  };
  // A CAD tessellation's vertices lie on its surface: the simplest type that
  // fits them exactly wins over a simpler one that only fits within tol (a
  // torus strip fits a cylinder within tol at fine densities).
  if (exact > 0)
    for (SurfaceType t : {SurfaceType::Plane, SurfaceType::Cylinder, SurfaceType::Cone, SurfaceType::Sphere,
                          SurfaceType::Torus}) {
      if (!determined(t)) continue;
      const std::optional<FitResult> f = t == SurfaceType::Plane || !large ? fitOf(t) : subsampleFit(t);
      if (holds(t, f, exact)) return finish(*f);
    }
  // A plane is every curved type's limit: at fine densities a plane region
  // keeps a fringe of its fillet's first row, fails plane_normal_deg on it,
  // and a cylinder of radius 100x the part fits as well. Where the plane
  // holds the vertices and most of the area agrees with its normal, the
  // region is that plane (TypingParams::plane_fringe_share).
  std::optional<bool> flat;
  auto flatter = [&] {
    if (!flat) {
      const std::optional<FitResult>& pl = fitOf(SurfaceType::Plane);
      flat = pl && accepts(*pl, tol, p) &&
             offPlaneAreaShare(fm, faces, pl->prim.axis, p.plane_normal_deg) < p.plane_fringe_share;
    }
    return *flat;
  };
  // A hint from §4 (a Gauss-map cylinder or cone) is kept when it still fits:
  // small regions cannot determine their surface on their own.
  if (hint.type != SurfaceType::Freeform && hint.type != SurfaceType::Plane) {
    const FitResult e = evaluateFit(hint, s.pts);
    if (accepts(e, tol, p) && !flatter() && maxFacetSpan(m, faces, hint) <= p.max_facet_span_deg &&
        meanNormalDeviation(fm, faces, hint) <= p.curved_normal_deg && !passes(SurfaceType::Plane, tol)) {
      // Refit with the hint's axis when the region can carry it.
      if (s.pts.size() >= minPoints(hint.type))
        if (const auto& f = fitOf(hint.type); f && accepts(*f, tol, p)) return finish(*f);
      return finish(e);
    }
  }
  for (SurfaceType t : {SurfaceType::Plane, SurfaceType::Cylinder, SurfaceType::Cone, SurfaceType::Sphere,
                        SurfaceType::Torus})
    if (passes(t, tol)) {
      if (t != SurfaceType::Plane && flatter()) return finish(*fitOf(SurfaceType::Plane));
      return finish(*fitOf(t));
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
