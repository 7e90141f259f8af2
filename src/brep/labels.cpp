// B-rep export, beyond the paper: the round-trip labelling — each input
// triangle gets the B-rep face its centroid lies on (projected onto the
// face's surface and classified inside its trimming loops), nearest first,
// its own region's face on a tie.
// Each face's loops are sampled once into (u, v) polygons, each edge's
// pcurve within the tolerance (GCPnts_QuasiUniformDeflection); a centroid
// is on the face when its (u, v) is inside them (even-odd over all loops)
// or within the tolerance of one, as OCCT's classifier's IN or ON. That
// classifier (BRepClass_FaceClassifier) re-bounds and intersects every edge
// of the face per query: asked per centroid it made the labelling 30 of the
// 40 s of a 58k-triangle part, and asked only for centroids near a loop it
// still cost more than the rest of the construction.
#include <BRepAdaptor_Curve2d.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_QuasiUniformDeflection.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

struct UV {
  double u, v;
};

enum class Where { In, Out, Near };

// A face's loops as (u, v) segments, and their bounding box.
class FacePolygons {
 public:
  FacePolygons(const TopoDS_Face& face, double tol) : tol_(tol) {
    TopoDS_Face f = face;
    f.Orientation(TopAbs_FORWARD);
    // Periods of the (untrimmed) surface: a projected (u, v) may come a
    // period away from where the loops' pcurves run.
    Handle(Geom_Surface) basis = BRep_Tool::Surface(f);
    while (const auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(basis)) basis = t->BasisSurface();
    if (basis->IsUPeriodic()) uperiod_ = basis->UPeriod();
    if (basis->IsVPeriodic()) vperiod_ = basis->VPeriod();
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
      if (BRep_Tool::Degenerated(e)) continue;  // a pole: a point in 3-D, a segment in (u, v)
      const BRepAdaptor_Curve2d c(e, f);
      std::vector<UV> pts;
      GCPnts_QuasiUniformDeflection d(c, tol, c.FirstParameter(), c.LastParameter());
      const int n = d.IsDone() ? d.NbPoints() : 0;
      if (n >= 2) {
        for (int i = 1; i <= n; ++i) pts.push_back(uv(c.Value(d.Parameter(i))));
      } else {
        for (int i = 0; i <= 64; ++i)
          pts.push_back(uv(c.Value(c.FirstParameter() + (c.LastParameter() - c.FirstParameter()) * i / 64.0)));
      }
      for (size_t i = 0; i + 1 < pts.size(); ++i) seg_.push_back({pts[i], pts[i + 1]});
    }
    lo_ = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    hi_ = {-lo_.u, -lo_.v};
    for (const auto& s : seg_)
      for (const UV& p : {s.a, s.b}) {
        lo_ = {std::min(lo_.u, p.u), std::min(lo_.v, p.v)};
        hi_ = {std::max(hi_.u, p.u), std::max(hi_.v, p.v)};
      }
  }

  // In: inside the loops (no loops: the whole surface); Near: within tol of
  // one. On a periodic surface, p or its images a period away.
  Where locate(const UV& p) const {
    if (seg_.empty()) return Where::In;
    Where best = Where::Out;
    for (double u : images(p.u, uperiod_, lo_.u, hi_.u))
      for (double v : images(p.v, vperiod_, lo_.v, hi_.v)) {
        const Where w = locateOnce({u, v});
        if (w == Where::In) return w;
        if (w == Where::Near) best = w;
      }
    return best;
  }

 private:
  // x and its images x + k * period within [lo - tol, hi + tol] (x alone
  // when not periodic).
  std::vector<double> images(double x, double period, double lo, double hi) const {
    if (!(period > 0)) return {x};
    std::vector<double> out;
    for (double y = x + std::ceil((lo - tol_ - x) / period) * period; y <= hi + tol_; y += period) out.push_back(y);
    if (out.empty()) out.push_back(x);
    return out;
  }

  Where locateOnce(const UV& p) const {
    if (p.u < lo_.u - tol_ || p.u > hi_.u + tol_ || p.v < lo_.v - tol_ || p.v > hi_.v + tol_) return Where::Out;
    bool inside = false;
    const double t2 = tol_ * tol_;
    for (const auto& s : seg_) {
      if ((s.a.v > p.v) != (s.b.v > p.v)) {
        const double x = s.a.u + (p.v - s.a.v) * (s.b.u - s.a.u) / (s.b.v - s.a.v);
        if (x > p.u) inside = !inside;
      }
      const double du = s.b.u - s.a.u, dv = s.b.v - s.a.v, l2 = du * du + dv * dv;
      const double t = l2 > 0 ? std::clamp(((p.u - s.a.u) * du + (p.v - s.a.v) * dv) / l2, 0.0, 1.0) : 0.0;
      const double eu = s.a.u + du * t - p.u, ev = s.a.v + dv * t - p.v;
      if (eu * eu + ev * ev <= t2) return Where::Near;
    }
    return inside ? Where::In : Where::Out;
  }

  static UV uv(const gp_Pnt2d& q) { return {q.X(), q.Y()}; }
  struct Seg {
    UV a, b;
  };
  double tol_;
  double uperiod_ = 0, vperiod_ = 0;
  std::vector<Seg> seg_;
  UV lo_{}, hi_{};
};

}  // namespace

