// B-rep export, beyond the paper: a STEP file read back for checking (its
// solids, validity and volume; its faces' names, colours and surfaces).
#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "brep/internal.h"
#include "cadseg/error.h"

namespace cadseg {
namespace {

std::string surfaceKind(const TopoDS_Face& f) {
  switch (BRepAdaptor_Surface(f, Standard_False).GetType()) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BSplineSurface: return "bspline";
    default: return "other";
  }
}

StepFaceInfo faceInfo(const Handle(XCAFDoc_ShapeTool)& st, const Handle(XCAFDoc_ColorTool)& ct, const TDF_Label& root,
                      const TopoDS_Face& f) {
  StepFaceInfo fi;
  fi.surface = surfaceKind(f);
  TDF_Label fl;
  if (!st->FindSubShape(root, f, fl)) return fi;
  Handle(TDataStd_Name) name;
  if (fl.FindAttribute(TDataStd_Name::GetID(), name)) fi.name = TCollection_AsciiString(name->Get()).ToCString();
  Quantity_Color c;
  if (ct->GetColor(fl, XCAFDoc_ColorSurf, c) || ct->GetColor(fl, XCAFDoc_ColorGen, c)) {
    double rgb[3];
    c.Values(rgb[0], rgb[1], rgb[2], Quantity_TOC_sRGB);
    for (int i = 0; i < 3; ++i) fi.rgb[i] = uint8_t(std::lround(std::clamp(rgb[i], 0.0, 1.0) * 255));
    fi.has_color = true;
  }
  return fi;
}

}  // namespace

std::vector<StepFaceInfo> readStepFaces(const std::string& path) {
  brep::quietOcct();
  std::lock_guard<std::mutex> lock(brep::stepMutex());
  std::vector<StepFaceInfo> out;
  const Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  try {
    STEPCAFControl_Reader reader;
    reader.SetNameMode(Standard_True);
    reader.SetColorMode(Standard_True);
    Interface_Static::SetIVal("read.stepcaf.subshapes.name", 1);
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone || !reader.Transfer(doc)) {
      app->Close(doc);
      throw Error("brep: OCCT cannot read '" + path + "' as STEP; check the path and the file");
    }
    const Handle(XCAFDoc_ShapeTool) st = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    const Handle(XCAFDoc_ColorTool) ct = XCAFDoc_DocumentTool::ColorTool(doc->Main());
    TDF_LabelSequence roots;
    st->GetFreeShapes(roots);
    for (int i = 1; i <= roots.Length(); ++i)
      for (TopExp_Explorer ex(st->GetShape(roots(i)), TopAbs_FACE); ex.More(); ex.Next())
        out.push_back(faceInfo(st, ct, roots(i), TopoDS::Face(ex.Current())));
  } catch (const Standard_Failure& e) {
    app->Close(doc);
    throw Error("brep: OCCT failed reading '" + path + "': " + e.GetMessageString());
  }
  app->Close(doc);
  return out;
}

StepSolidInfo readStepSolids(const std::string& path) {
  brep::quietOcct();
  std::lock_guard<std::mutex> lock(brep::stepMutex());
  StepSolidInfo info;
  try {
    STEPControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw Error("brep: OCCT cannot read '" + path + "' as STEP; check the path and the file");
    reader.TransferRoots();
    const TopoDS_Shape s = reader.OneShape();
    for (TopExp_Explorer ex(s, TopAbs_SOLID); ex.More(); ex.Next()) info.solids++;
    for (TopExp_Explorer ex(s, TopAbs_FACE); ex.More(); ex.Next()) info.faces++;
    info.valid = !s.IsNull() && BRepCheck_Analyzer(s).IsValid();
    if (info.solids) {
      GProp_GProps props;
      BRepGProp::VolumeProperties(s, props);
      info.volume = props.Mass();
    }
  } catch (const Standard_Failure& e) {
    throw Error("brep: OCCT failed reading '" + path + "': " + e.GetMessageString());
  }
  return info;
}

}  // namespace cadseg
