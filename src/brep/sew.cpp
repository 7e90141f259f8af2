// B-rep export, beyond the paper: sewing only where it is needed. The faces
// share their edges by construction; free edges come from ShapeFix_Face
// replacing an edge (a seam split) and from the mesh's own border. Only the
// faces with a free edge are sewn, with their neighbours as context, and the
// sewing's replacements are applied to the rest, so the cost follows those
// faces and not the faceted regions' one face per triangle.
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepTools_ReShape.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>

#include "brep/internal.h"

namespace cadseg::brep {

EdgeFaces edgeFaces(const TopoDS_Shape& s) {
  EdgeFaces m;
  TopExp::MapShapesAndAncestors(s, TopAbs_EDGE, TopAbs_FACE, m);
  return m;
}

std::vector<TopoDS_Face> facesWithFreeEdges(const EdgeFaces& m) {
  TopTools_MapOfShape seen;
  std::vector<TopoDS_Face> out;
  for (int i = 1; i <= m.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(m.FindKey(i));
    if (m(i).Extent() >= 2 || BRep_Tool::Degenerated(e)) continue;
    const TopoDS_Face& f = TopoDS::Face(m(i).First());
    if (!BRep_Tool::IsClosed(e, f) && seen.Add(f)) out.push_back(f);
  }
  return out;
}

std::vector<TopoDS_Shell> connectedShells(const std::vector<TopoDS_Shape>& shapes) {
  std::vector<size_t> parent(shapes.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  TopTools_DataMapOfShapeInteger owner;  // edge -> the first shape using it
  for (size_t i = 0; i < shapes.size(); ++i)
    for (TopExp_Explorer ex(shapes[i], TopAbs_EDGE); ex.More(); ex.Next()) {
      const int* o = owner.Seek(ex.Current());
      if (!o) owner.Bind(ex.Current(), int(i));
      else parent[root(i)] = root(size_t(*o));
    }
  BRep_Builder b;
  std::vector<TopoDS_Shell> shells;
  std::vector<int> shell_of(shapes.size(), -1);
  for (size_t i = 0; i < shapes.size(); ++i) {
    const size_t r = root(i);
    if (shell_of[r] < 0) {
      shell_of[r] = int(shells.size());
      shells.emplace_back();
      b.MakeShell(shells.back());
    }
    for (TopExp_Explorer ex(shapes[i], TopAbs_FACE); ex.More(); ex.Next()) b.Add(shells[shell_of[r]], ex.Current());
  }
  for (TopoDS_Shell& s : shells) s.Closed(BRep_Tool::IsClosed(s));
  return shells;
}

TopoDS_Shape sewFree(const std::vector<TopoDS_Face>& faces, const EdgeFaces& m, double sew_tol,
                     std::vector<TopoDS_Shape>* images, TopTools_MapOfShape* still) {
  TopTools_MapOfShape to_sew, near;
  for (const TopoDS_Face& f : facesWithFreeEdges(m)) to_sew.Add(f);
  BRep_Builder b;
  TopoDS_Compound context_shape;
  b.MakeCompound(context_shape);
  std::vector<TopoDS_Face> sewn;
  for (const TopoDS_Face& f : faces) {
    if (!to_sew.Contains(f)) continue;
    sewn.push_back(f);
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next())
      for (const TopoDS_Shape& g : m.FindFromKey(ex.Current()))
        if (near.Add(g)) b.Add(context_shape, g);
  }
  BRepBuilderAPI_Sewing sew(sew_tol);
  sew.Load(context_shape);  // (Load clears what was added before it)
  for (const TopoDS_Face& f : sewn) sew.Add(f);
  sew.Perform();
  const Handle(BRepTools_ReShape)& context = sew.GetContext();
  for (size_t i = 0; i < faces.size(); ++i) {
    if (to_sew.Contains(faces[i])) {
      if (sew.IsModified(faces[i])) (*images)[i] = sew.Modified(faces[i]);
    } else {
      (*images)[i] = context->Apply(faces[i]);
    }
  }
  const std::vector<TopoDS_Shell> shells = connectedShells(*images);
  TopoDS_Compound all;
  b.MakeCompound(all);
  for (const TopoDS_Shell& s : shells) b.Add(all, s);
  for (const TopoDS_Face& g : facesWithFreeEdges(edgeFaces(all))) still->Add(g);
  if (shells.size() == 1) return shells[0];
  return all;
}

}  // namespace cadseg::brep
