// Mesh basics: bounding box, the scaled frame of paper §3, per-face geometry.
#include "cadseg/mesh.h"

#include <algorithm>

namespace cadseg {

double Bounds::longestEdge() const {
  if (empty) return 0.0;
  const Vec3 e = extent();
  return std::max({e.x, e.y, e.z});
}

double Bounds::diagonal() const { return empty ? 0.0 : norm(extent()); }

Bounds bounds(const Mesh& mesh, std::span<const uint32_t> faces) {
  Bounds b;
  for (uint32_t f : faces)
    for (uint32_t v : mesh.triangles[f]) {
      const Vec3& p = mesh.positions[v];
      if (b.empty) {
        b.min = b.max = p;
        b.empty = false;
      }
      b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
      b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
    }
  return b;
}

Bounds bounds(const Mesh& mesh) {
  Bounds b;
  // Only vertices that some triangle uses count: unused vertices of an OBJ
  // or PLY file must not change the scaled frame.
  std::vector<uint8_t> used(mesh.positions.size(), 0);
  for (const Tri& t : mesh.triangles)
    for (uint32_t v : t) used[v] = 1;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!used[i]) continue;
    const Vec3& p = mesh.positions[i];
    if (b.empty) {
      b.min = b.max = p;
      b.empty = false;
      continue;
    }
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
  }
  return b;
}

Mesh normalized(const Mesh& mesh, Normalization* out) {
  const Bounds b = bounds(mesh);
  Normalization n;
  if (!b.empty) {
    n.origin = b.min;
    const double l = b.longestEdge();
    n.scale = l > 0 ? 1.0 / l : 1.0;
  }
  Mesh s;
  s.triangles = mesh.triangles;
  s.positions.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) s.positions[i] = n.toScaled(mesh.positions[i]);
  if (out) *out = n;
  return s;
}

static Vec3 areaVector(const Mesh& m, size_t f) {
  const Vec3& a = m.corner(f, 0);
  return cross(m.corner(f, 1) - a, m.corner(f, 2) - a);
}

Vec3 faceNormal(const Mesh& mesh, size_t f) { return normalized(areaVector(mesh, f)); }
double faceArea(const Mesh& mesh, size_t f) { return 0.5 * norm(areaVector(mesh, f)); }
Vec3 faceCentroid(const Mesh& mesh, size_t f) {
  return (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
}

std::vector<Vec3> faceNormals(const Mesh& mesh) {
  std::vector<Vec3> n(mesh.numFaces());
  for (size_t f = 0; f < n.size(); ++f) n[f] = faceNormal(mesh, f);
  return n;
}
std::vector<double> faceAreas(const Mesh& mesh) {
  std::vector<double> a(mesh.numFaces());
  for (size_t f = 0; f < a.size(); ++f) a[f] = faceArea(mesh, f);
  return a;
}
std::vector<Vec3> faceCentroids(const Mesh& mesh) {
  std::vector<Vec3> c(mesh.numFaces());
  for (size_t f = 0; f < c.size(); ++f) c[f] = faceCentroid(mesh, f);
  return c;
}
double totalArea(const Mesh& mesh) {
  double s = 0;
  for (size_t f = 0; f < mesh.numFaces(); ++f) s += faceArea(mesh, f);
  return s;
}

}  // namespace cadseg
