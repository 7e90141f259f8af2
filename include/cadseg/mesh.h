// The triangle mesh: a thin struct of arrays.
//
// positions: one Vec3 per vertex, in the input's units.
// triangles: three uint32_t vertex ids per face, counter-clockwise seen from
//            outside for a well-oriented CAD export. Face order is the input
//            file's order, always; every per-face array in cadseg is indexed
//            by this face id.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "cadseg/vec.h"

namespace cadseg {

using Tri = std::array<uint32_t, 3>;

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;

  size_t numFaces() const { return triangles.size(); }
  size_t numVertices() const { return positions.size(); }
  const Vec3& corner(size_t f, int c) const { return positions[triangles[f][c]]; }
};

struct Bounds {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  bool empty = true;
  Vec3 extent() const { return max - min; }
  double longestEdge() const;   // longest side of the axis-aligned box
  double diagonal() const;
};

Bounds bounds(const Mesh& mesh);
// The box of the corners of the given faces (ids < numFaces(); empty for none).
Bounds bounds(const Mesh& mesh, std::span<const uint32_t> faces);

// Maps input coordinates to the scaled frame of paper §3 (bounding box's
// longest edge = 1, min corner at the origin): x_s = (x - origin) * scale.
struct Normalization {
  Vec3 origin{0, 0, 0};
  double scale = 1.0;
  Vec3 toScaled(const Vec3& p) const { return (p - origin) * scale; }
  Vec3 toInput(const Vec3& p) const { return p / scale + origin; }
  double lengthToInput(double l) const { return l / scale; }
};

// A copy of mesh in the scaled frame (same topology and face order). A mesh
// whose box is a single point keeps scale 1.
Mesh normalized(const Mesh& mesh, Normalization* norm = nullptr);

// Per-face geometry. Normals are unit length, or zero for a zero-area face.
Vec3 faceNormal(const Mesh& mesh, size_t f);
double faceArea(const Mesh& mesh, size_t f);
Vec3 faceCentroid(const Mesh& mesh, size_t f);
std::vector<Vec3> faceNormals(const Mesh& mesh);
std::vector<double> faceAreas(const Mesh& mesh);
std::vector<Vec3> faceCentroids(const Mesh& mesh);
double totalArea(const Mesh& mesh);

}  // namespace cadseg
