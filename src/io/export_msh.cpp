// Beyond the paper: Gmsh MSH 4.1 ASCII with one physical surface per region (cadseg/export.h;
// format: gmsh.info/doc/texinfo "MSH file format", version 4.1).
#include <algorithm>

#include "cadseg/export.h"
#include "io/export_util.h"

namespace cadseg {
namespace {

// Bounding box of the group's corners as "minX minY minZ maxX maxY maxZ".
void appendBox(std::string& s, const Mesh& mesh, const std::vector<uint32_t>& faces) {
  Vec3 lo = mesh.corner(faces[0], 0), hi = lo;
  for (const uint32_t f : faces)
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = mesh.corner(f, c);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  for (const double v : {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z}) {
    io::appendNumber(s, v);
    s += ' ';
  }
}

}  // namespace

std::string encodeMsh(const Mesh& mesh, const Segmentation& seg) {
  io::checkSegmentation(mesh, seg);
  const auto groups = io::facesByGroup(seg);
  // Surface (and physical) tag of group g: g + 1; empty groups are left out.
  std::vector<size_t> used;
  for (size_t g = 0; g < groups.size(); ++g)
    if (!groups[g].empty()) used.push_back(g);
  auto name = [&](size_t g) { return regionName(seg, g < seg.regions.size() ? int32_t(g) : -1); };
  std::string s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n" + std::to_string(used.size()) + "\n";
  for (const size_t g : used) s += "2 " + std::to_string(g + 1) + " \"" + name(g) + "\"\n";
  s += "$EndPhysicalNames\n$Entities\n0 0 " + std::to_string(used.size()) + " 0\n";
  for (const size_t g : used) {
    s += std::to_string(g + 1) + ' ';
    appendBox(s, mesh, groups[g]);
    s += "1 " + std::to_string(g + 1) + " 0\n";
  }
  s += "$EndEntities\n";
  const size_t nv = mesh.numVertices(), nf = mesh.numFaces();
  // All nodes in one block, classified on the first surface.
  s += "$Nodes\n";
  if (used.empty() || nv == 0) {
    s += "0 0 0 0\n";
  } else {
    s += "1 " + std::to_string(nv) + " 1 " + std::to_string(nv) + "\n";
    s += "2 " + std::to_string(used[0] + 1) + " 0 " + std::to_string(nv) + "\n";
    for (size_t v = 0; v < nv; ++v) s += std::to_string(v + 1) + "\n";
    for (const Vec3& p : mesh.positions) io::appendXyz(s, p, "", " ", " ", "\n");
  }
  s += "$EndNodes\n$Elements\n";
  s += std::to_string(used.size()) + ' ' + std::to_string(nf) + (nf ? " 1 " : " 0 ") + std::to_string(nf) + "\n";
  for (const size_t g : used) {
    s += "2 " + std::to_string(g + 1) + " 2 " + std::to_string(groups[g].size()) + "\n";
    for (const uint32_t f : groups[g]) {
      const Tri& t = mesh.triangles[f];
      s += std::to_string(f + 1) + ' ' + std::to_string(t[0] + 1) + ' ' + std::to_string(t[1] + 1) + ' ' +
           std::to_string(t[2] + 1) + '\n';
    }
  }
  s += "$EndElements\n";
  return s;
}

}  // namespace cadseg
