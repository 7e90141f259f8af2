// Beyond the paper: multi-solid ASCII STL, one `solid` per region (cadseg/export.h).
#include "cadseg/export.h"
#include "io/export_util.h"

namespace cadseg {

std::string encodeRegionsStl(const Mesh& mesh, const Segmentation& seg) {
  io::checkSegmentation(mesh, seg);
  const auto groups = io::facesByGroup(seg);
  std::string s;
  s.reserve(mesh.numFaces() * 200);
  auto vec = [&](const Vec3& v) { io::appendXyz(s, v, "", " ", " ", "\n"); };
  for (size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].empty() && g == seg.regions.size()) continue;  // no unassigned faces
    const std::string name = regionName(seg, g < seg.regions.size() ? int32_t(g) : -1);
    s += "solid " + name + "\n";
    for (const uint32_t f : groups[g]) {
      s += "  facet normal ";
      vec(faceNormal(mesh, f));
      s += "    outer loop\n";
      for (int c = 0; c < 3; ++c) {
        s += "      vertex ";
        vec(mesh.corner(f, c));
      }
      s += "    endloop\n  endfacet\n";
    }
    s += "endsolid " + name + "\n";
  }
  return s;
}

}  // namespace cadseg
