// Beyond the paper: the Levenberg–Marquardt loop of src/fit (lm.h); the
// fits call it for their geometric refinement.
#include "fit/lm.h"

#include <algorithm>
#include <cmath>

namespace cadseg::fit {

namespace {

// The damped normal matrix of the policy.
template <class M>
M damped(const M& JtJ, double lambda, const LmOptions& o) {
  M A = JtJ;
  if (o.damping == LmDamping::Additive) {
    for (Eigen::Index j = 0; j < A.rows(); ++j) A(j, j) += lambda * std::max(JtJ(j, j), o.diag_floor);
  } else {
    A.diagonal() *= (1 + lambda);
    if (o.diag_add != 0) A.diagonal().array() += o.diag_add;
  }
  return A;
}

}  // namespace

template <int N>
std::vector<double> lmMinimize(const LmProblem<N>& P, std::vector<double> x, const LmOptions& o) {
  const bool additive = o.damping == LmDamping::Additive;
  double f = P.cost(x);
  double lambda = o.lambda0;
  typename LmProblem<N>::Matrix JtJ;
  typename LmProblem<N>::Vector g;
  int iter = 0;
  while (iter < o.max_iter && f > o.abs_cost && std::isfinite(f)) {
    P.normal(x, JtJ, g);
    if (additive) ++iter;
    bool taken = false;
    // Scaled: every try counts as an iteration and the Jacobian is kept
    // until a step is taken.
    for (int t = 0; additive ? t < o.max_tries : iter < o.max_iter; ++t) {
      if (!additive) ++iter;
      const typename LmProblem<N>::Vector dx = damped(JtJ, lambda, o).ldlt().solve(-g);
      if (!dx.allFinite()) {
        if (!additive) return x;
        lambda *= 10;
        continue;
      }
      std::vector<double> xn;
      if (P.retract) {
        xn = P.retract(x, dx);
      } else {
        xn = x;
        for (size_t j = 0; j < xn.size(); ++j) xn[j] += dx(Eigen::Index(j));
      }
      const double fn = P.cost(xn);
      if (std::isfinite(fn) && fn < f) {
        const bool small = (additive ? (f - fn) / f < o.rel_tol : f - fn <= o.rel_tol * (1 + f)) ||
                           f - fn <= o.noise_decrease * std::sqrt(f);
        x = P.rebase ? P.rebase(xn) : xn;
        f = P.rebase ? P.cost(x) : fn;
        lambda = std::max(additive ? lambda / 10 : lambda * 0.3, 1e-12);
        if (small || dx.norm() < o.step_tol) return x;
        taken = true;
        break;
      }
      lambda *= 10;
      if (!additive && lambda > 1e12) return x;
    }
    if (!taken) break;
  }
  return x;
}

template std::vector<double> lmMinimize<Eigen::Dynamic>(const LmProblem<Eigen::Dynamic>&, std::vector<double>,
                                                        const LmOptions&);
template std::vector<double> lmMinimize<4>(const LmProblem<4>&, std::vector<double>, const LmOptions&);
template std::vector<double> lmMinimize<5>(const LmProblem<5>&, std::vector<double>, const LmOptions&);
template std::vector<double> lmMinimize<6>(const LmProblem<6>&, std::vector<double>, const LmOptions&);
template std::vector<double> lmMinimize<7>(const LmProblem<7>&, std::vector<double>, const LmOptions&);

std::vector<double> levenbergMarquardt(std::vector<double> x0, size_t m, const LmResidual& residual,
                                       const LmRebase& rebase, const LmJacobian& jacobian, const LmOptions& o) {
  const size_t n = x0.size();
  auto sq = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())).squaredNorm();
  };
  std::vector<double> r(m), r2(m), xp(n), jac;
  LmProblem<> P;
  P.cost = [&](const std::vector<double>& x) {
    residual(x, r2);
    return sq(r2);
  };
  P.normal = [&](const std::vector<double>& x, Eigen::MatrixXd& JtJ, Eigen::VectorXd& g) {
    Eigen::MatrixXd J(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
    residual(x, r);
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
    JtJ = J.transpose() * J;
    g = J.transpose() * Eigen::Map<const Eigen::VectorXd>(r.data(), Eigen::Index(m));
  };
  P.rebase = rebase;
  return lmMinimize(P, std::move(x0), o);
}

}  // namespace cadseg::fit
