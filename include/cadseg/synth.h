// Analytic test fixtures: CAD-like triangle meshes with exact per-triangle
// ground truth (issue 2 item 6; the §4 and §5 acceptance fixtures).
//
// Every fixture is welded (a shared vertex is one vertex), conforming
// (adjacent B-rep faces share their boundary vertices exactly), closed and
// outward-oriented (signed volume > 0) unless its comment says otherwise,
// in mm-like units. Triangulated the way CAD exporters (OCCT, SolidWorks)
// do: planar faces with boundary vertices only (fans of long slender
// triangles), cylinders and cones as strips of long triangles between two
// boundary circles, blends (fillets, spherical corners, tori, spheres) as
// small fairly regular triangles.
//
// Triangles are written B-rep face by B-rep face. Ground truth follows
// ../shared/data/README.md: one segment per analytic surface (the two half
// faces of one hole are one segment), segment ids 0-based numbered by first
// triangle, brep_face ids 0-based in face order.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"

namespace cadseg {

struct Fixture {
  Mesh mesh;
  std::vector<int32_t> segment;        // per triangle: ground-truth segment id
  std::vector<SurfaceType> type;       // per triangle: the segment's type
  std::vector<uint32_t> brep_face;     // per triangle: B-rep face id
  std::vector<Primitive> segment_prim; // per segment: its exact analytic surface
  std::vector<double> segment_area;    // per segment: exact analytic area (mm^2)
  std::string name;

