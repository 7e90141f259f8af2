// Sphere fit (src/fit; beyond the paper): algebraic init (Kåsa: |p|² = 2 c·p + k, linear
// least squares) then Levenberg–Marquardt (fit/lm.h) on the geometric residuals |p − c| − R.
// Used to type dense regions (paper §5 output) as spheres.
#include <Eigen/Dense>
#include <cmath>

#include "cadseg/fit.h"
#include "fit/lm.h"

namespace cadseg {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// RMS and max of | |p − c| − R |.
void sphereStats(const Vec3& c, double R, const std::vector<Vec3>& pts, FitResult& out) {
  double s = 0, mx = 0;
  for (const Vec3& p : pts) {
    const double d = std::abs(norm(p - c) - R);
    s += d * d;
    mx = std::max(mx, d);
  }
  out.rms = std::sqrt(s / pts.size());
  out.max_dev = mx;
}

}  // namespace

std::optional<FitResult> fitSphere(const std::vector<Vec3>& pts) {
  const size_t n = pts.size();
  if (n < 4) return std::nullopt;
  for (const Vec3& p : pts)
    if (!finite(p)) return std::nullopt;
  // Centre and scale the data for conditioning.
  Vec3 mean{};
  for (const Vec3& p : pts) mean += p;
  mean = mean / static_cast<double>(n);
  double scale = 0;
  for (const Vec3& p : pts) scale = std::max(scale, norm(p - mean));
  if (!(scale > 0)) return std::nullopt;
  Eigen::MatrixXd A(n, 4);
  Eigen::VectorXd b(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 q = (pts[i] - mean) / scale;
    A.row(i) << 2 * q.x, 2 * q.y, 2 * q.z, 1.0;
    b(i) = norm2(q);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-10);
  if (qr.rank() < 4) return std::nullopt;  // coplanar or collinear points
  const Eigen::Vector4d x = qr.solve(b);
  Eigen::Vector3d c(x(0), x(1), x(2));
  const double r2 = x(3) + c.squaredNorm();
  if (!(r2 > 0) || !std::isfinite(r2)) return std::nullopt;
  double R = std::sqrt(r2);

  // Gauss–Newton on r_i = |q_i − c| − R (unknowns c, R), in the scaled frame.
  std::vector<Eigen::Vector3d> q(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 v = (pts[i] - mean) / scale;
    q[i] = {v.x, v.y, v.z};
  }
  // x = (c, R); damping as measured (fit/lm.h, Scaled).
  fit::LmProblem<4> P;
  P.cost = [&](const std::vector<double>& y) {
    const Eigen::Vector3d cc(y[0], y[1], y[2]);
    double s = 0;
    for (const auto& p : q) s += std::pow((p - cc).norm() - y[3], 2);
    return s;
  };
  P.normal = [&](const std::vector<double>& y, fit::LmProblem<4>::Matrix& JtJ, fit::LmProblem<4>::Vector& g) {
    const Eigen::Vector3d cc(y[0], y[1], y[2]);
    Eigen::Matrix4d N = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (const auto& p : q) {
      const Eigen::Vector3d d = p - cc;
      const double len = d.norm();
      if (!(len > 0)) continue;
      Eigen::Vector4d J;
      J << -d / len, -1.0;
      fit::addOuterLower(N, J);
      rhs += J * (len - y[3]);
    }
    fit::mirrorLower(N);
    JtJ = N;
    g = rhs;
  };
  fit::LmOptions o;
  o.damping = fit::LmDamping::Scaled;
  o.max_iter = 50;
  o.rel_tol = 1e-15;
  o.step_tol = 1e-12;
  const std::vector<double> sol = fit::lmMinimize(P, {c.x(), c.y(), c.z(), R}, o);
  c = Eigen::Vector3d(sol[0], sol[1], sol[2]);
  R = sol[3];
  if (!(R > 0) || !c.allFinite()) return std::nullopt;
  FitResult res;
  res.prim.type = SurfaceType::Sphere;
  res.prim.point = mean + Vec3{c.x(), c.y(), c.z()} * scale;
  res.prim.radius = R * scale;
  if (!finite(res.prim.point) || !std::isfinite(res.prim.radius)) return std::nullopt;
  sphereStats(res.prim.point, res.prim.radius, pts, res);
  return res;
}

}  // namespace cadseg
