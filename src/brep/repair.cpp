// B-rep export, beyond the paper: the regions whose faces fail OCCT's
// checker in the assembled B-rep. Each face checked when it was built, but
// the neighbours built after it heal the edges they share (SameParameter,
// SameRange, pcurves) and sewing remakes some faces, so the whole shape can
// still fail; constructBsplines facets those regions and goes on.
#include <BRepCheck_ListOfStatus.hxx>
#include <BRepCheck_Result.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <unordered_map>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

bool clean(const BRepCheck_ListOfStatus& l) {
  for (BRepCheck_ListIteratorOfListOfStatus it(l); it.More(); it.Next())
    if (it.Value() != BRepCheck_NoError) return false;
  return true;
}

}  // namespace

// Labels (not faceted) of the faces of shape with an error of their own, or
// on one of their wires or edges in their context. A face that sewing or
// the solid's healing made again is known by its surface.
std::vector<uint32_t> labelsOfInvalidFaces(const TopoDS_Shape& shape, const BRepCheck_Analyzer& check,
                                           const TopTools_DataMapOfShapeInteger& label_of_face, const Round& round,
                                           const std::vector<uint8_t>& faceted) {
  std::unordered_map<const Geom_Surface*, int> label_of_surface;
  TopLoc_Location loc;
  for (size_t l = 0; l < round.region_face.size(); ++l)
    if (!faceted[l] && !round.region_face[l].IsNull())
      label_of_surface.emplace(BRep_Tool::Surface(round.region_face[l], loc).get(), int(l));
  std::vector<uint32_t> out;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  for (int i = 1; i <= faces.Extent(); ++i) {
    const TopoDS_Face& f = TopoDS::Face(faces(i));
    int l = -1;
    if (label_of_face.IsBound(f)) {
      l = label_of_face.Find(f);
    } else {
      const auto it = label_of_surface.find(BRep_Tool::Surface(f, loc).get());
      if (it != label_of_surface.end()) l = it->second;
    }
    if (l < 0 || faceted[size_t(l)]) continue;
    const Handle(BRepCheck_Result)& own = check.Result(f);
    bool bad = !own.IsNull() && !clean(own->Status());
    for (TopAbs_ShapeEnum kind : {TopAbs_WIRE, TopAbs_EDGE})
      for (TopExp_Explorer ex(f, kind); ex.More() && !bad; ex.Next()) {
        const Handle(BRepCheck_Result)& r = check.Result(ex.Current());
        if (r.IsNull()) continue;
        for (r->InitContextIterator(); r->MoreShapeInContext() && !bad; r->NextShapeInContext())
          if (r->ContextualShape().IsSame(f)) bad = !clean(r->StatusOnShape());
      }
    if (bad) out.push_back(uint32_t(l));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace cadseg::brep
