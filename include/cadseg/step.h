// Ground truth from STEP: read a B-rep with Open CASCADE, mesh it with OCCT's
// own mesher the way CAD systems export STL (no remeshing), and label every
// triangle with its B-rep face and surface segment.
//
// Only available when cadseg was built with OCCT (CADSEG_HAVE_OCCT, library
// cadseg_step). The output reproduces the shipped ground truth under
// data/real (see data/README.md, "How the ground truth was made"):
//   - STEPControl_Reader, read.step.product.mode 1 (retried with 0 when that
//     yields no faces), TransferRoots, OneShape; BRepTools::Clean;
//   - bounding box by BRepBndLib::AddOptimal(shape, box, false, false);
//   - BRepMesh_IncrementalMesh with Deflection (absolute, model units),
//     Angle, Relative = false, InParallel = true;
//   - faces in TopExp::MapShapes(shape, TopAbs_FACE) order, each face's
//     triangles in Poly_Triangulation order, location applied, reversed faces
//     flipped (outward); triangles of zero area in float32 dropped;
//   - surface type by geometry: a non-analytic face that is exactly flat
//     (GeomLib_IsPlanarSurface on the face's (u,v) box within 1e-6 of the
//     diagonal, confirmed on a 15 x 15 (u,v) grid) is a plane;
//   - adjacent faces (sharing an edge) on the same analytic surface (lengths
//     within 1e-6 of the diagonal, angles within 1e-6 rad) form one segment;
//     freeform faces are never merged. Segment ids are 0-based, numbered by
//     first triangle.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"
#include "cadseg/vec.h"

