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
#include <cstdint>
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
};

// Reads and meshes path. Throws cadseg::Error when OCCT cannot read the file,
// when it holds no B-rep face, or on bad params. Pure: the same file and
// params give the same result. Thread-safe (reading is serialised, since
// OCCT's STEP settings are global).
TessellateResult tessellateStep(const std::string& path, const TessellateParams& params = {});

// `<segment_id> <type> <brep_face_id>` per triangle.
std::string encodeGtText(const TessellateResult& r);
// The .gt.json document of data/README.md (numbers to 12 significant digits).
std::string encodeGtJson(const TessellateResult& r);
// Writes PREFIX.stl (binary), PREFIX.gt.txt and PREFIX.gt.json, each
// atomically; when one fails, the ones already written are removed.
void writeTessellation(const TessellateResult& r, const std::string& prefix);

}  // namespace cadseg
