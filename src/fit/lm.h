// Beyond the paper: the Levenberg–Marquardt solver of src/fit, with one
// damping policy. The cylinder and cone fits use it; the sphere and torus
// fits (fit_sphere.cpp, fit_torus.cpp) still run their own loops (damping
// J^T J (1 + λ), λ x 0.3): moving them onto this one, with either damping for
// all three, made a real/ model's seg_miou worse by more than 0.01 and the
// real/ mean lower (bench/compare.py on bench/quality.sh), so it waits.
#pragma once
#include <functional>
#include <vector>

namespace cadseg::fit {

// The damping policy and stopping rules (defaults: the policy every fit
// uses). Each iteration computes the Jacobian J once and tries up to
// max_tries steps dx solving (J^T J + λ D) dx = -J^T r, D the diagonal of
// J^T J with each entry at least diag_floor (Marquardt's scaling: the step
// does not depend on the parameters' units). A step that lowers the cost
// sum r^2 is taken and λ is divided by lambda_down (not below lambda_min);
// a step that does not, or is not finite, grows λ by lambda_up.
struct LmOptions {
  int max_iter = 50;           // Jacobian evaluations, >= 1
  int max_tries = 10;          // steps tried per iteration, >= 1
  double lambda0 = 1e-3;       // λ at the start, > 0
  double lambda_down = 10.0;   // λ divisor after a taken step, > 1
  double lambda_up = 10.0;     // λ factor after a refused step, > 1
  double lambda_min = 1e-12;   // λ never below this
  double diag_floor = 1e-12;   // smallest entry of D
  double rel_tol = 1e-12;      // stop when a taken step lowers the cost by less than this fraction
  double step_tol = 1e-14;     // or when it is shorter than this (Euclidean, parameter units)
  double diff_step = 1e-7;     // forward-difference step: diff_step * max(1, |x_j|)
};

// r(x) fills res (m entries) for parameters x.
using LmResidual = std::function<void(const std::vector<double>& x, std::vector<double>& res)>;
// Optional analytic Jacobian: fills jac (m rows of n entries, row-major) at x.
using LmJacobian = std::function<void(const std::vector<double>& x, std::vector<double>& jac)>;
// Optional re-parametrisation after each taken step: returns the parameters
// that describe the same model in a new local frame (e.g. an axis tilt
// folded into the axis, tilt reset to zero).
using LmRebase = std::function<std::vector<double>(const std::vector<double>& x)>;

// Minimises sum r(x)^2 from x0 (n = x0.size() parameters, m residuals);
// returns the last taken x (x0 when no step lowered the cost). Forward
// differences when jacobian is empty. Deterministic.
std::vector<double> levenbergMarquardt(std::vector<double> x0, size_t m, const LmResidual& residual,
                                       const LmRebase& rebase = {}, const LmJacobian& jacobian = {},
                                       const LmOptions& options = {});

}  // namespace cadseg::fit