namespace cadseg {

struct TessellateParams {
  // Linear deflection of the mesher (OCCT's Deflection: the largest distance
  // between a triangle and its surface). Model units when relative is false,
  // a fraction of the bounding-box diagonal when true. <= 0: the default,
  // 0.001 of the bounding-box diagonal.
  double linear_deflection = 0.0;
  bool relative = false;
  // Angular deflection (OCCT's Angle), radians, > 0. Default 0.5.
  double angular_deflection = 0.5;
  // OCCT meshes faces in parallel (InParallel). Its output does not depend
  // on this; false only to keep a caller's threads to itself.
  bool in_parallel = true;
};

// One surface: adjacent B-rep faces on the same analytic surface.
struct StepSegment {
  uint32_t id = 0;
  SurfaceType type = SurfaceType::Freeform;
  std::string occt_type;        // GeomAbs_* of the first face, as stored in the file
  bool recognized = false;      // some face is typed by geometry (a flat B-spline)
  std::vector<uint32_t> faces;  // B-rep face ids, ascending
  uint64_t triangles = 0;
  double area = 0;              // mesh area (float32 vertices), model units^2
  double brep_area = 0;         // exact B-rep area of its faces
  // Parameters of the first face's surface (conventions of segmentation.h):
  //   Plane: axis = outward unit normal, offset = d (dot(axis, x) = d)
  //   Cylinder: point = foot on the axis of the segment's mesh area centroid,
  //             axis = axis direction (as stored), radius
  //   Cone: point = apex, axis = from the apex into the face, angle = half-angle
  //   Sphere: point = centre, radius; Torus: point, axis, radius = major,
  //   radius2 = minor; Freeform: none.
  Primitive params;
};

struct FaceAreaMismatch {
  uint32_t face = 0;
  double mesh_area = 0, brep_area = 0;
};

// How a mesh was matched to its STEP file (transferStep).
struct TransferInfo {
  std::string mesh_source;      // the mesh's file name
  double scale = 1;             // mesh = scale * rotation * step + translate
  std::array<int, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // axis permutation, row-major
  Vec3 translate{};
  std::string units;            // "same units", "mesh in mm, STEP in inches", ...
  double bbox_mismatch = 0;     // largest bbox corner gap after alignment / diagonal
  Vec3 mesh_bbox_min{}, mesh_bbox_max{}, step_bbox_min{}, step_bbox_max{};  // step_*: STEP's own frame
  double centroid_dist_max = 0, centroid_dist_mean = 0, centroid_dist_p99 = 0;  // model units
  uint64_t far_triangles = 0;          // centroid beyond max_centroid_distance of every face
  uint64_t straddling_triangles = 0;   // inner points on two segments
  uint64_t ambiguous_triangles = 0;    // no exact projection inside a face: nearest reference face
  uint64_t degenerate_triangles = 0;   // zero area (labelled by centroid all the same)
  uint64_t exact_projections = 0;      // centroids projected inside a face
  // OCCT's reference mesh that proposes candidate faces (model units, rad).
  double ref_linear_deflection = 0, ref_angular_deflection = 0;
  uint64_t ref_triangles = 0;
  int ref_status_flags = 0;
  std::vector<uint32_t> ref_faces_without_triangles;
};

struct TessellateResult {
  std::string source;  // the input's file name (no folder)
  // Triangles in B-rep face order; vertices shared within a face only,
  // coordinates already rounded to float32 (what the STL holds).
  Mesh mesh;
  // Per triangle (size mesh.numFaces()).
  std::vector<uint32_t> segment;
  std::vector<SurfaceType> type;
  std::vector<uint32_t> brep_face;
  std::vector<StepSegment> segments;  // index = id
  uint32_t brep_faces = 0;            // faces in the shape
  uint32_t solids = 0;
  Vec3 bbox_min{}, bbox_max{};
  double diagonal = 0;
  // Mesher settings actually used (absolute deflection, model units).
  double linear_deflection = 0;
  double angular_deflection = 0;
  bool occt_relative = false;
  int status_flags = 0;            // BRepMesh_IncrementalMesh::GetStatusFlags()
  uint64_t degenerate_skipped = 0; // triangles dropped for zero float32 area
  // Faces whose mesh area is more than 5% off the B-rep area, among faces of
  // at least 1e-5 of the part's B-rep area (the shipped files list no
  // smaller slivers; threshold inferred from them).
  std::vector<FaceAreaMismatch> mesh_area_mismatch;
  std::vector<uint32_t> faces_without_triangles;  // in no segment
  std::optional<TransferInfo> transfer;           // set by transferStep
};

// Reads and meshes path. Throws cadseg::Error when OCCT cannot read the file,
// when it holds no B-rep face, or on bad params. Pure: the same file and
// params give the same result. Thread-safe (reading is serialised, since
// OCCT's STEP settings are global).
TessellateResult tessellateStep(const std::string& path, const TessellateParams& params = {});

// `cadseg transfer`: labels an existing mesh of a STEP part (a CAD system's
// own STL export) with the B-rep face each triangle lies on, as
// data/genuine was made. The mesh is aligned to the STEP by its bounding
// box (a unit scale among 1, 10, 25.4, 304.8, 1000 and their inverses, and a
// translation; exporters move parts into the positive octant); OCCT meshes
// the STEP finely (the reference) to propose candidate faces for each
// triangle; the centroid is then projected exactly on each candidate face's
// surface and classified inside its trimming loops.
struct TransferParams {
  // Largest distance from a triangle's centroid to its B-rep face, as a
  // fraction of the bounding-box diagonal (> 0). Default 3e-4.
  double max_centroid_distance = 3e-4;
  // The reference mesh: linear deflection as a fraction of the diagonal
  // (> 0, default 2e-5) and angular deflection in radians (> 0, default 0.1).
  double reference_deflection = 2e-5;
  double reference_angle = 0.1;
};

// mesh: triangles in the file's order (welded or not), mesh_name its file
// name. The result holds mesh, per triangle segment / type / B-rep face, and
// the segments (ids numbered by first triangle; parameters and bbox in the
// mesh's frame). Throws cadseg::Error when the STEP cannot be read, when the
// bounding boxes do not match (another part, or a non-uniform scale), or
// when any triangle is farther than max_centroid_distance from every face or
// straddles two segments: the message gives the counts and the worst case.
TessellateResult transferStep(const std::string& step_path, const Mesh& mesh, const std::string& mesh_name,
                              const TransferParams& params = {});
// Writes PREFIX.gt.txt and PREFIX.gt.json (the shared data's genuine/
// format, transfer facts included), atomically; nothing when one fails.
void writeGroundTruth(const TessellateResult& r, const std::string& prefix);

// `<segment_id> <type> <brep_face_id>` per triangle.
std::string encodeGtText(const TessellateResult& r);
// The .gt.json document of data/README.md (numbers to 12 significant digits).
std::string encodeGtJson(const TessellateResult& r);
// Writes PREFIX.stl (binary), PREFIX.gt.txt and PREFIX.gt.json, each
// atomically; when one fails, the ones already written are removed.
void writeTessellation(const TessellateResult& r, const std::string& prefix);

// How far one STEP part's surface strays from another's (`cadseg brep
// --compare-step`: the rebuilt B-rep against its source). Points on
// from_path's faces (the nodes of its OCCT mesh) against to_path's faces
// (their fine OCCT mesh, within its deflection of them): the distance from
// each point to the nearest triangle of that mesh. Both in the units OCCT
// reads them in. Throws cadseg::Error when a file cannot be read.
struct StepDistanceParams {
  // Meshes, as fractions of to_path's bounding-box diagonal (> 0): the
  // points' mesh (default 2e-4, angle 0.2 rad) and the reference mesh
  // (default 2e-5, angle 0.1 rad, as transferStep's reference).
  double point_deflection = 2e-4;
  double point_angle = 0.2;
  double reference_deflection = 2e-5;
  double reference_angle = 0.1;
  // Points farther than this fraction of the diagonal count as far and
  // enter max as this distance (> 0, default 0.01).
  double reach = 0.01;
};
struct StepDistance {
  uint64_t points = 0, far = 0;
  double max = 0, mean = 0, p99 = 0;  // model units
  double reference_deflection = 0;     // absolute: the bound on the reference mesh's own error
};
StepDistance stepDistance(const std::string& from_path, const std::string& to_path,
                          const StepDistanceParams& params = {});
// Both against one reference mesh of source_path: part_path's faces (as
// stepDistance) and a mesh's surface, sampled at its vertices, edge
// midpoints and centroids (its own chordal deviation from the source, which
// OCCT's mesher does not hold to its nominal deflection everywhere).
struct SourceComparison {
  StepDistance part, mesh;
};
SourceComparison compareToSource(const std::string& part_path, const Mesh& mesh, const std::string& source_path,
                                 const StepDistanceParams& params = {});

}  // namespace cadseg
