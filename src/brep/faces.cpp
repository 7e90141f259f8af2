// B-rep export, beyond the paper: a region's face on its fitted surface,
// bounded by its boundary loops; the faceted fallback (one planar face per
// triangle).
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_SphericalSurface.hxx>
#include <ElSLib.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <gp_Torus.hxx>
#include <ShapeFix_Face.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax3.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

gp_Pnt pnt(const Vec3& v) { return gp_Pnt(v.x, v.y, v.z); }
gp_Dir dir(const Vec3& v) { return gp_Dir(v.x, v.y, v.z); }

std::string fmtArea(double a) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", a);
  return buf;
}

// OCCT keeps no pcurves on planes: every BRep_Tool::CurveOnSurface call
// (ShapeFix, BRepCheck, the STEP writer, UV bounds) projects the edge's
// curve onto the plane again, which was a third of `cadseg brep`'s time.
// Stored once here, they are the same curves, looked up.
void storePlanePCurves(const TopoDS_Face& f) {
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next())
    BRepLib::BuildPCurveForEdgeOnPlane(TopoDS::Edge(ex.Current()), f);
}

}  // namespace

Handle(Geom_Surface) makeSurface(const Primitive& p, const Vec3& ref) {
  if (p.type != SurfaceType::Plane && p.type != SurfaceType::Sphere && norm2(p.axis) == 0) return nullptr;
  switch (p.type) {
    case SurfaceType::Plane:
      if (norm2(p.axis) == 0) return nullptr;
      return new Geom_Plane(gp_Ax3(pnt(p.axis * p.offset), dir(p.axis)));
    case SurfaceType::Cylinder:
      if (!(p.radius > 0)) return nullptr;
      return new Geom_CylindricalSurface(gp_Ax3(pnt(p.point), dir(p.axis)), p.radius);
    case SurfaceType::Cone: {
      if (!(p.angle > 1e-6 && p.angle < M_PI / 2 - 1e-6)) return nullptr;
      // Reference circle at the region's height: keeps (u, v) away from the apex.
      double h = dot(ref - p.point, p.axis);
      if (!(h > 0)) h = 1;
      return new Geom_ConicalSurface(gp_Ax3(pnt(p.point + p.axis * h), dir(p.axis)), p.angle, h * std::tan(p.angle));
    }
    case SurfaceType::Sphere:
      if (!(p.radius > 0)) return nullptr;
      return new Geom_SphericalSurface(gp_Ax3(pnt(p.point), gp_Dir(0, 0, 1)), p.radius);
    case SurfaceType::Torus:
      // A spindle torus (minor > major) is one too; a lemon (major < 0) is not.
      if (!(p.radius2 > 0 && p.radius > 0)) return nullptr;
      {
        // The tube angle v's seam (v = 0, the outer equator) is where fillet
        // tori meet their cylinder; a v window centred on the region keeps
        // every boundary's pcurve on one side of it.
        const gp_Torus tor(gp_Ax3(pnt(p.point), dir(p.axis)), p.radius, p.radius2);
        double u = 0, v = 0;
        ElSLib::Parameters(tor, pnt(ref), u, v);
        return new Geom_RectangularTrimmedSurface(new Geom_ToroidalSurface(tor), 0, 2 * M_PI, v - M_PI, v + M_PI);
      }
    case SurfaceType::Freeform: break;
  }
  return nullptr;
}

bool normalAgrees(const Handle(Geom_Surface)& surf, const Vec3& p, const Vec3& n) {
  GeomAPI_ProjectPointOnSurf proj(pnt(p), surf);
  if (proj.NbPoints() == 0) return true;
  double u = 0, v = 0;
  proj.LowerDistanceParameters(u, v);
  GeomLProp_SLProps props(surf, u, v, 1, 1e-9);
  if (!props.IsNormalDefined()) return true;
  const gp_Dir d = props.Normal();
  return d.X() * n.x + d.Y() * n.y + d.Z() * n.z >= 0;
}

