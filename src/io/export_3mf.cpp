// Beyond the paper: 3MF package with one base material per region (cadseg/export.h; 3MF Core
// Specification 1.3, §4 mesh, §5 base materials; OPC parts as the spec's Annex requires).
#include <fmt/format.h>

#include "cadseg/export.h"
#include "cadseg/io.h"
#include "io/export_util.h"
#include "io/zip.h"

namespace cadseg {
namespace {

const char* kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\n"
    " <Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\n"
    " <Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>\n"
    "</Types>\n";

const char* kRels =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\n"
    " <Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>\n"
    "</Relationships>\n";

std::string modelXml(const Mesh& mesh, const Segmentation& seg) {
  const size_t n_regions = seg.regions.size();
  bool unassigned = false;
  for (const int32_t r : seg.region_of_face) unassigned |= r < 0;
  std::string s =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<model unit=\"millimeter\" xml:lang=\"en-US\" "
      "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
      " <metadata name=\"Application\">cadseg</metadata>\n"
      " <resources>\n  <basematerials id=\"1\">\n";
  for (size_t g = 0; g < n_regions + (unassigned ? 1 : 0); ++g) {
    const int32_t id = g < n_regions ? int32_t(g) : -1;
    const auto c = regionColor(id);
    s += fmt::format("   <base name=\"{}\" displaycolor=\"#{:02X}{:02X}{:02X}\"/>\n", regionName(seg, id), c[0], c[1],
                     c[2]);
  }
  s += "  </basematerials>\n  <object id=\"2\" type=\"model\" name=\"segmented\"";
  if (n_regions + (unassigned ? 1 : 0) > 0) s += " pid=\"1\" pindex=\"0\"";
  s += ">\n   <mesh>\n    <vertices>\n";
  for (const Vec3& p : mesh.positions) io::appendXyz(s, p, "     <vertex x=\"", "\" y=\"", "\" z=\"", "\"/>\n");
  s += "    </vertices>\n    <triangles>\n";
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const Tri& t = mesh.triangles[f];
    const int32_t r = seg.region_of_face[f];
    fmt::format_to(std::back_inserter(s), "     <triangle v1=\"{}\" v2=\"{}\" v3=\"{}\" pid=\"1\" p1=\"{}\"/>\n", t[0],
                   t[1], t[2], r >= 0 ? size_t(r) : n_regions);
  }
  s += "    </triangles>\n   </mesh>\n  </object>\n </resources>\n <build>\n  <item objectid=\"2\"/>\n </build>\n</model>\n";
  return s;
}

}  // namespace

std::string encode3mf(const Mesh& mesh, const Segmentation& seg) {
  io::checkSegmentation(mesh, seg);
  return io::zipStore({{"[Content_Types].xml", kContentTypes}, {"_rels/.rels", kRels},
                       {"3D/3dmodel.model", modelXml(mesh, seg)}});
}

}  // namespace cadseg
