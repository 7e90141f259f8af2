// B-rep export, beyond the paper: the round-trip labelling — each input
// triangle gets the B-rep face its centroid lies on (projected onto the
// face's surface and classified inside its trimming loops), nearest first.
#include <BRepClass_FaceClassifier.hxx>
#include <BRep_Tool.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>

#include <algorithm>
#include <limits>

#include "brep/internal.h"

namespace cadseg::brep {

void labelTriangles(const Mesh& mesh, const Topology& topo, const std::vector<TopoDS_Face>& region_face,
                    const std::vector<Primitive>& prim, double tol, std::vector<int32_t>* out) {
  out->assign(mesh.numFaces(), -1);
  std::vector<Handle(ShapeAnalysis_Surface)> sas(region_face.size());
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
        if (sas[l].IsNull()) sas[l] = new ShapeAnalysis_Surface(BRep_Tool::Surface(region_face[l]));
        const gp_Pnt2d uv = sas[l]->ValueOfUV(p, tol);
        BRepClass_FaceClassifier clf(region_face[l], uv, tol);
        if (clf.State() != TopAbs_IN && clf.State() != TopAbs_ON) continue;
      } catch (const Standard_Failure&) {
        continue;
      }
      best = d;
      (*out)[f] = l;
    }
  }
}

}  // namespace cadseg::brep
