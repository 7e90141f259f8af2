// B-rep export, beyond the paper: the round-trip labelling — each input
// triangle gets the B-rep face its centroid lies on (projected onto the
// face's surface and classified inside its trimming loops), nearest first.
// Each face's classifier is made once (BRepTopAdaptor_FClass2d: its loops
// sampled in (u, v) once, OCCT's exact classifier only for points within
// tolerance of them), not per query: per query the exact classifier
// re-bounds and intersects every edge of the face, which made the labelling
// O(boundary triangles x face edges) (30 s of 40 on a 58k-triangle part).
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepLib.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <Geom_Plane.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <BRep_Tool.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>

#include <algorithm>
#include <limits>
#include <memory>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

// The face to classify against: a planar face's edges carry no stored pcurve
// (OCCT projects each edge onto the plane whenever it is asked for one), so
// a copy with them stored; other faces as they are.
TopoDS_Face classifiable(const TopoDS_Face& f) {
  if (Handle(Geom_Plane)::DownCast(BRep_Tool::Surface(f)).IsNull()) return f;
  const TopoDS_Face c = TopoDS::Face(BRepBuilderAPI_Copy(f).Shape());
  for (TopExp_Explorer ex(c, TopAbs_EDGE); ex.More(); ex.Next()) BRepLib::BuildPCurveForEdgeOnPlane(TopoDS::Edge(ex.Current()), c);
  return c;
}

}  // namespace

void labelTriangles(const Mesh& mesh, const Topology& topo, const std::vector<TopoDS_Face>& region_face,
                    const std::vector<Primitive>& prim, double tol, std::vector<int32_t>* out) {
  out->assign(mesh.numFaces(), -1);
  std::vector<Handle(ShapeAnalysis_Surface)> sas(region_face.size());
  std::vector<std::unique_ptr<BRepTopAdaptor_FClass2d>> cls(region_face.size());
  std::vector<int32_t> cand;
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const int32_t own = topo.label[f];
    if (region_face[own].IsNull()) {  // faceted: the triangle itself is a face
      (*out)[f] = own;
      continue;
    }
    cand.clear();
    for (int c = 0; c < 3; ++c)
      for (int32_t l : topo.labels_at[mesh.triangles[f][c]])
        if (!region_face[l].IsNull()) cand.push_back(l);
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    const Vec3 c = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
    const gp_Pnt p(c.x, c.y, c.z);
    double best = std::numeric_limits<double>::infinity();
    for (int32_t l : cand) {
      const double d = distanceTo(prim[l], c);
      if (d >= best) continue;
      try {
        if (sas[l].IsNull()) {
          sas[l] = new ShapeAnalysis_Surface(BRep_Tool::Surface(region_face[l]));
          cls[l] = std::make_unique<BRepTopAdaptor_FClass2d>(classifiable(region_face[l]), tol);
        }
        const gp_Pnt2d uv = sas[l]->ValueOfUV(p, tol);
        // No shift by periods: the (u, v) of the projection is the face's.
        const TopAbs_State st = cls[l]->Perform(uv, Standard_False);
        if (st != TopAbs_IN && st != TopAbs_ON) continue;
      } catch (const Standard_Failure&) {
        continue;
      }
      best = d;
      (*out)[f] = l;
    }
  }
}

}  // namespace cadseg::brep
