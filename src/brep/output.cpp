// B-rep export, beyond the paper: the STEP file (AP214, OCCT's writer, a
// fixed header so the same input gives the same bytes) and the report JSON.
#include <APIHeaderSection_MakeHeader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_HAsciiString.hxx>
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
}  // namespace brep

void writeBrepStep(const BrepResult& r, const std::string& path) {
  if (!r.shape) throw Error("brep: no shape to write; build it with buildBrep first");
  namespace fs = std::filesystem;
  const std::string tmp = path + ".partial";
  // OCCT's STEP settings (Interface_Static) are process-wide.
  brep::quietOcct();
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  bool ok = false;
  try {
    STEPControl_Writer w;
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    Interface_Static::SetCVal("write.step.unit", "MM");
    if (w.Transfer(r.shape->shape, STEPControl_AsIs) == IFSelect_RetDone) {
      APIHeaderSection_MakeHeader header(w.Model());
      header.SetName(new TCollection_HAsciiString(fs::path(path).filename().string().c_str()));
      header.SetTimeStamp(new TCollection_HAsciiString("1970-01-01T00:00:00"));
      header.SetOriginatingSystem(new TCollection_HAsciiString("cadseg brep"));
      ok = w.Write(tmp.c_str()) == IFSelect_RetDone;
    }
  } catch (const Standard_Failure& e) {
    std::remove(tmp.c_str());
    throw Error(std::string("brep: OCCT's STEP writer failed: ") + e.GetMessageString());
  }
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
    if (!f.faceted) by_type[toString(f.type)] += f.brep_faces;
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
  for (const BrepFaceReport& f : r.regions)
    regions.push_back({{"region", f.region},
                       {"type", toString(f.type)},
                       {"faceted", f.faceted},
                       {"brep_faces", f.brep_faces},
                       {"params", primitiveJson(f.surface.type, f.surface)},
                       {"max_deviation", f.max_deviation}});
  j["regions"] = std::move(regions);
  j["warnings"] = r.warnings;
  return j.dump(2) + "\n";
}

}  // namespace cadseg
