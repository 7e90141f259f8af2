// Aligning a mesh export with its STEP part (src/step/transfer.cpp):
// exporters change units, move parts into the positive octant and swap the
// up axis. Internal to src/step.
#pragma once
#include <TopoDS_Shape.hxx>
#include <gp_Trsf.hxx>

#include <array>
#include <string>

#include "cadseg/mesh.h"

namespace cadseg::step_detail {

struct Box {
  Vec3 lo{}, hi{};
  Vec3 centre() const { return (lo + hi) * 0.5; }
  double diag() const { return norm(hi - lo); }
};
Box shapeBox(const TopoDS_Shape& s);  // OCCT's optimal box; throws on an empty shape
Box meshBox(const Mesh& m);           // of the triangles' corners

// mesh = scale * R * step + translate, R a rotation that permutes the axes
// (row-major, entries -1, 0, 1).
struct Alignment {
  double scale = 1;
  std::string units;  // in words: "same units", "STEP in inches, mesh in mm", ...
  std::array<int, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 translate{};
  gp_Trsf trsf() const;
};

// The unit scale (1, 10, 25.4, 304.8, 1000 or an inverse, within 1% of the
// diagonals' ratio), the axis rotation whose box matches and whose corners
// lie nearest the part (on a coarse OCCT mesh), and the boxes' translation.
// Throws cadseg::Error naming `names` when no scale or rotation matches.
Alignment alignByBox(const Mesh& mesh, const TopoDS_Shape& shape, const std::string& names);

// The translation to add so that the mesh's corners lie on the (aligned)
// shape's surfaces.
Vec3 refineTranslation(const Mesh& mesh, const TopoDS_Shape& shape, double diag);

}  // namespace cadseg::step_detail
