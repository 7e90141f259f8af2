// Least-squares fits of planes, cylinders and cones (src/fit; paper §4 uses them to
// give each sparse region its parameters; fit.h). Sphere and torus fits
// live in fit_sphere.cpp / fit_torus.cpp.
//
// Cylinder and cone: an initial axis from the normals (Gauss map: the
// normals of a cylinder lie on a great circle, those of a cone on a small
// circle, so the axis is the normal of the plane through them), a circle fit
// of the points projected along it, then Levenberg–Marquardt on the true
// geometric distances. The cone is parametrised by a point on the axis near
// the data, the radius there and the slope tan(half-angle), so that a cone of
// nearly zero half-angle stays well conditioned. Every result is checked for
// finiteness; std::nullopt when undetermined.
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "cadseg/fit.h"
#include "fit/basis.h"
#include "fit/covariance.h"
#include "fit/lm.h"
#include "fit/subsample.h"

namespace cadseg {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Primitive& p) {
  return finite(p.point) && finite(p.axis) && std::isfinite(p.radius) && std::isfinite(p.radius2) &&
         std::isfinite(p.angle) && std::isfinite(p.offset);
}

Vec3 centroid(const std::vector<Vec3>& pts) {
  Vec3 c{};
  for (const Vec3& p : pts) c += p;
  return c / double(pts.size());
}

void basis(const Vec3& a, Vec3& e1, Vec3& e2) {
  const fit::PerpendicularPair b = fit::perpendicularPair(a);
  e1 = b.e1;
  e2 = b.e2;
}

// Kasa circle fit of 2-D points; false if degenerate.
bool fitCircle2(const std::vector<double>& u, const std::vector<double>& v, double& cu, double& cv, double& r) {
  const size_t n = u.size();
  if (n < 3) return false;
  double mu = 0, mv = 0;
  for (size_t i = 0; i < n; ++i) mu += u[i], mv += v[i];
  mu /= double(n), mv /= double(n);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const double x = u[i] - mu, y = v[i] - mv;
    const Eigen::Vector3d row(x, y, 1.0);
    A += row * row.transpose();
    b += row * (x * x + y * y);
  }
  Eigen::Vector3d s = A.ldlt().solve(b);
  if (!s.allFinite()) return false;
  cu = mu + s(0) / 2, cv = mv + s(1) / 2;
  const double r2 = s(2) + s(0) * s(0) / 4 + s(1) * s(1) / 4;
  if (!(r2 > 0) || !std::isfinite(r2)) return false;
  r = std::sqrt(r2);
  return true;
}

// Initial axis candidates: hint, normals' Gauss-map plane, else the three
// principal directions of the points.
std::vector<Vec3> axisCandidates(const std::vector<Vec3>& pts, const std::vector<Vec3>& normals, const Vec3& hint,
                                 bool centre_normals) {
  std::vector<Vec3> c;
  if (norm2(hint) > 0) c.push_back(normalized(hint));
  if (normals.size() == pts.size() && normals.size() >= 3) {
    // The normal of the normals' Gauss-circle plane (through the origin for
    // a cylinder's great circle, through their mean for a cone's).
    const Vec3 a = fit::eigenSorted(fit::covariance(normals, centre_normals)).vector[0];
    if (norm2(a) > 0) c.push_back(a);
  }
  if (c.empty()) {
    const fit::Eigen3 es = fit::eigenSorted(fit::covariance(pts, true));
    for (int k = 0; k < 3; ++k) c.push_back(es.vector[k]);
  }
  return c;
}

// The points projected on the plane through c0 across axis a0 (frame
// e1, e2) and the circle fitted there (centre cu, cv; radius r): the start
// of the cylinder and cone fits. nullopt when no circle fits.
struct CrossSection {
  Vec3 e1, e2;
  double cu, cv, r;
};
std::optional<CrossSection> crossSection(const std::vector<Vec3>& pts, const Vec3& c0, const Vec3& a0) {
  CrossSection cs;
  basis(a0, cs.e1, cs.e2);
  std::vector<double> u(pts.size()), v(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) u[i] = dot(pts[i] - c0, cs.e1), v[i] = dot(pts[i] - c0, cs.e2);
  if (!fitCircle2(u, v, cs.cu, cs.cv, cs.r)) return std::nullopt;
  return cs;
}

// One axis candidate's fit and the scale of its "exact already" test.
struct AxisFit {
  FitResult fit;
  double scale;
};

