// Faces claimed by the exact surface beside them (beyond the paper; issue
// 14's quality at ~1M, issue 15): a CAD tessellation's vertices lie on their
// B-rep face's surface to float noise, so a region that its surface fits to
// CAD precision (exact_type_tol) owns the faces beside it, in a region that
// no surface fits that well, whose corners lie on its surface too. At high
// densities §5 and the merges leave such rims in a neighbour fitted only
// within the looser tolerance (a slice of a 0.2 mm hole in a cylinder of
// radius 0.445 spanning it and its fillet). Runs last, on the final
// regions; refits what changed and renumbers by first face.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "fit/basis.h"
#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

namespace {

// The angle (radians) that the faces' corners cover around a cylinder's or
// cone's axis: 2 pi less the widest gap between them.
double angularCover(const Mesh& m, const std::vector<uint32_t>& faces, const Primitive& q) {
  const auto [e1, e2] = fit::perpendicularPair(normalized(q.axis));
  std::vector<double> th;
  th.reserve(3 * faces.size());
  for (uint32_t f : faces)
    for (int c = 0; c < 3; ++c) {
      const Vec3 v = m.corner(f, c) - q.point;
      th.push_back(std::atan2(dot(v, e2), dot(v, e1)));
    }
  std::sort(th.begin(), th.end());
  double gap = th.front() + 2 * M_PI - th.back();
  for (size_t i = 1; i < th.size(); ++i) gap = std::max(gap, th[i] - th[i - 1]);
  return 2 * M_PI - gap;
}

// Region r is its surface to CAD precision: a fitted type with more than
// tiny_region_faces faces whose vertices determine it, RMS at most
// exact_type_tol and every vertex within lim of it. Determined: a plane; a
// curved type with the vertices deep inside that typeFaces asks for, or
// twice its minPoints vertices in all (a ring of one row: its two circles
// fix a sphere or cone), or a cylinder or cone whose corners cover a
// quarter turn around its axis (a hole's arc meshed as one row). A short
// band's few vertices on two short arcs lie on many surfaces (a piece of a
// fine chamfer cone fits a wrong cylinder to CAD precision).
bool exactRegion(const Context& cx, const Region& r, double lim) {
  const TypingParams& p = cx.p;
  if (r.type == SurfaceType::Freeform || r.faces.size() <= p.tiny_region_faces || !(r.rms <= p.exact_type_tol))
    return false;
  if (r.type != SurfaceType::Plane && deepInteriorVertices(cx.m, r.faces) < minPoints(r.type)) {
    const bool axial = r.type == SurfaceType::Cylinder || r.type == SurfaceType::Cone;
    const bool many = sampleFaces(cx.m, cx.fm, r.faces).pts.size() >= 2 * minPoints(r.type);
    if (!many && !(axial && angularCover(cx.m, r.faces, r.fit) >= M_PI / 2)) return false;
  }
  return maxDeviation(cx.m, r.faces, r.fit, lim) <= lim;
}

}  // namespace

void claimExact(const Context& cx, State& st) {
  const TypingParams& p = cx.p;
  std::vector<Region>& regions = st.result;
  const size_t n = regions.size();
  const double lim = p.max_dev_factor * p.exact_type_tol;  // largest vertex distance, as accepts() allows
  std::vector<uint8_t> exact(n, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 16), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t i = range.begin(); i < range.end(); ++i) exact[i] = exactRegion(cx, regions[i], lim);
  });
  // sag: the largest distance of one of the region's own face centroids from
  // its surface (its chords' sagitta).
  auto onSurface = [&](uint32_t f, const Primitive& q, double sag) {
    for (uint32_t v : cx.m.triangles[f])
      if (!(distanceTo(q, cx.m.positions[v]) <= lim)) return false;
    // A chord flat whose corners all lie on the surface (a shaft's flat on
    // its cylinder) sags far deeper than the surface's own facets.
    if (!(distanceTo(q, cx.fm.centroid(f)) <= 2 * sag + lim)) return false;
    // A face across the surface (corners on it, normal away) is not on it;
    // a plane's faces agree with its normal as typing asks (plane_normal_deg).
    return faceNormalDeg(cx.fm, f, q) <= (q.type == SurfaceType::Plane ? p.plane_normal_deg : p.curved_normal_deg);
  };
  // Exact regions in id order (by first face: independent of input order)
  // grow breadth first over the faces of inexact regions of their body.
  std::vector<int32_t> owner = st.rof;  // per face: its region after the claims
  std::vector<uint8_t> touched(n, 0);
  std::vector<uint32_t> queue;
  bool changed = false;
  for (size_t r = 0; r < n; ++r) {
    if (!exact[r]) continue;
    const Primitive& q = regions[r].fit;
    double sag = 0;
    for (uint32_t f : regions[r].faces) sag = std::max(sag, distanceTo(q, cx.fm.centroid(f)));
    queue.assign(regions[r].faces.begin(), regions[r].faces.end());
    for (size_t head = 0; head < queue.size(); ++head) {
      const uint32_t f = queue[head];
      cx.adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
        const int32_t o = owner[g];
        if (o < 0 || o == int32_t(r) || exact[size_t(o)]) return;  // exact regions' faces (claimed ones too) stay
        if (!st.body.empty() && st.body[g] != st.body[f]) return;
        if (!onSurface(g, q, sag)) return;
        touched[size_t(o)] = touched[r] = 1;
        owner[g] = int32_t(r);
        queue.push_back(g);
        changed = true;
      });
    }
  }
  if (!changed) return;
  std::vector<std::vector<uint32_t>> faces(n);
  for (uint32_t f = 0; f < owner.size(); ++f)
    if (owner[f] >= 0) faces[size_t(owner[f])].push_back(f);
  // An exact region keeps its surface (the faces it took lie on it: its RMS
  // is recomputed); the others that lost faces are refitted (in parallel;
  // each its own), the surface they had as hint; one that no longer fits
  // any keeps its surface (typeKeepingSurface, as refit.cpp keeps a
  // union's); a region left without faces is gone.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t i = range.begin(); i < range.end(); ++i) {
      if (!touched[i] || faces[i].empty()) continue;
      if (exact[i]) {
        const Sample s = sampleFaces(cx.m, cx.fm, faces[i]);
        regions[i].faces = faces[i];
        regions[i].area = s.area;
        regions[i].rms = evaluateFit(regions[i].fit, s.pts).rms;
        continue;
      }
      regions[i] = typeKeepingSurface(cx, faces[i], regions[i].fit);
    }
  });
  std::vector<Region> out;
  for (size_t i = 0; i < n; ++i)
    if (!faces[i].empty()) out.push_back(std::move(regions[i]));
  regions = std::move(out);
  renumberByFirstFace(regions, st.rof);
}

}  // namespace cadseg::typing
