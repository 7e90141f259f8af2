// Private (src/typing): the tests a fitted primitive must pass to type a
// region or take in a neighbour (see include/cadseg/typing.h for the rules).
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/face_metrics.h"
#include "cadseg/fit.h"
#include "cadseg/mesh.h"
#include "cadseg/typing.h"

namespace cadseg::typing {

// RMS within tol and largest distance within max_dev_factor x tol.
bool accepts(const FitResult& f, double tol, const TypingParams& p);
// Every face normal within max_deg (degrees) of n, either orientation;
// zero-area faces are skipped.
bool planeNormalsAgree(const FaceMetrics& fm, const std::vector<uint32_t>& faces, const Vec3& n, double max_deg);
// Share of the faces' area whose normals are more than max_deg (degrees)
// from n, either orientation: where a plane holds a region's vertices but
// this is under plane_fringe_share, the region is that plane with a fringe
// (TypingParams::plane_fringe_share; a curved surface spanning more than
// 2 max_deg turns its normals away from any plane over most of its area).
double offPlaneAreaShare(const FaceMetrics& fm, const std::vector<uint32_t>& faces, const Vec3& n, double max_deg);
// Largest angle (degrees) a face's vertices span around a cylinder's or
// cone's axis; 0 for other types.
double maxFacetSpan(const Mesh& m, const std::vector<uint32_t>& faces, const Primitive& pr);
// Area-weighted mean angle (degrees) between the faces' normals and the
// primitive's normal at their centroids.
double meanNormalDeviation(const FaceMetrics& fm, const std::vector<uint32_t>& faces, const Primitive& pr);
// Angle (degrees) between face f's normal and the primitive's normal at its
// centroid, either orientation.
double faceNormalDeg(const FaceMetrics& fm, uint32_t f, const Primitive& pr);
// What §4 finds a torus's grid rows as (or what they merged into): a cone or a torus.
bool rowLike(const Primitive& q);
// Two axial primitives (cylinder, cone, torus) on one axis line: axes within
// p.coaxial_deg, the second's point within p.coaxial_dist of the first's axis.
bool coaxial(const Primitive& a, const Primitive& b, const TypingParams& p);

}  // namespace cadseg::typing
