// Beyond the paper: covariance and sorted eigen-decomposition of 3-vectors
// (covariance.h), shared by the §3 and §4 Gauss-map tests and the fits.
#include "fit/covariance.h"

#include <Eigen/Dense>

namespace cadseg::fit {
namespace {

// Adds w (d d^T) to s: (w d_i) d_j, the order the callers always used.
void addOuter(std::array<double, 9>& s, const Vec3& d, double w) {
  const double wd[3] = {w * d.x, w * d.y, w * d.z};
  const double dd[3] = {d.x, d.y, d.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s[3 * i + j] += wd[i] * dd[j];
}

Eigen::Matrix3d toEigen(const Covariance& c) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = c.s[3 * i + j];
  return m;
}

}  // namespace

Covariance covariance(const std::vector<Vec3>& xs, bool centre, const std::vector<double>& w) {
  const bool weighted = w.size() == xs.size() && !xs.empty();
  Covariance c;
  for (size_t i = 0; i < xs.size(); ++i) {
    const double wi = weighted ? w[i] : 1.0;
    c.mean += xs[i] * wi;
    c.weight += wi;
  }
  c.mean = centre && c.weight > 0 ? c.mean / c.weight : Vec3{};
  for (size_t i = 0; i < xs.size(); ++i) addOuter(c.s, xs[i] - c.mean, weighted ? w[i] : 1.0);
  return c;
}

Covariance covariance(const std::vector<Vec3>& xs, const std::vector<uint32_t>& subset, bool centre) {
  Covariance c;
  for (uint32_t i : subset) c.mean += xs[i];
  c.weight = double(subset.size());
  c.mean = centre && c.weight > 0 ? c.mean / c.weight : Vec3{};
  for (uint32_t i : subset) addOuter(c.s, xs[i] - c.mean, 1.0);
  return c;
}

Covariance averaged(Covariance c) {
  if (c.weight > 0)
    for (double& v : c.s) v /= c.weight;
  return c;
}

Eigen3 eigenSorted(const Covariance& c, EigenMethod method) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  if (method == EigenMethod::ClosedForm) es.computeDirect(toEigen(c));
  else es.compute(toEigen(c));
  Eigen3 e;
  for (int k = 0; k < 3; ++k) {
    e.value[k] = es.eigenvalues()(k);
    const Eigen::Vector3d v = es.eigenvectors().col(k);
    e.vector[k] = {v.x(), v.y(), v.z()};
  }
  return e;
}

std::array<double, 3> eigenvaluesSorted(const Covariance& c, EigenMethod method) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  if (method == EigenMethod::ClosedForm) es.computeDirect(toEigen(c), Eigen::EigenvaluesOnly);
  else es.compute(toEigen(c), Eigen::EigenvaluesOnly);
  return {es.eigenvalues()(0), es.eigenvalues()(1), es.eigenvalues()(2)};
}

bool onOneGaussCircle(const std::array<double, 3>& ev, double ratio, int reference) {
  const double ref = ev[reference == 2 ? 2 : 1];
  return !(ref > 0 && ev[0] > ratio * ref);
}

}  // namespace cadseg::fit
