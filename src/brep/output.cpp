// B-rep export, beyond the paper: the STEP file (AP214 through OCCT's XCAF
// writer: each face named by its region and coloured by its type; a fixed
// header so the same input gives the same bytes) and the report JSON.
#include <APIHeaderSection_MakeHeader.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <mutex>

#include "brep/internal.h"
#include "cadseg/error.h"
#include "io/primitive_json.h"

namespace cadseg {
namespace brep {
void quietOcct() {
  // OCCT's default messenger prints transfer statistics on stdout.
  static std::once_flag once;
  std::call_once(once, [] { Message::DefaultMessenger()->ChangePrinters().Clear(); });
}
std::mutex& stepMutex() {
  static std::mutex m;
  return m;
}
}  // namespace brep

std::array<uint8_t, 3> brepFaceColor(SurfaceType type, bool faceted) {
  if (faceted) return {128, 128, 128};
  switch (type) {  // the type colours of `cadseg view` (web/colours.js)
    case SurfaceType::Plane: return {140, 158, 191};
    case SurfaceType::Cylinder: return {64, 191, 89};
    case SurfaceType::Cone: return {191, 89, 217};
    case SurfaceType::Sphere: return {242, 140, 51};
    case SurfaceType::Torus: return {242, 217, 64};
    case SurfaceType::Freeform: break;
  }
  return {230, 77, 77};
}

std::string brepFaceName(int32_t region, SurfaceType type, bool faceted) {
  if (region < 0) return "unassigned";
  return "region_" + std::to_string(region) + "_" + toString(type) + (faceted ? "_faceted" : "");
}

namespace {

// An XCAF document of the shape, each face a named, coloured sub-shape.
Handle(TDocStd_Document) namedDocument(const BrepResult& r, const std::string& name) {
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  const Handle(XCAFDoc_ShapeTool) st = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  const Handle(XCAFDoc_ColorTool) ct = XCAFDoc_DocumentTool::ColorTool(doc->Main());
  const TopoDS_Shape& shape = r.shape->shape;
  const TDF_Label root = st->AddShape(shape, Standard_False);
  TDataStd_Name::Set(root, name.c_str());
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    if (!r.shape->label_of_face.IsBound(ex.Current())) continue;  // remade by shape healing: unnamed
    const int idx = r.shape->label_of_face.Find(ex.Current());
    if (idx < 0 || size_t(idx) >= r.regions.size()) continue;
    const BrepFaceReport& fr = r.regions[size_t(idx)];
    TDF_Label fl;
    if (!st->AddSubShape(root, ex.Current(), fl)) continue;  // already named (a face seen twice)
    TDataStd_Name::Set(fl, brepFaceName(fr.region, fr.type, fr.faceted).c_str());
    const std::array<uint8_t, 3> c = brepFaceColor(fr.type, fr.faceted || fr.region < 0);
    ct->SetColor(fl, Quantity_Color(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, Quantity_TOC_sRGB), XCAFDoc_ColorSurf);
  }
  return doc;
}

}  // namespace

void writeBrepStep(const BrepResult& r, const std::string& path) {
  if (!r.shape) throw Error("brep: no shape to write; build it with buildBrep first");
  namespace fs = std::filesystem;
  const std::string tmp = path + ".partial";
  // OCCT's STEP settings (Interface_Static) are process-wide.
  brep::quietOcct();
  std::lock_guard<std::mutex> lock(brep::stepMutex());
  bool ok = false;
  Handle(TDocStd_Document) doc;
  try {
    doc = namedDocument(r, fs::path(path).stem().string());
    STEPCAFControl_Writer w;
    w.SetNameMode(Standard_True);
    w.SetColorMode(Standard_True);
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    Interface_Static::SetCVal("write.step.unit", "MM");
    Interface_Static::SetIVal("write.stepcaf.subshapes.name", 1);  // the face names
    if (w.Transfer(doc, STEPControl_AsIs)) {
      APIHeaderSection_MakeHeader header(w.ChangeWriter().Model());
      header.SetName(new TCollection_HAsciiString(fs::path(path).filename().string().c_str()));
      header.SetTimeStamp(new TCollection_HAsciiString("1970-01-01T00:00:00"));
      header.SetOriginatingSystem(new TCollection_HAsciiString("cadseg brep"));
      ok = w.Write(tmp.c_str()) == IFSelect_RetDone;
    }
  } catch (const Standard_Failure& e) {
    if (!doc.IsNull()) XCAFApp_Application::GetApplication()->Close(doc);
    std::remove(tmp.c_str());
    throw Error(std::string("brep: OCCT's STEP writer failed: ") + e.GetMessageString());
  }
  XCAFApp_Application::GetApplication()->Close(doc);
  std::error_code ec;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    std::remove(tmp.c_str());
    throw Error("brep: could not write '" + path + "'; check that its folder exists and is writable");
  }
}

