// B-rep export, beyond the paper: the curve of each region-boundary chain,
// through its projected points: an exact line or circle where the points lie
// on one, else a B-spline approximation; the mesh polyline beside faceted
// regions.
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRep_Builder.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GeomAPI_PointsToBSpline.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Precision.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>

#include <algorithm>
#include <cmath>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

gp_Pnt pnt(const Vec3& v) { return gp_Pnt(v.x, v.y, v.z); }

struct Circle {
  Vec3 centre, normal;
  double radius = 0;
  bool ok = false;
};

// The circle through three points (normal by their order: a -> b -> c runs
// counter-clockwise about it).
Circle circleThrough(const Vec3& a, const Vec3& b, const Vec3& c) {
  Circle r;
  const Vec3 ab = b - a, ac = c - a, n = cross(ab, ac);
  const double nn = norm2(n);
  if (nn <= 1e-24 * norm2(ab) * norm2(ac) || nn == 0) return r;
  r.centre = a + (cross(n, ab) * norm2(ac) + cross(ac, n) * norm2(ab)) / (2 * nn);
  r.normal = normalized(n);
  r.radius = norm(a - r.centre);
  r.ok = std::isfinite(r.radius);
  return r;
}

double distanceToCircle(const Circle& c, const Vec3& p) {
  const Vec3 v = p - c.centre;
  const double h = dot(v, c.normal);
  return std::hypot(h, norm(v - c.normal * h) - c.radius);
}

double distanceToSegment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double l2 = norm2(ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

}  // namespace

TopoDS_Vertex EdgeBuilder::vertex(uint32_t v) {
  auto it = verts_.find(v);
  if (it != verts_.end()) return it->second;
  TopoDS_Vertex tv;
  BRep_Builder().MakeVertex(tv, pnt(pos_[v]), tol_);
  verts_.emplace(v, tv);
  return tv;
}

TopoDS_Edge EdgeBuilder::segment(uint32_t a, uint32_t b) {
  const uint64_t k = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  auto it = segs_.find(k);
  if (it == segs_.end()) {
    const uint32_t lo = std::min(a, b), hi = std::max(a, b);
    BRepBuilderAPI_MakeEdge me(vertex(lo), vertex(hi));
    it = segs_.emplace(k, me.IsDone() ? me.Edge() : TopoDS_Edge()).first;
    segs_at_[lo].push_back(k);
    segs_at_[hi].push_back(k);
    counts.polyline++;
  }
  if (it->second.IsNull()) return it->second;
  return a < b ? it->second : TopoDS::Edge(it->second.Reversed());
}

void EdgeBuilder::forget(uint32_t v) {
  verts_.erase(v);
  auto it = segs_at_.find(v);
  if (it == segs_at_.end()) return;
  for (uint64_t k : it->second) segs_.erase(k);  // keys already gone are no-ops
  segs_at_.erase(it);
}

void EdgeBuilder::drop(uint32_t a, uint32_t b) {
  segs_.erase((uint64_t(std::min(a, b)) << 32) | std::max(a, b));  // segs_at_ keeps the key: a no-op there
}

bool EdgeBuilder::curveEdge(const Chain& ch, TopoDS_Edge* e) {
  std::vector<Vec3> p;
  for (uint32_t v : ch.verts) p.push_back(pos_[v]);
  const size_t n = p.size();
  const TopoDS_Vertex v0 = vertex(ch.verts.front()), v1 = vertex(ch.verts.back());
  if (!ch.closed) {
    bool line = true;
    for (size_t i = 1; i + 1 < n && line; ++i) line = distanceToSegment(p.front(), p.back(), p[i]) <= tol_;
    if (line) {
      BRepBuilderAPI_MakeEdge me(v0, v1);
      if (!me.IsDone()) return false;
      *e = me.Edge();
      counts.line++;
      return true;
    }
  }
  // A circle through three spread points, accepted when every point is on it.
  const Circle c = circleThrough(p[0], p[n / 3], p[(2 * n) / 3]);
  bool on_circle = c.ok && n >= 4;
  for (size_t i = 0; i < n && on_circle; ++i) on_circle = distanceToCircle(c, p[i]) <= tol_;
  if (on_circle) {
    const Vec3 x = normalized(p[0] - c.centre);
    const gp_Ax2 ax(pnt(c.centre), gp_Dir(c.normal.x, c.normal.y, c.normal.z), gp_Dir(x.x, x.y, x.z));
    Handle(Geom_Circle) circ = new Geom_Circle(gp_Circ(ax, c.radius));
    double u1 = 2 * M_PI;
    if (!ch.closed) {
      const Vec3 q = p.back() - c.centre;
      const Vec3 y = cross(c.normal, x);
      u1 = std::atan2(dot(q, y), dot(q, x));
      if (u1 <= 0) u1 += 2 * M_PI;
    }
    BRepBuilderAPI_MakeEdge me(circ, v0, v1, 0.0, u1);
    if (me.IsDone()) {
      *e = me.Edge();
      counts.circle++;
      return true;
    }
  }
  TColgp_Array1OfPnt arr(1, int(n));
  for (size_t i = 0; i < n; ++i) arr.SetValue(int(i) + 1, pnt(p[i]));
  GeomAPI_PointsToBSpline fit(arr, 3, 8, GeomAbs_C2, tol_);
  if (!fit.IsDone()) return false;
  Handle(Geom_BSplineCurve) bs = fit.Curve();
  BRepBuilderAPI_MakeEdge me(bs, v0, v1, bs->FirstParameter(), bs->LastParameter());
  if (!me.IsDone()) return false;
  *e = me.Edge();
  counts.bspline++;
  return true;
}

std::vector<TopoDS_Edge> EdgeBuilder::chainEdges(const Chain& ch, bool polyline) {
  std::vector<TopoDS_Edge> out;
  if (!polyline && ch.verts.size() >= 2) {
    TopoDS_Edge e;
    bool ok = false;
    try {
      ok = curveEdge(ch, &e);
    } catch (const Standard_Failure&) {
      ok = false;
    }
    if (ok) return {e};
  }
  for (size_t i = 0; i + 1 < ch.verts.size(); ++i) out.push_back(segment(ch.verts[i], ch.verts[i + 1]));
  return out;
}

}  // namespace cadseg::brep