void labelTriangles(const Mesh& mesh, const Topology& topo, const std::vector<TopoDS_Face>& region_face,
                    const std::vector<Primitive>& prim, double tol, std::vector<int32_t>* out) {
  out->assign(mesh.numFaces(), -1);
  std::vector<Handle(ShapeAnalysis_Surface)> sas(region_face.size());
  std::vector<std::unique_ptr<FacePolygons>> poly(region_face.size());
  std::vector<int32_t> cand;
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const int32_t own = topo.label[f];
    if (region_face[own].IsNull()) {  // faceted: the triangle itself is a face
      (*out)[f] = own;
      continue;
    }
    const Vec3 c = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
    const gp_Pnt p(c.x, c.y, c.z);
    auto where = [&](int32_t l) {  // the centroid against face l's loops
      if (sas[l].IsNull()) {
        sas[l] = new ShapeAnalysis_Surface(BRep_Tool::Surface(region_face[l]));
        poly[l] = std::make_unique<FacePolygons>(region_face[l], tol);
      }
      const gp_Pnt2d uv = sas[l]->ValueOfUV(p, tol);
      return poly[l]->locate({uv.X(), uv.Y()});
    };
    // A B-spline face is fitted to its own triangles: one whose centroid is
    // inside its loops, or within tol of one, lies on it (near a tangent
    // neighbour, that neighbour's surface can pass closer to the chord's
    // centroid); another's centroid only when strictly inside (outside its
    // loops a B-spline surface is an extrapolation that may pass close by).
    if (prim[own].type == SurfaceType::Freeform) {
      try {
        if (where(own) != Where::Out) {
          (*out)[f] = own;
          continue;
        }
      } catch (const Standard_Failure&) {
      }
    }
    cand.clear();
    for (int k = 0; k < 3; ++k)
      for (int32_t l : topo.labels_at[mesh.triangles[f][k]])
        if (!region_face[l].IsNull()) cand.push_back(l);
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    // The triangle's own region's face first: when its centroid is on it
    // within tol, that is the face it lies on, however close another comes
    // (coincident faces: copies of one body); else, and on a tie, only a
    // nearer face replaces it.
    const auto it = std::find(cand.begin(), cand.end(), own);
    if (it != cand.end()) std::rotate(cand.begin(), it, it + 1);
    double best = std::numeric_limits<double>::infinity();
    for (int32_t l : cand) {
      if (l != own && (*out)[f] == own && best <= tol) break;
      // A B-spline face's distance: the projection's (below).
      const bool bspline = prim[l].type == SurfaceType::Freeform;
      double d = bspline ? 0 : distanceTo(prim[l], c);
      if (d >= best) continue;
      try {
        const Where w = where(l);
        if (bspline && (d = sas[l]->Gap()) >= best) continue;
        if (w == Where::Out || (bspline && w != Where::In)) continue;
      } catch (const Standard_Failure&) {
        continue;
      }
      best = d;
      (*out)[f] = l;
    }
  }
}

}  // namespace cadseg::brep
