// Beyond the paper: Wavefront OBJ reader on tinyobjloader; polygons are fan-triangulated here
// so that every triangle keeps its input face index.
#include <sstream>
#include <tiny_obj_loader.h>

#include "readers.h"

namespace cadseg::io {

ReadResult readObj(std::string_view d, const std::string& name, const ReadOptions& opt) {
  if (d.empty()) throw Error(name + ": empty file; expected an OBJ mesh");
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in{std::string(d)};
  std::istringstream empty_mtl;  // materials are not needed; never open other files
  tinyobj::MaterialStreamReader mtl(empty_mtl);
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl,
                                   /*triangulate=*/false, /*default_vcols_fallback=*/false);
  if (!ok) throw Error(name + ": not a readable OBJ file: " + err);
  ReadResult r;
  r.format = MeshFormat::Obj;
  if (attrib.vertices.size() % 3) throw Error(name + ": malformed vertex list");
  const size_t nv = attrib.vertices.size() / 3;
  r.mesh.positions.resize(nv);
  for (size_t i = 0; i < nv; ++i) {
    r.mesh.positions[i] = {attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]};
    checkFinite(r.mesh.positions[i], name + ": vertex " + std::to_string(i + 1));
  }
  uint64_t ntri = 0;
  for (const auto& s : shapes)
    for (unsigned char fv : s.mesh.num_face_vertices) ntri += fv >= 3 ? fv - 2 : 0;
  checkTriangleLimit(ntri, name, opt);
  r.mesh.triangles.reserve(ntri);
  uint32_t face = 0;
  std::vector<uint32_t> ids;
  for (const auto& s : shapes) {
    size_t k = 0;
    for (unsigned char fv : s.mesh.num_face_vertices) {
      ids.clear();
      for (unsigned j = 0; j < fv; ++j) {
        const int vi = s.mesh.indices[k + j].vertex_index;
        if (vi < 0 || size_t(vi) >= nv)
          throw Error(name + ": face " + std::to_string(face + 1) + " uses vertex index " + std::to_string(vi + 1) +
                      " but the file has " + std::to_string(nv) + " vertices; repair the file");
        ids.push_back(static_cast<uint32_t>(vi));
      }
      k += fv;
      if (fv >= 3) appendFan(ids.data(), ids.size(), face, r);
      else r.warnings.push_back(name + ": face " + std::to_string(face + 1) + " has fewer than 3 vertices; skipped");
      ++face;
    }
  }
  if (!warn.empty() && warn.find("material") == std::string::npos) r.warnings.push_back(name + ": " + warn);
  return r;
}

}  // namespace cadseg::io