std::string encodeBrepJson(const BrepResult& r) {
  nlohmann::ordered_json j;
  j["valid"] = r.valid;
  j["closed"] = r.closed;
  j["solids"] = r.solids;
  j["shells"] = r.shells;
  j["faces"] = r.faces;
  std::map<std::string, uint32_t> by_type;
  for (const BrepFaceReport& f : r.regions)
    if (!f.faceted) by_type[f.bspline ? "bspline" : toString(f.type)] += f.brep_faces;
  nlohmann::ordered_json types(by_type);
  types["faceted"] = r.faceted_faces;
  j["faces_by_type"] = types;
  j["faceted_regions"] = r.faceted_regions;
  j["edges"] = {{"line", r.edges_line}, {"circle", r.edges_circle}, {"bspline", r.edges_bspline},
                {"polyline_segments", r.edges_polyline}};
  j["brep_volume"] = r.brep_volume;
  j["mesh_volume"] = r.mesh_volume;
  j["volume_rel_error"] = r.mesh_volume != 0 && r.solids ? (r.brep_volume - r.mesh_volume) / r.mesh_volume : 0.0;
  j["mesh_to_brep"] = {{"max", r.mesh_to_brep_max}, {"mean", r.mesh_to_brep_mean}};
  j["vertex_shift_max"] = r.vertex_shift_max;
  j["curve_tolerance"] = r.curve_tolerance;
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  double area = 0, on_surfaces = 0;
  for (const BrepFaceReport& f : r.regions) {
    // A B-spline face says so as its type; its region's type beside it.
    nlohmann::ordered_json e{{"region", f.region}, {"type", f.bspline ? "bspline" : toString(f.type)}};
    if (f.bspline) e["region_type"] = toString(f.type);
    e["faceted"] = f.faceted;
    e["brep_faces"] = f.brep_faces;
    e["params"] = f.bspline ? nlohmann::ordered_json{{"degree", 3}, {"poles_u", f.poles_u}, {"poles_v", f.poles_v}}
                            : primitiveJson(f.surface.type, f.surface);
    e["max_deviation"] = f.max_deviation;
    e["area"] = f.area;
    regions.push_back(std::move(e));
    area += f.area;
    if (!f.faceted && f.region >= 0) on_surfaces += f.area;
  }
  j["area_on_surfaces"] = area > 0 ? on_surfaces / area : 0.0;
  j["regions"] = std::move(regions);
  if (r.snap) {
    nlohmann::ordered_json snaps = nlohmann::ordered_json::array();
    for (const BrepSnap& s : r.snaps) {
      nlohmann::ordered_json e{{"region", s.region}, {"parameter", s.parameter}, {"before", s.before},
                               {"after", s.after}, {"tolerance", s.tolerance}};
      if (s.axis_of >= 0) e["axis_of"] = s.axis_of;
      snaps.push_back(std::move(e));
    }
    j["snaps"] = std::move(snaps);
  }
  j["warnings"] = r.warnings;
  return j.dump(2) + "\n";
}

}  // namespace cadseg
