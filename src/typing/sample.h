// Private (src/typing): the vertex sample of a set of faces and the fit
// tolerances every typing pass uses (see include/cadseg/typing.h).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "cadseg/face_metrics.h"
#include "cadseg/fit.h"
#include "cadseg/mesh.h"
#include "cadseg/typing.h"

namespace cadseg::typing {

struct Sample {
  std::vector<Vec3> pts, nrm;  // unique vertices of the faces (ascending id), area-weighted vertex normals
  double size = 0;             // diagonal of the vertices' bounding box (0 for no faces)
  double area = 0;             // sum of the faces' areas
};

Sample sampleFaces(const Mesh& m, const FaceMetrics& fm, const std::vector<uint32_t>& faces);

// Largest distance of the faces' corners to prim (their vertices, shared ones
// visited more than once: a maximum does not care), stopping at the first
// beyond limit (then it returns that one: a value > limit). The order-free
// tests read this instead of a sample: same answer, no gathering or sorting.
double maxDeviation(const Mesh& m, const std::vector<uint32_t>& faces, const Primitive& prim, double limit);

// Vertices of the faces at least two edges from their rim (the edges in one
// of the faces only): the points that constrain a surface beyond the rims
// and the row next to each (a band of three coaxial circles lies exactly on
// a torus, of two on a cylinder, a cone and a sphere).
size_t deepInteriorVertices(const Mesh& m, const std::vector<uint32_t>& faces);

// The fit tolerance of a region of the given size: max(fit_abs_tol, fit_rel_tol x size).
double tolerance(const TypingParams& p, double size);
// The "exact" tolerance (CAD precision up to float noise): torus-row chains,
// blend growing, the own-surface test of the merging.
double exactTolerance(const TypingParams& p, double size);
// Distinct points a fit of type t needs (clearly more than its parameters); 0 for freeform.
size_t minPoints(SurfaceType t);
// Fits type t to the sample (axis_hint: zero = none); nullopt for freeform or a failed fit.
std::optional<FitResult> fitType(SurfaceType t, const Sample& s, const Vec3& axis_hint);

}  // namespace cadseg::typing