// The best fit over the axis candidates, taken in order; stops at the first
// exact one (rms <= 1e-9 (1 + scale)). With more than one thread the
// candidates are fitted at once and the same sequential rule picks among
// the results (each candidate's fit is independent of the others).
template <class TryAxis>
std::optional<FitResult> bestOverAxes(const std::vector<Vec3>& cands, TryAxis&& tryAxis) {
  std::optional<FitResult> best;
  auto take = [&](const std::optional<AxisFit>& f) {
    if (!f) return false;
    if (!best || f->fit.rms < best->rms) best = f->fit;
    return best->rms <= 1e-9 * (1.0 + f->scale);  // exact already
  };
  if (cands.size() > 1 && tbb::this_task_arena::max_concurrency() > 1) {
    std::vector<std::optional<AxisFit>> fits(cands.size());
    tbb::parallel_for(size_t(0), cands.size(), [&](size_t i) { fits[i] = tryAxis(cands[i]); });
    for (const auto& f : fits)
      if (take(f)) break;
  } else {
    for (const Vec3& a0 : cands)
      if (take(tryAxis(a0))) break;
  }
  return best;
}

// The Levenberg-Marquardt options of the cylinder and cone fits: residual
// round-off e = 1e-14 of the coordinates' magnitude (fit/lm.h: below it
// exact data, vertices on the surface, would wander on noise to max_iter).
fit::LmOptions roundOffStop(const std::vector<Vec3>& pts) {
  double mag = 0;
  for (const Vec3& p : pts) mag = std::max(mag, std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}));
  fit::LmOptions o;
  const double e = 1e-14 * mag, m = double(pts.size());
  o.abs_cost = m * e * e;
  o.noise_decrease = 2 * std::sqrt(m) * e;
  return o;
}

// Axis a0 perturbed by (x0, x1) in its tangent plane.
Vec3 perturbedAxis(const Vec3& a0, const Vec3& e1, const Vec3& e2, double x0, double x1) {
  return normalized(a0 + e1 * x0 + e2 * x1);
}

// Height h = d.a of d along the axis a, distance rho from it, radial unit u.
struct Radial {
  double h, rho;
  Vec3 u;
};
Radial radial(const Vec3& d, const Vec3& a) {
  const double h = dot(d, a);
  const Vec3 w = d - a * h;
  const double rho = norm(w);
  return {h, rho, rho > 0 ? w / rho : Vec3{}};
}

// J^T J and J^T r over the points q (d = q - c), one Jacobian row and
// residual per point from row(d, h, rho, u, J) (returns r); points on the
// axis (no radial direction) are left out.
template <int N, class Row>
void accumulateNormal(const std::vector<Vec3>& pts, const Vec3& c, const Vec3& a, Eigen::Matrix<double, N, N>& JtJ,
                      Eigen::Matrix<double, N, 1>& g, Row&& row) {
  JtJ.setZero();
  g.setZero();
  Eigen::Matrix<double, N, 1> J;
  for (const Vec3& q : pts) {
    const Vec3 d = q - c;
    const auto [h, rho, u] = radial(d, a);
    if (!(rho > 0)) continue;
    const double r = row(d, h, rho, u, J);
    fit::addOuterLower(JtJ, J);
    g.noalias() += J * r;
  }
  fit::mirrorLower(JtJ);
}

// The axis a = (A0 + B1 p0 + B2 p1) / |.|, its derivatives along p0 and
// p1, and the centre c = C0 + B1 p2 + B2 p3: the Jacobians' local frame.
struct LocalAxis {
  Vec3 a, da0, da1, c;
};
LocalAxis localAxis(const Vec3& A0, const Vec3& B1, const Vec3& B2, const Vec3& C0, const std::vector<double>& p) {
  const Vec3 v = A0 + B1 * p[0] + B2 * p[1];
  const double inv = 1.0 / norm(v);
  const Vec3 a = v * inv;
  return {a, (B1 - a * dot(a, B1)) * inv, (B2 - a * dot(a, B2)) * inv, C0 + B1 * p[2] + B2 * p[3]};
}

}  // namespace

std::optional<FitResult> fitPlane(const std::vector<Vec3>& pts, const std::vector<double>& w) {
  if (pts.size() < 3) return std::nullopt;
  const bool weighted = w.size() == pts.size();
  const fit::Covariance cv = fit::covariance(pts, true, weighted ? w : std::vector<double>{});
  if (!(cv.weight > 0)) return std::nullopt;
  const fit::Eigen3 es = fit::eigenSorted(cv);
  // Undetermined when the points are (nearly) collinear.
  if (!(es.value[1] > 1e-12 * es.value[2])) return std::nullopt;
  const Vec3 m = cv.mean;
  Primitive p;
  p.type = SurfaceType::Plane;
  p.axis = normalized(es.vector[0]);
  p.offset = dot(p.axis, m);
  p.point = m;
  if (!finite(p) || norm2(p.axis) == 0) return std::nullopt;
  return evaluateFit(p, pts);
}

