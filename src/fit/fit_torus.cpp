// Torus fit (src/fit; beyond the paper: types §5's dense regions). Initialisation: the normal lines of a surface of
// revolution meet its axis, which is linear in the axis's Plücker
// coordinates (d, m): n_i·m + (p_i × n_i)·d = 0 — the smallest eigenvector
// of the 6×6 normal matrix gives the axis. In the meridian half-plane
// (ρ = distance from the axis, z = height) the torus is a circle: a 2-D
// algebraic circle fit gives the major radius, the height of the centre and
// the minor radius. Then Levenberg–Marquardt on the geometric residuals
// sqrt((ρ − R)² + z²) − r over centre, axis (two tangent angles), R and r.
#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "cadseg/error.h"
#include "cadseg/fit.h"
#include "fit/basis.h"
#include "fit/lm.h"
#include "fit/torus.h"

namespace cadseg {

namespace fit {

double torusDistance(const TorusParams& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p - t.c;
  const double z = q.dot(t.d);
  const double rho = (q - z * t.d).norm();
  const double m = rho - t.R;
  return std::sqrt(m * m + z * z) - t.r;
}

// The shared perpendicular pair, negated: the orientation this fit was
// measured with.
void torusFrame(const Eigen::Vector3d& d, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const PerpendicularPair b = perpendicularPair({d.x(), d.y(), d.z()});
  u = {-b.e1.x, -b.e1.y, -b.e1.z};
  v = {-b.e2.x, -b.e2.y, -b.e2.z};
}

TorusParams perturbTorus(const TorusParams& t, const Eigen::Matrix<double, 7, 1>& x) {
  Eigen::Vector3d u, v;
  torusFrame(t.d, u, v);
  TorusParams o = t;
  o.c = t.c + x.head<3>();
  o.d = (t.d + x(3) * u + x(4) * v).normalized();
  o.R = t.R + x(5);
  o.r = t.r + x(6);
  return o;
}

// With q = p - c, z = q.d, w = q - z d, rho = |w|, a = w / rho, m = rho - R,
// s = sqrt(m² + z²): de/dc = -(m a + z d) / s; tilting d by t (across d)
// moves z by q.t and rho by -z (a.t), so de/dtilt = z ((q.t) - m (a.t)) / s;
// de/dR = -m / s; de/dr = -1.
bool torusResidualGradient(const TorusParams& t, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                           const Eigen::Vector3d& p, double& e, Eigen::Matrix<double, 7, 1>& J) {
  const Eigen::Vector3d q = p - t.c;
  const double z = q.dot(t.d);
  const Eigen::Vector3d w = q - z * t.d;
  const double rho = w.norm();
  const double m = rho - t.R;
  const double s = std::sqrt(m * m + z * z);
  e = s - t.r;
  if (!(rho > 0) || !(s > 0)) return false;
  const Eigen::Vector3d a = w / rho;
  const Eigen::Vector3d dc = -(m * a + z * t.d) / s;
  J << dc.x(), dc.y(), dc.z(), z * (q.dot(u) - m * a.dot(u)) / s, z * (q.dot(v) - m * a.dot(v)) / s, -m / s, -1.0;
  return true;
}

}  // namespace fit

namespace {

using V3 = Eigen::Vector3d;
using fit::TorusParams;
using fit::torusDistance;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The axis from the normal lines (Plücker): false when undetermined.
// q: the points in the scaled frame; d: unit axis; axis_point on it.
bool axisFromNormalLines(const std::vector<V3>& q, const std::vector<Vec3>& normals, V3& d, V3& axis_point) {
  const size_t n = q.size();
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  size_t used = 0;
  for (size_t i = 0; i < n; ++i) {
    V3 nn(normals[i].x, normals[i].y, normals[i].z);
    const double len = nn.norm();
    if (!(len > 0)) continue;
    nn /= len;
    Eigen::Matrix<double, 6, 1> row;
    row << q[i].cross(nn), nn;  // · (d, m) = (p × n)·d + n·m
    M += row * row.transpose();
    ++used;
  }
  if (used < 7) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(M);
  if (es.info() != Eigen::Success) return false;
  const Eigen::Matrix<double, 6, 1> sol = es.eigenvectors().col(0);
  d = sol.head<3>();
  const V3 m = sol.tail<3>();
  if (!(d.norm() > 1e-9)) return false;
  axis_point = d.cross(m) / d.squaredNorm();
  d.normalize();
  return true;
}

}  // namespace

std::optional<FitResult> fitTorus(const std::vector<Vec3>& pts, const std::vector<Vec3>& normals,
                                  const Primitive* axis_from) {
  const size_t n = pts.size();
  if (!normals.empty() && normals.size() != n)
    throw Error("fitTorus: normals must be empty or have one entry per point");
  if (n < 7 || normals.empty()) return std::nullopt;
  Vec3 mean{};
  for (size_t i = 0; i < n; ++i) {
    if (!finite(pts[i]) || !finite(normals[i])) return std::nullopt;
    mean += pts[i];
  }
  mean = mean / static_cast<double>(n);
  double scale = 0;
  for (const Vec3& p : pts) scale = std::max(scale, norm(p - mean));
  if (!(scale > 0)) return std::nullopt;
  std::vector<V3> q(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 v = (pts[i] - mean) / scale;
    q[i] = {v.x, v.y, v.z};
  }

  // The axis: the given primitive's axis line, or the normal lines'.
  V3 d, axis_point;
  if (axis_from) {
    const Vec3 ap = (axis_from->point - mean) / scale;
    axis_point = {ap.x, ap.y, ap.z};
    d = V3(axis_from->axis.x, axis_from->axis.y, axis_from->axis.z).normalized();
  } else if (!axisFromNormalLines(q, normals, d, axis_point)) return std::nullopt;

  // Meridian circle fit: (ρ − R)² + (z − z0)² = r²  →  ρ² + z² = 2Rρ + 2 z0 z + k.
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (size_t i = 0; i < n; ++i) {
    const V3 w = q[i] - axis_point;
    const double z = w.dot(d), rho = (w - z * d).norm();
    A.row(i) << 2 * rho, 2 * z, 1.0;
    b(i) = rho * rho + z * z;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-10);
  if (qr.rank() < 3) return std::nullopt;
  const Eigen::Vector3d x = qr.solve(b);
  const double r2 = x(2) + x(0) * x(0) + x(1) * x(1);
  if (!(r2 > 0) || !x.allFinite()) return std::nullopt;
  TorusParams t{axis_point + x(1) * d, d, x(0), std::sqrt(r2)};

  // x = (c, d, R, r); steps in 7 local parameters (perturb); damping as
  // measured (fit/lm.h, Scaled).
  auto unpack = [](const std::vector<double>& y) {
    return TorusParams{V3(y[0], y[1], y[2]), V3(y[3], y[4], y[5]), y[6], y[7]};
  };
  auto pack = [](const TorusParams& tt) {
    return std::vector<double>{tt.c.x(), tt.c.y(), tt.c.z(), tt.d.x(), tt.d.y(), tt.d.z(), tt.R, tt.r};
  };
  fit::LmProblem<7> P;
  P.cost = [&](const std::vector<double>& y) {
    const TorusParams tt = unpack(y);
    double s = 0;
    for (const auto& p : q) s += std::pow(torusDistance(tt, p), 2);
    return s;
  };
  P.normal = [&](const std::vector<double>& y, fit::LmProblem<7>::Matrix& JtJ, fit::LmProblem<7>::Vector& g) {
    // Analytic gradients (torusResidualGradient; forward differences took
    // eight distances per point). Points with no gradient are left out.
    const TorusParams tt = unpack(y);
    V3 fu, fv;
    fit::torusFrame(tt.d, fu, fv);
    Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> rhs = Eigen::Matrix<double, 7, 1>::Zero();
    Eigen::Matrix<double, 7, 1> J;
    double r0;
    for (const auto& p : q) {
      if (!fit::torusResidualGradient(tt, fu, fv, p, r0, J)) continue;
      fit::addOuterLower(N, J);
      rhs.noalias() += J * r0;
    }
    fit::mirrorLower(N);
    JtJ = N;
    g = rhs;
  };
  P.retract = [&](const std::vector<double>& y, const fit::LmProblem<7>::Vector& dx) {
    return pack(fit::perturbTorus(unpack(y), dx));
  };
  fit::LmOptions o;
  o.damping = fit::LmDamping::Scaled;
  o.max_iter = 100;
  o.rel_tol = 1e-14;
  o.step_tol = 1e-12;
  o.diag_add = 1e-15;
  t = unpack(fit::lmMinimize(P, pack(t), o));
  // R < 0: the inner (lemon) sheet of a spindle torus (r > |R|), as CAD
  // systems model domed screw heads; the distance and normal formulas hold
  // with the sign. |R| >= r with R < 0 is no surface at all.
  if (!(t.r > 0) || !(t.R > 0 || -t.R < t.r) || !t.c.allFinite() || !t.d.allFinite()) return std::nullopt;
  FitResult res;
  res.prim.type = SurfaceType::Torus;
  res.prim.point = mean + Vec3{t.c.x(), t.c.y(), t.c.z()} * scale;
  res.prim.axis = {t.d.x(), t.d.y(), t.d.z()};
  res.prim.radius = t.R * scale;
  res.prim.radius2 = t.r * scale;
  if (!finite(res.prim.point) || !std::isfinite(res.prim.radius) || !std::isfinite(res.prim.radius2))
    return std::nullopt;
  double s = 0, mx = 0;
  for (const auto& p : q) {
    const double dd = std::abs(torusDistance(t, p)) * scale;
    s += dd * dd;
    mx = std::max(mx, dd);
  }
  res.rms = std::sqrt(s / n);
  res.max_dev = mx;
  return res;
}

}  // namespace cadseg
