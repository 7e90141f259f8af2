// B-rep export, beyond the paper: a STEP file read back for checking (its
// solids, validity and volume).
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>

#include <mutex>

#include "brep/internal.h"
#include "cadseg/error.h"

namespace cadseg {

StepSolidInfo readStepSolids(const std::string& path) {
  brep::quietOcct();
  static std::mutex mutex;  // OCCT's STEP session settings are process-wide
  std::lock_guard<std::mutex> lock(mutex);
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