std::optional<FitResult> fitCylinder(const std::vector<Vec3>& pts_in, const std::vector<Vec3>& normals_in,
                                     const Vec3& axis_hint, size_t max_points) {
  if (pts_in.size() < 5) return std::nullopt;
  std::vector<Vec3> pts, normals;
  fit::subsample(pts_in, normals_in, std::max<size_t>(max_points, 6), pts, normals);
  const Vec3 c0 = centroid(pts);
  const fit::LmOptions stop = roundOffStop(pts);
  std::optional<FitResult> best;
  auto tryAxis = [&](const Vec3& a0) -> std::optional<AxisFit> {
    const std::optional<CrossSection> section = crossSection(pts, c0, a0);
    if (!section) return std::nullopt;
    const auto& [e1, e2, cu, cv, r] = *section;
    // x = [axis tilt (2), centre offset in the e1/e2 plane (2), radius];
    // residual |d - a (d.a)| - R with d = p - c. Analytic Jacobian (one
    // pass over the points per step; forward differences took six).
    Vec3 A0 = a0, B1 = e1, B2 = e2, C0 = c0 + e1 * cu + e2 * cv;
    fit::LmProblem<5> P;
    P.cost = [&](const std::vector<double>& p) {
      const Vec3 a = perturbedAxis(A0, B1, B2, p[0], p[1]);
      const Vec3 c = C0 + B1 * p[2] + B2 * p[3];
      double s = 0;
      for (const Vec3& q : pts) {
        const Vec3 d = q - c;
        const double res = norm(d - a * dot(d, a)) - p[4];
        s += res * res;
      }
      return s;
    };
    P.normal = [&](const std::vector<double>& p, fit::LmProblem<5>::Matrix& JtJ, fit::LmProblem<5>::Vector& g) {
      const LocalAxis L = localAxis(A0, B1, B2, C0, p);
      const Vec3 a = L.a, da0 = L.da0, da1 = L.da1, c = L.c;  // named: lambdas capture no structured bindings (C++17)
      // d rho = u . dw with dw/da[t] = -t h - a (t.d), dw/dc[t] = -t + a (a.t)
      // and u . a = 0.
      accumulateNormal<5>(pts, c, a, JtJ, g, [&](const Vec3&, double h, double rho, const Vec3& u, auto& J) {
        J << -h * dot(u, da0), -h * dot(u, da1), -dot(u, B1), -dot(u, B2), -1.0;
        return rho - p[4];
      });
    };
    P.rebase = [&](const std::vector<double>& p) {
      const Vec3 a = perturbedAxis(A0, B1, B2, p[0], p[1]);
      C0 = C0 + B1 * p[2] + B2 * p[3];
      A0 = a;
      basis(A0, B1, B2);
      return std::vector<double>{0, 0, 0, 0, p[4]};
    };
    const std::vector<double> x = fit::lmMinimize(P, {0, 0, 0, 0, r}, stop);
    Primitive pr;
    pr.type = SurfaceType::Cylinder;
    pr.axis = perturbedAxis(A0, B1, B2, x[0], x[1]);
    const Vec3 c = C0 + B1 * x[2] + B2 * x[3];
    // Axis point: the foot of the data centroid on the axis.
    pr.point = c + pr.axis * dot(c0 - c, pr.axis);
    pr.radius = std::fabs(x[4]);
    if (!finite(pr) || norm2(pr.axis) == 0 || !(pr.radius > 0)) return std::nullopt;
    return AxisFit{evaluateFit(pr, pts_in), pr.radius};
  };
  best = bestOverAxes(axisCandidates(pts, normals, axis_hint, false), tryAxis);
  return best;
}

