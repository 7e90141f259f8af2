// Beyond the paper: the 3x3 covariance of points or unit normals, its
// sorted eigen-decomposition, and the developable (Gauss-circle) test that
// §3 (src/cluster), §4 (src/sparse) and the fits (src/fit) share.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cadseg/vec.h"

namespace cadseg::fit {

// Scatter matrix S = sum_i w_i (x_i - m)(x_i - m)^T (row-major, symmetric),
// m the weighted mean (centre = true) or the origin (centre = false), and
// the total weight sum_i w_i (w_i = 1 when no weights are given).
struct Covariance {
  std::array<double, 9> s{};
  Vec3 mean{};
  double weight = 0;
};

// Over all xs; w empty or one weight (>= 0) per point. A total weight of
// zero leaves mean zero.
Covariance covariance(const std::vector<Vec3>& xs, bool centre, const std::vector<double>& w = {});
// Over xs[i] for i in subset (indices into xs), unweighted.
Covariance covariance(const std::vector<Vec3>& xs, const std::vector<uint32_t>& subset, bool centre);
// S divided by the total weight (the mean covariance); unchanged for weight 0.
Covariance averaged(Covariance c);

// Eigenvalues ascending (value[0] smallest) with unit eigenvectors
// (vector[k] belongs to value[k]).
struct Eigen3 {
  std::array<double, 3> value{};
  std::array<Vec3, 3> vector{};
};
// Iterative: Eigen's QR iteration (accurate for clustered eigenvalues).
// ClosedForm: the trigonometric formula (faster; eigenvectors less exact
// for nearly equal eigenvalues).
enum class EigenMethod { Iterative, ClosedForm };
Eigen3 eigenSorted(const Covariance& c, EigenMethod method = EigenMethod::Iterative);
// Eigenvalues only (ClosedForm's vectors are not computed).
std::array<double, 3> eigenvaluesSorted(const Covariance& c, EigenMethod method = EigenMethod::Iterative);

// The developable test on unit normals (paper §4's Gauss map): normals of a
// developable surface (plane, cylinder, cone, extrusion) lie on one circle
// of the Gauss sphere, so their covariance's smallest eigenvalue vanishes.
// On one circle iff NOT (value[reference] > 0 and value[0] > ratio *
// value[reference]). reference: 1 (the middle eigenvalue: the circle's own
// spread, §3's doubly-curved test) or 2 (the largest). ratio in [0, 1]:
// the square of the normals' RMS distance from the circle's plane relative
// to their spread along it.
bool onOneGaussCircle(const std::array<double, 3>& ascending, double ratio, int reference);

}  // namespace cadseg::fit
