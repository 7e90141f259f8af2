// fit/lm.h: the solver finds the known minimum of analytic problems, with
// forward differences and with an analytic Jacobian, and never worsens the
// start.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fit/lm.h"

namespace cadseg {
namespace {

TEST(Lm, RosenbrockFromTheClassicStart) {
  // r = (10 (y - x^2), 1 - x): minimum 0 at (1, 1).
  auto res = [](const std::vector<double>& x, std::vector<double>& r) {
    r[0] = 10 * (x[1] - x[0] * x[0]);
    r[1] = 1 - x[0];
  };
  fit::LmOptions o;
  o.max_iter = 200;
  const std::vector<double> x = fit::levenbergMarquardt({-1.2, 1.0}, 2, res, {}, {}, o);
  EXPECT_NEAR(x[0], 1.0, 1e-6);
  EXPECT_NEAR(x[1], 1.0, 1e-6);
}

TEST(Lm, ExponentialFitWithAnalyticJacobianAndRebase) {
  // y_i = 2 exp(-0.5 t_i) exactly: the fit recovers (2, -0.5).
  std::vector<double> t, y;
  for (int i = 0; i < 20; ++i) t.push_back(0.25 * i), y.push_back(2 * std::exp(-0.5 * 0.25 * i));
  auto res = [&](const std::vector<double>& x, std::vector<double>& r) {
    for (size_t i = 0; i < t.size(); ++i) r[i] = x[0] * std::exp(x[1] * t[i]) - y[i];
  };
  auto jac = [&](const std::vector<double>& x, std::vector<double>& J) {
    for (size_t i = 0; i < t.size(); ++i) {
      J[2 * i] = std::exp(x[1] * t[i]);
      J[2 * i + 1] = x[0] * t[i] * std::exp(x[1] * t[i]);
    }
  };
  const std::vector<double> a = fit::levenbergMarquardt({1.0, 0.0}, t.size(), res, {}, jac);
  EXPECT_NEAR(a[0], 2.0, 1e-9);
  EXPECT_NEAR(a[1], -0.5, 1e-9);
  const std::vector<double> b = fit::levenbergMarquardt({1.0, 0.0}, t.size(), res);
  EXPECT_NEAR(b[0], 2.0, 1e-6);
  EXPECT_NEAR(b[1], -0.5, 1e-6);
  // A rebase that keeps the model (identity) changes nothing.
  const std::vector<double> c =
      fit::levenbergMarquardt({1.0, 0.0}, t.size(), res, [](const std::vector<double>& x) { return x; }, jac);
  EXPECT_EQ(a, c);
}

TEST(Lm, StartAtTheMinimumStaysThere) {
  auto res = [](const std::vector<double>& x, std::vector<double>& r) { r[0] = x[0] - 3, r[1] = 2 * (x[0] - 3); };
  EXPECT_EQ(fit::levenbergMarquardt({3.0}, 2, res), std::vector<double>{3.0});
}

TEST(Lm, RoundOffStopsEndTheRunEarly) {
  // Rosenbrock again, counting cost evaluations: a start whose cost is at
  // most abs_cost is returned as it is; a large noise_decrease ends the run
  // at its first taken step.
  int evals = 0;
  auto res = [&](const std::vector<double>& x, std::vector<double>& r) {
    ++evals;
    r[0] = 10 * (x[1] - x[0] * x[0]);
    r[1] = 1 - x[0];
  };
  fit::LmOptions o;
  o.max_iter = 200;
  o.abs_cost = 25;  // the start's cost is 24.2
  EXPECT_EQ(fit::levenbergMarquardt({-1.2, 1.0}, 2, res, {}, {}, o), (std::vector<double>{-1.2, 1.0}));
  EXPECT_LE(evals, 1);
  o.abs_cost = 0;
  evals = 0;
  const std::vector<double> full = fit::levenbergMarquardt({-1.2, 1.0}, 2, res, {}, {}, o);
  const int full_evals = evals;
  o.noise_decrease = 1e6;
  evals = 0;
  const std::vector<double> one = fit::levenbergMarquardt({-1.2, 1.0}, 2, res, {}, {}, o);
  EXPECT_LT(evals, full_evals / 4);
  EXPECT_NE(one, full);
  EXPECT_NEAR(full[0], 1.0, 1e-6);
}

}  // namespace
}  // namespace cadseg

// The normal equations on the lower triangle, mirrored, are the full outer
// products' sums bit for bit (the fits' results do not change with it).
TEST(Lm, LowerTriangleNormalEquationsEqualTheFullProductBitForBit) {
  Eigen::Matrix<double, 7, 7> full = Eigen::Matrix<double, 7, 7>::Zero(), lower = full;
  Eigen::Matrix<double, 7, 1> J;
  for (int k = 0; k < 500; ++k) {
    for (int i = 0; i < 7; ++i) J(i) = std::sin(0.37 * k + 1.3 * i) * std::exp(0.01 * ((k * 7 + i) % 41));
    full.noalias() += J * J.transpose();
    cadseg::fit::addOuterLower(lower, J);
  }
  cadseg::fit::mirrorLower(lower);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) EXPECT_EQ(lower(i, j), full(i, j)) << i << ", " << j;
}
