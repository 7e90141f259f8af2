// Beyond the paper: the one Levenberg–Marquardt solver of src/fit. Every
// geometric refinement (cylinder, cone, sphere, torus) runs this loop; a fit
// picks one of two damping policies (LmDamping). Using one policy for all
// fits was measured (bench/compare.py on bench/quality.sh): either policy
// for all three made a real/ model's seg_miou worse by more than 0.01, so
// each fit keeps the policy it was measured with.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace cadseg::fit {

enum class LmDamping {
  // Marquardt's additive scaling: solve (J^T J + λ D) dx = -J^T r, D the
  // diagonal of J^T J with each entry at least diag_floor. A taken step
  // divides λ by 10 (not below 1e-12); a refused or non-finite step
  // multiplies it by 10 and is retried, up to max_tries per Jacobian;
  // max_iter counts Jacobians. Stops when a taken step lowers the cost by
  // less than rel_tol of it. (Cylinder, cone.)
  Additive,
  // Multiplicative scaling: the diagonal of J^T J times (1 + λ), plus
  // diag_add. A taken step multiplies λ by 0.3 (not below 1e-12); a refused
  // one multiplies it by 10 and ends the run above 1e12; a non-finite step
  // ends it. max_iter counts tried steps. Stops when a taken step lowers the
  // cost by at most rel_tol (1 + cost). (Sphere, torus.)
  Scaled,
};

struct LmOptions {
  LmDamping damping = LmDamping::Additive;
  int max_iter = 50;          // see LmDamping, >= 1
  int max_tries = 10;         // Additive: steps tried per Jacobian, >= 1
  double lambda0 = 1e-3;      // λ at the start, > 0
  double diag_floor = 1e-12;  // Additive: smallest entry of D
  double diag_add = 0;        // Scaled: added to the damped diagonal
  double rel_tol = 1e-12;     // the stop rule's relative decrease (see LmDamping)
  double step_tol = 1e-14;    // also stop when a taken step is shorter than this (Euclidean)
  // Round-off of the cost (0: off). A fit whose residuals carry an error
  // of about e each (the coordinates' round-off) passes abs_cost = m e^2
  // and noise_decrease = 2 sqrt(m) e: it does not start or go on when the
  // cost is at most abs_cost (points exactly on the surface, as a CAD
  // mesh's vertices are), and a taken step lowering the cost by at most
  // noise_decrease * sqrt(cost) ends it: such "decreases" are noise (the
  // rebase alone moves the cost by that much) and would run to max_iter.
  double abs_cost = 0;
  double noise_decrease = 0;
  double diff_step = 1e-7;    // forward differences: step diff_step * max(1, |x_j|)
};

// A least-squares problem over parameters x (any representation) with N
// local step directions (Eigen::Dynamic, or a fixed count: the sphere's 4,
// cylinder's 5, cone's 6 and torus's 7 use Eigen's fixed-size factorisation).
template <int N = Eigen::Dynamic>
struct LmProblem {
  using Matrix = Eigen::Matrix<double, N, N>;
  using Vector = Eigen::Matrix<double, N, 1>;
  // Sum of squared residuals at x.
  std::function<double(const std::vector<double>& x)> cost;
  // The normal equations at x: JtJ (N x N) and g = J^T r (N).
  std::function<void(const std::vector<double>& x, Matrix& JtJ, Vector& g)> normal;
  // x moved by the step dx; empty: x + dx (x then has N entries).
  std::function<std::vector<double>(const std::vector<double>& x, const Vector& dx)> retract;
  // Optional re-parametrisation after each taken step: the parameters that
  // describe the same model in a new local frame (e.g. an axis tilt folded
  // into the axis, tilt reset to zero).
  std::function<std::vector<double>(const std::vector<double>& x)> rebase;
};

// Minimises problem.cost from x0; returns the last taken x (x0 when no step
// lowered the cost). Deterministic. Instantiated for N = Dynamic, 4, 5, 6 and 7.
template <int N>
std::vector<double> lmMinimize(const LmProblem<N>& problem, std::vector<double> x0, const LmOptions& options = {});

// r(x) fills res (m entries) for parameters x.
using LmResidual = std::function<void(const std::vector<double>& x, std::vector<double>& res)>;
// Optional analytic Jacobian: fills jac (m rows of n entries, row-major) at x.
using LmJacobian = std::function<void(const std::vector<double>& x, std::vector<double>& jac)>;
using LmRebase = std::function<std::vector<double>(const std::vector<double>& x)>;

// lmMinimize on residuals: cost = |r(x)|^2, J from jacobian or forward
// differences (n = x0.size() parameters, m residuals).
std::vector<double> levenbergMarquardt(std::vector<double> x0, size_t m, const LmResidual& residual,
                                       const LmRebase& rebase = {}, const LmJacobian& jacobian = {},
                                       const LmOptions& options = {});

// Normal equations of a least-squares problem, one Jacobian row at a time:
// N += J Jᵀ on the lower triangle only, mirrored once by mirrorLower (the
// upper one is the same sums: the products commute). Each entry adds the
// same products in the same order as the full outer product, so the same
// bits, in 28 of 49 multiply-adds for a torus.
template <int K>
inline void addOuterLower(Eigen::Matrix<double, K, K>& N, const Eigen::Matrix<double, K, 1>& J) {
  for (int j = 0; j < K; ++j)
    for (int i = j; i < K; ++i) N(i, j) += J(i) * J(j);
}
template <int K>
inline void mirrorLower(Eigen::Matrix<double, K, K>& N) {
  for (int j = 0; j < K; ++j)
    for (int i = j + 1; i < K; ++i) N(j, i) = N(i, j);
}

}  // namespace cadseg::fit
