// B-rep export (beyond the paper; issue 16): from a segmented CAD mesh back
// to a solid whose faces lie on the regions' fitted surfaces, written as STEP.
//
// Construction (src/brep):
//   - with BrepParams::snap, the fitted radii and cone half-angles first
//     snapped to round values within the fit's precision and coaxial
//     cylinders put on one axis (src/brep/snap.cpp), each snap listed;
//   - topology from the mesh: region boundary edges chained into chains
//     between corner vertices (a vertex where three or more regions, or the
//     mesh's open border, meet, or where more than two boundary edges meet);
//     a chain with no corner is a closed loop;
//   - every boundary vertex is moved onto the surfaces of the analytic
//     regions around it (Gauss-Newton projection onto their intersection,
//     damped so tangent joins stay well posed);
//   - an edge between two analytic regions is one curve through its projected
//     points: an exact line or circle (arc) when all points lie on one within
//     `curve_tolerance`, else a B-spline approximation
//     (GeomAPI_PointsToBSpline); an edge touching a faceted region is the
//     mesh polyline (one straight edge per mesh edge);
//   - each analytic region becomes one face on its surface (gp_Pln,
//     gp_Cylinder, gp_Cone, gp_Sphere, gp_Torus, input units) with its loops
//     as wires, repaired by ShapeFix_Face (pcurves, missing seams); a region
//     without boundary on a closed surface (a whole sphere or torus) gets the
//     surface's natural bounds;
//   - a freeform region becomes one face on a B-spline surface
//     (src/brep/bspline.cpp): a bicubic height field over the region's mean
//     plane (every triangle's normal within 80° of the area-weighted mean
//     normal), least-squares fitted to the region's mesh vertices on a
//     control net refined until every vertex is within `curve_tolerance`
//     (the tolerance of the edges and faces), bounded by the same shared
//     boundary edges as its neighbours (curves beside analytic regions);
//     an analytic region whose face fails gets the same B-spline try, on
//     its loops, before it is faceted;
//   - regions with no such surface (not a height field, no fit within the
//     tolerance, a lemon torus: major radius < 0) and regions whose face
//     fails to build or check (a boundary edge of zero length included: two
//     of its vertices projected onto one point; or a face whose area is
//     above 1.25 or below 0.8 times its triangles': it bounds another part
//     of its surface) are kept as their triangles
//     (one planar face per triangle: "faceted"; slivers with a height below
//     1e-3 of `curve_tolerance` left out and counted), named in the warnings
//     with the reason;
//   - edges are shared between faces by construction; only the faces left
//     with a free edge (a seam ShapeFix_Face split, the mesh's border) are
//     sewn, with their neighbours as context, and the sewing's replacements
//     applied to the rest (src/brep/sew.cpp); the faces form shells (their
//     edge-connected components), a solid per closed shell
//     (BRepBuilderAPI_MakeSolid + ShapeFix_Solid) when the mesh is closed;
//     BRepCheck_Analyzer decides "valid"; when it fails, the regions whose
//     faces (or their wires or edges) fail in the assembled shape are
//     faceted and the construction goes on, up to 3 passes
//     (src/brep/repair.cpp): a face that checked alone can fail there, its
//     edges healed by neighbours built after it or remade by sewing;
//   - a fallback round (regions faceted because their face failed, or
//     because their edges stay free after sewing) rebuilds only what it
//     touches: the newly faceted regions' boundary vertices (projected again
//     onto their remaining analytic neighbours), the chains through a moved
//     vertex or beside those regions, the faces on them, and any kept
//     neighbour face that no longer checks; the B-spline guard's passes and
//     the repair passes go on from the same construction the same way (a
//     label may also get its face back);
//   - the round trip labels each triangle by the face its centroid lies on:
//     its own region's face when the centroid is on it within
//     `curve_tolerance`, else the nearest face containing it (a periodic
//     surface's (u, v) taken a period over where the loops run);
//   - in the STEP every face is named (brepFaceName) and coloured by its
//     region's type (brepFaceColor) through OCCT's XCAF.
// Same mesh + segmentation + params => byte-identical STEP and JSON.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cadseg/mesh.h"
#include "cadseg/pipeline.h"
#include "cadseg/segmentation.h"

