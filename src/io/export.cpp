// Beyond the paper: the `--format` list, region names and the segmented PLY
// (cadseg/export.h); the other formats are in export_stl/msh/3mf.cpp.
#include "cadseg/export.h"

#include <algorithm>
#include <cctype>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/report.h"
#include "io/export_util.h"

namespace cadseg {
namespace {

constexpr ExportFormat kAll[] = {ExportFormat::Pred, ExportFormat::Json, ExportFormat::Ply,
                                 ExportFormat::Stl,  ExportFormat::Msh,  ExportFormat::ThreeMf};

}  // namespace

const char* toString(ExportFormat f) {
  switch (f) {
    case ExportFormat::Pred: return "pred";
    case ExportFormat::Json: return "json";
    case ExportFormat::Ply: return "ply";
    case ExportFormat::Stl: return "stl";
    case ExportFormat::Msh: return "msh";
    case ExportFormat::ThreeMf: return "3mf";
  }
  return "?";
}

const char* exportSuffix(ExportFormat f) {
  switch (f) {
    case ExportFormat::Pred: return ".pred.txt";
    case ExportFormat::Json: return ".json";
    case ExportFormat::Ply: return ".ply";
    case ExportFormat::Stl: return ".regions.stl";
    case ExportFormat::Msh: return ".msh";
    case ExportFormat::ThreeMf: return ".3mf";
  }
  return "";
}

std::vector<ExportFormat> parseExportFormats(const std::vector<std::string>& items) {
  std::vector<ExportFormat> out;
  for (const std::string& item : items) {
    size_t start = 0;
    while (start <= item.size()) {
      size_t end = item.find(',', start);
      if (end == std::string::npos) end = item.size();
      std::string word = item.substr(start, end - start);
      std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      start = end + 1;
      if (word.empty()) continue;
      const ExportFormat* f = std::find_if(std::begin(kAll), std::end(kAll),
                                           [&](ExportFormat k) { return word == toString(k); });
      if (f == std::end(kAll))
        throw Error("unknown output format '" + word + "'; known: pred, json, ply, stl, msh, 3mf");
      if (std::find(out.begin(), out.end(), *f) == out.end()) out.push_back(*f);
    }
  }
  return out;
}

uint8_t surfaceTypeCode(SurfaceType t) { return static_cast<uint8_t>(t); }

std::string regionName(const Segmentation& seg, int32_t id) {
  if (id < 0 || size_t(id) >= seg.regions.size()) return "unassigned";
  return "region_" + std::to_string(id) + "_" + toString(seg.regions[size_t(id)].type);
}

namespace io {

void checkSegmentation(const Mesh& mesh, const Segmentation& seg) {
  if (seg.region_of_face.size() != mesh.numFaces())
    throw Error("export: the segmentation has " + std::to_string(seg.region_of_face.size()) +
                " faces but the mesh " + std::to_string(mesh.numFaces()) + "; export the mesh that was segmented");
  for (const int32_t r : seg.region_of_face)
    if (r >= 0 && size_t(r) >= seg.regions.size())
      throw Error("export: face region id " + std::to_string(r) + " has no region; the segmentation is corrupt");
}

std::vector<std::vector<uint32_t>> facesByGroup(const Segmentation& seg) {
  std::vector<std::vector<uint32_t>> g(seg.regions.size() + 1);
  for (size_t f = 0; f < seg.region_of_face.size(); ++f) {
    const int32_t r = seg.region_of_face[f];
    g[r >= 0 ? size_t(r) : seg.regions.size()].push_back(uint32_t(f));
  }
  return g;
}

}  // namespace io

std::string encodeSegmentPly(const Mesh& mesh, const Segmentation& seg) {
  io::checkSegmentation(mesh, seg);
  std::vector<uint8_t> type(seg.region_of_face.size());
  for (size_t f = 0; f < type.size(); ++f) {
    const int32_t r = seg.region_of_face[f];
    type[f] = surfaceTypeCode(r >= 0 ? seg.regions[size_t(r)].type : SurfaceType::Freeform);
  }
  return encodePly(mesh, regionFaceColors(seg), seg.region_of_face, type,
                   {"face region: region id (-1: in no region); face type: 0 plane, 1 cylinder, 2 cone, 3 sphere, "
                    "4 torus, 5 freeform"});
}

std::string encodeExport(ExportFormat f, const Mesh& mesh, const Segmentation& seg) {
  switch (f) {
    case ExportFormat::Ply: return encodeSegmentPly(mesh, seg);
    case ExportFormat::Stl: return encodeRegionsStl(mesh, seg);
    case ExportFormat::Msh: return encodeMsh(mesh, seg);
    case ExportFormat::ThreeMf: return encode3mf(mesh, seg);
    case ExportFormat::Pred:
    case ExportFormat::Json: break;
  }
  throw Error(std::string("encodeExport: '") + toString(f) + "' is written from cadseg/report.h, not here");
}

}  // namespace cadseg
