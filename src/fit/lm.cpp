// Beyond the paper: Levenberg–Marquardt with Marquardt's diagonal scaling
// (lm.h); the fits of src/fit call it for their geometric refinement.
#include "fit/lm.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace cadseg::fit {

std::vector<double> levenbergMarquardt(std::vector<double> x, size_t m, const LmResidual& residual,
                                       const LmRebase& rebase, const LmJacobian& jacobian, const LmOptions& o) {
  const size_t n = x.size();
  std::vector<double> r(m), r2(m), xp(n), jac;
  auto sq = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())).squaredNorm();
  };
  residual(x, r);
  double cost = sq(r);
  double lambda = o.lambda0;
  Eigen::MatrixXd J(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (int it = 0; it < o.max_iter && cost > 0 && std::isfinite(cost); ++it) {
    if (jacobian) {
      jac.assign(m * n, 0.0);
      jacobian(x, jac);
      for (size_t i = 0; i < m; ++i)
        for (size_t j = 0; j < n; ++j) J(Eigen::Index(i), Eigen::Index(j)) = jac[i * n + j];
    } else {
      for (size_t j = 0; j < n; ++j) {
        xp = x;
        const double h = o.diff_step * std::max(1.0, std::fabs(x[j]));
        xp[j] += h;
        residual(xp, r2);
        for (size_t i = 0; i < m; ++i) J(Eigen::Index(i), Eigen::Index(j)) = (r2[i] - r[i]) / h;
      }
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * Eigen::Map<const Eigen::VectorXd>(r.data(), Eigen::Index(m));
    bool improved = false;
    for (int tries = 0; tries < o.max_tries; ++tries) {
      Eigen::MatrixXd A = JtJ;
      for (Eigen::Index j = 0; j < Eigen::Index(n); ++j) A(j, j) += lambda * std::max(JtJ(j, j), o.diag_floor);
      const Eigen::VectorXd dx = A.ldlt().solve(-g);
      if (!dx.allFinite()) {
        lambda *= o.lambda_up;
        continue;
      }
      std::vector<double> xn(n);
      for (size_t j = 0; j < n; ++j) xn[j] = x[j] + dx(Eigen::Index(j));
      residual(xn, r2);
      const double c2 = sq(r2);
      if (std::isfinite(c2) && c2 < cost) {
        const double rel = (cost - c2) / cost;
        x = rebase ? rebase(xn) : xn;
        residual(x, r);
        cost = sq(r);
        lambda = std::max(lambda / o.lambda_down, o.lambda_min);
        improved = true;
        if (rel < o.rel_tol || dx.norm() < o.step_tol) return x;
        break;
      }
      lambda *= o.lambda_up;
    }
    if (!improved) break;
  }
  return x;
}

}  // namespace cadseg::fit
