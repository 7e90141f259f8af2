// Least-squares fits of analytic primitives to points (src/fit).
//
// Inputs are points (and for some fits unit normals, same length) in any
// frame; results are in the same frame. Weights, when given, have the same
// length as points. Every fit returns std::nullopt when the input cannot
// determine the surface (too few points, degenerate configuration); it never
// returns NaN.
#pragma once
#include <optional>
#include <vector>

#include "cadseg/segmentation.h"

namespace cadseg {

struct FitResult {
  Primitive prim;
  double rms = 0;      // RMS distance of points to prim
  double max_dev = 0;  // largest distance
};

std::optional<FitResult> fitPlane(const std::vector<Vec3>& pts, const std::vector<double>& w = {});
// axis_hint: an initial axis (e.g. from the Gauss map), or zero to estimate
// from normals. The refinement runs on a stride subsample of at most
// max_points points (>= 6; SparseParams::fit_max_points); rms and max_dev
// are over all points.
std::optional<FitResult> fitCylinder(const std::vector<Vec3>& pts, const std::vector<Vec3>& normals,
                                     const Vec3& axis_hint = {}, size_t max_points = 400);
std::optional<FitResult> fitCone(const std::vector<Vec3>& pts, const std::vector<Vec3>& normals,
                                 const Vec3& axis_hint = {}, size_t max_points = 400);
std::optional<FitResult> fitSphere(const std::vector<Vec3>& pts);
// Needs normals (one per point). axis_from: an axial primitive (cylinder,
// cone, torus: its point and axis) whose axis line starts the fit; null:
// the axis from the normal lines, which a narrow band (a few rows of a
// roll) leaves too rough.
std::optional<FitResult> fitTorus(const std::vector<Vec3>& pts, const std::vector<Vec3>& normals,
                                  const Primitive* axis_from = nullptr);

// RMS and max distance of pts to prim.
FitResult evaluateFit(const Primitive& prim, const std::vector<Vec3>& pts);

}  // namespace cadseg