std::vector<std::vector<TopoDS_Edge>> regionLoops(const Topology& t, int32_t region, const std::vector<uint32_t>& chains,
                                                  const std::vector<std::vector<TopoDS_Edge>>& chain_edges) {
  struct Use {
    uint32_t from, to;
    std::vector<TopoDS_Edge> edges;
  };
  std::vector<Use> uses;
  for (uint32_t c : chains) {
    const Chain& ch = t.chains[c];
    if (ch.left == region) uses.push_back({ch.verts.front(), ch.verts.back(), chain_edges[c]});
    if (ch.right == region) {
      Use u{ch.verts.back(), ch.verts.front(), {}};
      for (auto it = chain_edges[c].rbegin(); it != chain_edges[c].rend(); ++it)
        u.edges.push_back(TopoDS::Edge(it->Reversed()));
      uses.push_back(std::move(u));
    }
  }
  std::multimap<uint32_t, size_t> starting;
  for (size_t i = 0; i < uses.size(); ++i) starting.emplace(uses[i].from, i);
  std::vector<uint8_t> used(uses.size(), 0);
  std::vector<std::vector<TopoDS_Edge>> loops;
  for (size_t i = 0; i < uses.size(); ++i) {
    if (used[i]) continue;
    std::vector<TopoDS_Edge> loop;
    size_t cur = i;
    const uint32_t start = uses[i].from;
    for (;;) {
      used[cur] = 1;
      loop.insert(loop.end(), uses[cur].edges.begin(), uses[cur].edges.end());
      const uint32_t v = uses[cur].to;
      if (v == start) break;
      size_t next = SIZE_MAX;
      for (auto [it, end] = starting.equal_range(v); it != end; ++it)
        if (!used[it->second]) { next = it->second; break; }
      if (next == SIZE_MAX) break;  // open loop: ShapeFix reports it
      cur = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

TopoDS_Face analyticFace(const Handle(Geom_Surface)& surf, const std::vector<std::vector<TopoDS_Edge>>& loops,
                         bool flip, double tol, double mesh_area, std::string* why) {
  try {
    TopoDS_Face f;
    if (loops.empty()) {
      // A whole sphere or torus: the surface's natural bounds (a torus's, not
      // of the v window makeSurface trims it to for bounded faces).
      Handle(Geom_Surface) whole = surf;
      if (const auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(surf)) whole = t->BasisSurface();
      const bool sphere = !Handle(Geom_SphericalSurface)::DownCast(whole).IsNull();
      if (!whole->IsUPeriodic() || !(whole->IsVClosed() || sphere)) {
        *why = "no boundary loop on an open surface";
        return {};
      }
      BRepBuilderAPI_MakeFace mf(whole, tol);
      if (!mf.IsDone()) {
        *why = "natural-bounds face failed";
        return {};
      }
      f = mf.Face();
    } else {
      for (const auto& loop : loops)
        for (const TopoDS_Edge& e : loop)
          if (e.IsNull()) {  // two boundary vertices projected onto one point: no edge between them
            *why = "a boundary edge is degenerate (two of its vertices projected onto one point)";
            return {};
          }
      BRep_Builder b;
      b.MakeFace(f, surf, tol);
      for (const auto& loop : loops) {
        TopoDS_Wire w;
        b.MakeWire(w);
        for (const TopoDS_Edge& e : loop) b.Add(w, e);
        w.Closed(true);
        b.Add(f, flip ? TopoDS::Wire(w.Reversed()) : w);
      }
      const bool plane = !Handle(Geom_Plane)::DownCast(surf).IsNull();
      if (plane) storePlanePCurves(f);
      ShapeFix_Face fix(f);
      fix.SetPrecision(tol);
      fix.SetMaxTolerance(100 * tol);
      // OCCT 7.6 dereferences the null reshape context in this fix (a cone
      // face with one loop around its axis): it crashed on occt__as1_motor.
      // Off, such a face is checked like any other and faceted if invalid.
      fix.FixPeriodicDegeneratedMode() = 0;
      fix.Perform();
      f = fix.Face();
      if (plane) storePlanePCurves(f);  // edges ShapeFix made
      // Edge tolerances up to the curves' real distance from the surface.
      BRepLib::SameParameter(f, tol, Standard_True);
      BRepLib::UpdateTolerances(f, Standard_True);
    }
    if (flip) f.Reverse();
    if (!BRepCheck_Analyzer(f).IsValid()) {
      *why = "face fails BRepCheck after ShapeFix_Face";
      return {};
    }
    // A valid face can still bound the wrong part of its surface (on a
    // torus, the band beside the region's): its area is then far from the
    // triangles'. Chords are shorter than arcs, so the face may be larger,
    // by a few percent on coarse strips, never by a quarter; never smaller
    // than 4/5.
    if (mesh_area > 0) {
      GProp_GProps props;
      BRepGProp::SurfaceProperties(f, props);
      const double a = props.Mass();
      if (!(a <= 1.25 * mesh_area + tol * tol && a >= 0.8 * mesh_area - tol * tol)) {
        *why = "the face's area " + fmtArea(a) + " is not its triangles' " + fmtArea(mesh_area) +
               " (it bounds another part of its surface)";
        return {};
      }
    }
    return f;
  } catch (const Standard_Failure& e) {
    *why = std::string("OCCT: ") + e.GetMessageString();
    return {};
  }
}

std::vector<TopoDS_Face> facetedFaces(const Mesh& mesh, const std::vector<uint32_t>& faces,
                                      const std::vector<Vec3>& pos, double tol, EdgeBuilder& eb, size_t* skipped) {
  std::vector<TopoDS_Face> out;
  BRep_Builder b;
  for (uint32_t f : faces) {
    const Tri& t = mesh.triangles[f];
    const Vec3 n = cross(pos[t[1]] - pos[t[0]], pos[t[2]] - pos[t[0]]);
    const double longest =
        std::sqrt(std::max({norm2(pos[t[1]] - pos[t[0]]), norm2(pos[t[2]] - pos[t[1]]), norm2(pos[t[0]] - pos[t[2]])}));
    // A sliver (height below 1e-3 of the tolerance: exporters write some of
    // area 1e-14) is no face OCCT accepts (its wire self-intersects).
    const bool sliver = !(norm(n) > 1e-3 * tol * longest);
    const TopoDS_Edge e0 = eb.segment(t[0], t[1]), e1 = eb.segment(t[1], t[2]), e2 = eb.segment(t[2], t[0]);
    if (sliver || e0.IsNull() || e1.IsNull() || e2.IsNull()) {
      ++*skipped;
      continue;
    }
    TopoDS_Wire w;
    b.MakeWire(w);
    b.Add(w, e0);
    b.Add(w, e1);
    b.Add(w, e2);
    w.Closed(true);
    BRepBuilderAPI_MakeFace mf(gp_Pln(pnt(pos[t[0]]), dir(normalized(n))), w, true);
    if (mf.IsDone()) {
      storePlanePCurves(mf.Face());
      out.push_back(mf.Face());
    }
    else ++*skipped;
  }
  return out;
}

}  // namespace cadseg::brep