std::optional<FitResult> fitCone(const std::vector<Vec3>& pts_in, const std::vector<Vec3>& normals_in,
                                 const Vec3& axis_hint, size_t max_points) {
  if (pts_in.size() < 6) return std::nullopt;
  std::vector<Vec3> pts, normals;
  fit::subsample(pts_in, normals_in, std::max<size_t>(max_points, 6), pts, normals);
  const Vec3 c0 = centroid(pts);
  const fit::LmOptions stop = roundOffStop(pts);
  std::optional<FitResult> best;
  auto tryAxis = [&](const Vec3& a0) -> std::optional<AxisFit> {
    const std::optional<CrossSection> section = crossSection(pts, c0, a0);
    if (!section) return std::nullopt;
    const auto& [e1, e2, cu, cv, r] = *section;
    Vec3 C0 = c0 + e1 * cu + e2 * cv;
    // Linear fit of radial distance d against height h: d = r0 + t h.
    double sh = 0, sd = 0, shh = 0, shd = 0;
    const double n = double(pts.size());
    for (const Vec3& p : pts) {
      const Vec3 d = p - C0;
      const double h = dot(d, a0);
      const double rd = norm(d - a0 * h);
      sh += h, sd += rd, shh += h * h, shd += h * rd;
    }
    const double den = n * shh - sh * sh;
    double t = den > 1e-300 ? (n * shd - sh * sd) / den : 0.0;
    double r0 = (sd - t * sh) / n;
    if (!std::isfinite(t) || !std::isfinite(r0)) t = 0, r0 = r;
    Vec3 A0 = a0, B1 = e1, B2 = e2;
    // x = [axis tilt (2), centre offset (2), radius at centre r0, slope t];
    // residual (|d - a h| - (r0 + t h)) cos(atan t), h = d.a, d = p - c.
    // Analytic Jacobian, as the cylinder's.
    fit::LmProblem<6> P;
    P.cost = [&](const std::vector<double>& p) {
      const Vec3 a = perturbedAxis(A0, B1, B2, p[0], p[1]);
      const Vec3 c = C0 + B1 * p[2] + B2 * p[3];
      const double cs = 1.0 / std::sqrt(1.0 + p[5] * p[5]);
      double s = 0;
      for (const Vec3& q : pts) {
        const Vec3 d = q - c;
        const double h = dot(d, a);
        const double res = (norm(d - a * h) - (p[4] + p[5] * h)) * cs;
        s += res * res;
      }
      return s;
    };
    P.normal = [&](const std::vector<double>& p, fit::LmProblem<6>::Matrix& JtJ, fit::LmProblem<6>::Vector& g) {
      const LocalAxis L = localAxis(A0, B1, B2, C0, p);
      const Vec3 a = L.a, da0 = L.da0, da1 = L.da1, c = L.c;  // named: lambdas capture no structured bindings (C++17)
      const double tt = p[5], cs = 1.0 / std::sqrt(1.0 + tt * tt), cs3 = cs * cs * cs;
      accumulateNormal<6>(pts, c, a, JtJ, g, [&](const Vec3& d, double h, double rho, const Vec3& u, auto& J) {
        const double e = rho - (p[4] + tt * h);
        // d e = d rho - t dh; dh/da[s] = s.d, dh/dc[s] = -a.s.
        // (u . a = 0; a . B1, a . B2 vanish only at zero tilt, so they stay.)
        auto de_da = [&](const Vec3& s) { return -h * dot(u, s) - tt * dot(s, d); };
        auto de_dc = [&](const Vec3& s) { return -dot(u, s) + tt * dot(a, s); };
        J << de_da(da0) * cs, de_da(da1) * cs, de_dc(B1) * cs, de_dc(B2) * cs, -cs, -h * cs - e * tt * cs3;
        return e * cs;
      });
    };
    P.rebase = [&](const std::vector<double>& p) {
      A0 = perturbedAxis(A0, B1, B2, p[0], p[1]);
      C0 = C0 + B1 * p[2] + B2 * p[3];
      basis(A0, B1, B2);
      return std::vector<double>{0, 0, 0, 0, p[4], p[5]};
    };
    const std::vector<double> x = fit::lmMinimize(P, {0, 0, 0, 0, r0, t}, stop);
    const Vec3 a = perturbedAxis(A0, B1, B2, x[0], x[1]);
    const Vec3 c = C0 + B1 * x[2] + B2 * x[3];
    const double r0f = x[4], tf = x[5];
    // A cone needs a real slope; a zero slope is a cylinder (undetermined apex).
    if (!(std::fabs(tf) > 1e-9) || !std::isfinite(tf) || !std::isfinite(r0f)) return std::nullopt;
    Primitive pr;
    pr.type = SurfaceType::Cone;
    pr.point = c - a * (r0f / tf);
    pr.axis = tf > 0 ? a : -a;
    pr.angle = std::atan(std::fabs(tf));
    if (!finite(pr) || norm2(pr.axis) == 0) return std::nullopt;
    return AxisFit{evaluateFit(pr, pts_in), r};
  };
  best = bestOverAxes(axisCandidates(pts, normals, axis_hint, true), tryAxis);
  return best;
}

}  // namespace cadseg