namespace cadseg {

struct BrepParams {
  // Largest distance (input units) of an edge's projected points to a line or
  // circle for the edge to be made that exact curve, and the tolerance of the
  // B-spline approximation otherwise. <= 0 (default): 1e-4 of the bounding-box
  // diagonal. Range: >= 0.
  double curve_tolerance = 0;
  // Gauss-Newton iterations of the boundary-vertex projection (default 20,
  // range 1..200) and its damping: the regulariser added to the normal
  // equations, relative (default 1e-3, range 0..1; it keeps tangent joins,
  // whose normals are parallel, from moving vertices far).
  int projection_iterations = 20;
  double projection_damping = 1e-3;
  // Label each input triangle by the B-rep face its centroid lies on
  // (BrepResult::face_of_triangle) — the round-trip check. Default true.
  bool label_triangles = true;
  // Snap fitted parameters to design intent (`--snap`): each radius
  // (cylinder, sphere, torus major and minor) and cone half-angle to the
  // roundest value (the nearest multiple of the coarsest step among 5, 2.5
  // and 1 times a power of ten) within the precision the mesh carries for
  // it, and cylinders whose axes agree within that precision onto one common
  // axis. A region's precision is the fit's residual: the largest distance of
  // its vertices to its fitted surface (plus their float32 rounding);
  // for a half-angle, that over the region's extent along the generator.
  // Only round values count (a step of at least 1e-3 of the value), and a
  // snap is kept only where the RMS distance of the region's vertices to the
  // snapped surface stays within twice the fit's; a region whose snapped
  // face fails to build gets its fitted surface back (the snap is dropped),
  // and when the snapped B-rep is not valid but the fitted one is, the
  // fitted one is kept and every snap dropped (warned). Every snap kept is
  // listed in BrepResult::snaps. Default off.
  bool snap = false;
};

// One parameter changed by BrepParams::snap.
struct BrepSnap {
  int32_t region = -1;
  // "radius", "major_radius", "minor_radius" (input units), "half_angle_deg"
  // (degrees) or "axis_offset" (the distance, input units, from the
  // region's fitted axis to the common axis it was moved onto; after = 0).
  std::string parameter;
  double before = 0, after = 0;
  double tolerance = 0;  // the precision it was snapped within (units of the parameter)
  int32_t axis_of = -1;  // axis_offset: the first region of the coaxial group
};

struct BrepFaceReport {
  int32_t region = -1;      // segmentation region id (-1: unassigned triangles)
  SurfaceType type = SurfaceType::Freeform;  // the region's type
  bool faceted = false;     // kept as its triangles
  uint32_t brep_faces = 0;  // faces in the B-rep (triangles when faceted)
  Primitive surface;        // the fitted surface used (input units)
  double max_deviation = 0; // largest distance of the region's mesh vertices to the surface
  bool bspline = false;     // its face is on a B-spline surface (then `surface` is unset)
  uint32_t poles_u = 0, poles_v = 0;  // the B-spline's control net (bicubic)
  double area = 0;          // the region's mesh area
};

struct BrepShapeData;  // the OCCT shape, private to src/brep

struct BrepResult {
  bool valid = false;   // BRepCheck_Analyzer on the final shape
  bool closed = false;  // the mesh has no boundary or non-manifold edge
  uint32_t solids = 0, shells = 0, faces = 0;
  uint32_t faceted_regions = 0, faceted_faces = 0;
  uint32_t bspline_faces = 0;  // regions on a B-spline face
  double brep_volume = 0;  // BRepGProp volume (0 for a shell)
  double mesh_volume = 0;  // signed tetrahedron volume of the mesh
  // Mesh -> B-rep: every mesh vertex to the surface of each region it
  // belongs to (max and mean); boundary vertices' shift by the projection.
  double mesh_to_brep_max = 0, mesh_to_brep_mean = 0;
  double vertex_shift_max = 0;
  double curve_tolerance = 0;  // resolved
  uint32_t edges_line = 0, edges_circle = 0, edges_bspline = 0, edges_polyline = 0;
  std::vector<BrepFaceReport> regions;  // index = region id; unassigned last if any
  std::vector<int32_t> face_of_triangle;  // region id of the B-rep face per triangle (-1: none)
  std::vector<std::string> warnings;
  bool snap = false;              // BrepParams::snap was on
  std::vector<BrepSnap> snaps;    // what it changed
  double seconds = 0;
  std::shared_ptr<const BrepShapeData> shape;
};

// mesh: welded, input units; seg: segment(mesh). Throws cadseg::Error on bad
// params or a segmentation that does not match the mesh. Never drops a
// region: what cannot be built is faceted and named in warnings.
BrepResult buildBrep(const Mesh& mesh, const Segmentation& seg, const BrepParams& params = {});

// Writes the B-rep as STEP AP214 to path (through a temporary file renamed
// into place; nothing is left at path on failure), each face named
// brepFaceName and coloured brepFaceColor (STEPCAFControl_Writer, names of
// sub-shapes on). Throws cadseg::Error.
void writeBrepStep(const BrepResult& r, const std::string& path);
// A B-rep face's name in the STEP: `region_<id>_<type>` as the other exports
// name regions (cadseg/export.h), `region_<id>_<type>_faceted` for each
// triangle of a faceted region, `unassigned` for faces of no region.
std::string brepFaceName(int32_t region, SurfaceType type, bool faceted);
// Its colour (sRGB 0..255): the type colours of `cadseg view` (plane
// 140,158,191; cylinder 64,191,89; cone 191,89,217; sphere 242,140,51;
// torus 242,217,64; freeform 230,77,77); faceted faces grey 128,128,128.
std::array<uint8_t, 3> brepFaceColor(SurfaceType type, bool faceted);
// The faces of a STEP file read back with OCCT's XCAF reader, in the
// shape's order: name ("" when none), colour (has_color false when none;
// sRGB rounded to 0..255) and surface kind ("plane", "cylinder", "cone",
// "sphere", "torus", "bspline" or "other"). Throws cadseg::Error.
struct StepFaceInfo {
  std::string name;
  bool has_color = false;
  std::array<uint8_t, 3> rgb{};
  std::string surface;
};
std::vector<StepFaceInfo> readStepFaces(const std::string& path);
// A STEP file read back with OCCT: its solids, BRepCheck validity and
// volume (BRepGProp). For checking what writeBrepStep wrote, or comparing
// with a source STEP. Throws cadseg::Error when OCCT cannot read the file.
struct StepSolidInfo {
  uint32_t solids = 0, faces = 0;
  bool valid = false;
  double volume = 0;
};
StepSolidInfo readStepSolids(const std::string& path);

// The PREFIX.brep.json document (see apps/cli/cmd_brep.cpp --help).
std::string encodeBrepJson(const BrepResult& r);

}  // namespace cadseg
