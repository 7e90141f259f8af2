// Per-B-rep-face surface facts for the STEP tessellator (beyond the paper:
// issue 7, the ground truth's types and parameters). Internal to src/step.
#pragma once
#include <TopoDS_Face.hxx>

#include <cstdint>
#include <string>

#include "cadseg/fit.h"

namespace cadseg::step_detail {

constexpr double kRelTol = 1e-6;  // lengths: fraction of the bbox diagonal

struct FaceInfo {
  SurfaceType type = SurfaceType::Freeform;
  std::string occt_type;
  bool recognized = false;
  Primitive prim;
  double brep_area = 0;
  double mesh_area = 0;
  uint64_t triangles = 0;
};

// Type, OCCT type name, parameters (outward plane normal) and B-rep area of
// the face; a flat freeform face is recognized as a plane. diag: the part's
// bounding-box diagonal (the length scale of the tolerances).
FaceInfo describeFace(const TopoDS_Face& face, double diag);

// Two faces on the same analytic surface (lengths within tol, angles within
// 1e-6 rad); freeform faces never are.
bool sameSurface(const Primitive& a, const Primitive& b, double tol);

}  // namespace cadseg::step_detail