  size_t numSegments() const { return segment_prim.size(); }
};

// Number of facets around a circle of radius r so that the chord deviation
// (sagitta) is at most tol: n = ceil(pi / acos(1 - tol/r)), at least min_n.
int facetsForChordTolerance(double r, double tol, int min_n = 8);

// --- Basic solids ----------------------------------------------------------

// Axis-aligned box [0,sx]x[0,sy]x[0,sz]: 12 triangles, 6 plane segments.
Fixture box(double sx = 40, double sy = 30, double sz = 20);

// Right prism over a regular n-gon (circumradius r, height h, axis z):
// n side planes + 2 caps = n + 2 plane segments; 4n - 4 triangles.
Fixture prism(int n = 8, double r = 20, double h = 30);

// Closed cylinder (axis z, base at z = 0): one cylinder segment (two half
// B-rep faces) + 2 cap planes. rows > 1 splits the side into rows strips
// (for curvature tests with small triangles); 2 n rows + 2 (n - 2) triangles.
// concave: orientation flipped (the wall of a cylindrical cavity; signed
// volume < 0).
Fixture cylinder(double r = 20, double h = 40, int n = 256, int rows = 1, bool concave = false);

// Closed cone frustum (axis z): bottom radius r0 at z = 0, top radius r1 > 0
// at z = h: one cone segment + 2 cap planes.
Fixture coneFrustum(double r0 = 20, double r1 = 8, double h = 15, int n = 64);

// Coaxial cylinders that touch through a shoulder: cylinder r1 (length l1),
// annular plane step, cylinder r2 < r1 (length l2), two caps. 5 segments.
Fixture steppedShaft(double r1 = 20, double l1 = 30, double r2 = 12, double l2 = 40, int n = 96);

// Full sphere (centre origin) meshed as a subdivided icosahedron with edge
// length about `edge` (default 0.1 R): one sphere segment. concave: flipped
// orientation (a spherical cavity; signed volume < 0).
Fixture sphere(double R = 10, double edge = 0, bool concave = false);

// Capsule: cylinder of radius R, length L (axis z, z in [0, L]) closed by
// two hemispheres (sphere patches tangent to the cylinder), each made of four
// octants with m subdivisions per edge: 1 cylinder + 2 sphere segments.
Fixture capsule(double R = 10, double L = 30, int m = 16);

// Full torus (centre origin, axis z), major radius R, minor r, edge length
// about `edge` (default 0.1 r): one torus segment. concave: flipped.
Fixture torus(double R = 30, double r = 10, double edge = 0, bool concave = false);

// --- Plates with holes (§4) --------------------------------------------------

// A plate [0,size_x]x[0,size_y]x[0,thickness] cut into holes_x x holes_y
// equal cells, one feature at each cell centre, in row-major cell order:
// first `countersinks` countersunk through holes (cone + cylinder), then
// `counterbores` counterbored holes (cylinder, annular plane, cylinder), then
// `bosses` cylindrical bosses on the top face (cylinder + top plane), the
// rest plain through holes (one cylinder segment of two half faces each).
// The top and bottom faces are one B-rep face each, triangulated cell by
// cell (boundary vertices only); holes are strips of long triangles.
struct PlateParams {
  double size_x = 120, size_y = 90, thickness = 10;
  int holes_x = 4, holes_y = 3;
  double hole_radius = 4;
  int hole_facets = 32;                  // >= 3 (use >= 24 for §4 tests)
  int countersinks = 0;
  double countersink_radius = 7;         // radius at the top face
  double countersink_angle_deg = 90;     // full included angle
  int counterbores = 0;
  double counterbore_radius = 7, counterbore_depth = 4;
  int bosses = 0;
  double boss_radius = 6, boss_height = 8;
};
Fixture plateWithHoles(const PlateParams& p = {});
// The §4 scale fixture: 40 x 25 = 1,000 parallel holes, 200 of them
// countersunk (1,000 cylinder + 200 cone segments).
PlateParams scalePlateParams();
// ~1M triangles for benchmarks (4,000 holes of 64 facets, 200 countersunk).
PlateParams largePlateParams();

// Parallel-axis cylinders that touch: a plate with two overlapping through
// holes (a figure-eight bore) whose walls meet along two vertical lines.
// 2 cylinder + 6 plane segments.
Fixture twinHoles(double r = 8, double centre_distance = 10, int n = 48);

// §4 scale fixture: a ring prism with `holes` side facets, each with a blind
// hole along the facet normal tilted upwards by max_tilt_deg/7 .. max_tilt_deg
// (a golden-ratio sequence), so no two hole axes are parallel (>= 0.5 deg
// apart with the defaults): each hole is a
// cylinder segment plus a bottom plane; holes side planes + 2 caps.
// 3 holes + 2 segments.
Fixture radialHoles(int holes = 300, double hole_radius = 2, int hole_facets = 24, double max_tilt_deg = 35);

// --- Blends (§5) -------------------------------------------------------------

// Block [0,sx]x[0,sy]x[0,sz] with all twelve edges filleted at radius
// `fillet` (quarter-cylinder strips with `fillet_rows` rows across) and
// spherical corner patches; optionally a boss of radius boss_radius, height
// boss_height centred on the top face whose top edge has a torus fillet of
// radius boss_fillet; optionally a 90° countersunk through hole.
struct FilletBlockParams {
  double size_x = 100, size_y = 60, size_z = 40;
  double fillet = 5;
  int fillet_rows = 6;        // rows across each 90° fillet
  double edge = 0;            // target blend edge length (0: fillet arc step)
  bool boss = true;
  double boss_radius = 15, boss_height = 20, boss_fillet = 3;
  int boss_facets = 96;
  bool countersunk_hole = false;
  double hole_x = 18, hole_radius = 4, countersink_radius = 8;  // at y = size_y/2
  int hole_facets = 48;
};
// Default parameters: the §5 fixture exactly (100 x 60 x 40, fillets 5,
// boss 15 x 20 with a radius 3 torus fillet): 7 planes (6 block faces, boss
// top), 12 cylinder fillets, 8 sphere corners, 1 boss cylinder, 1 torus = 29
// segments. countersunk_hole adds a cone and a cylinder segment (31).
Fixture filletedBlock(const FilletBlockParams& p = {});

// --- Transforms ----------------------------------------------------------------

// The fixture rotated by `angle` radians about `axis` (through the origin),
// then translated by `shift`: mesh and primitives alike (ground truth is
// unchanged). For tests that must not depend on axis-aligned input.
Fixture transformed(Fixture f, const Vec3& axis, double angle, const Vec3& shift = {0, 0, 0});

// --- Catalog, writers ----------------------------------------------------------

struct FixtureEntry {
  std::string name;
  std::string description;
  std::function<Fixture()> make;
};
// Every named fixture with default parameters (what `cadseg demo --list`
// shows). The first entry is the default demo part.
const std::vector<FixtureEntry>& fixtureCatalog();
// Throws cadseg::Error naming the known parts when `name` is unknown.
Fixture makeFixture(const std::string& name);

// `.gt.txt` text: `<segment_id> <type> <brep_face_id>` per triangle.
std::string encodeGroundTruth(const Fixture& f);
// Atomic write of encodeGroundTruth(f) to path.
void writeGroundTruth(const std::string& path, const Fixture& f);

}  // namespace cadseg
