// Private (src/fit): the torus of fitTorus in its local parameters, for the
// fit and its tests. Units: the fit's scaled frame (any length unit works).
#pragma once
#include <Eigen/Dense>

namespace cadseg::fit {

struct TorusParams {
  Eigen::Vector3d c, d;  // centre, unit axis
  double R, r;           // major radius (negative: a spindle torus's inner sheet), minor radius
};

// Signed distance of p from the torus: sqrt((rho - R)² + z²) - r (sqrt, not
// hypot: the fit evaluates it per point and iteration, and hypot was a
// third of a torus fit; squares of mesh coordinates cannot overflow).
double torusDistance(const TorusParams& t, const Eigen::Vector3d& p);

// The frame (u, v) across the unit axis d in which the axis tilts.
void torusFrame(const Eigen::Vector3d& d, Eigen::Vector3d& u, Eigen::Vector3d& v);

// t moved by the 7 local parameters x: centre offset (3), axis tilt along
// u and v (2), dR, dr.
TorusParams perturbTorus(const TorusParams& t, const Eigen::Matrix<double, 7, 1>& x);

// The residual e = torusDistance(t, p) and its gradient J in perturbTorus's
// parameters at x = 0 ((u, v) = torusFrame(t.d)). False, J untouched, on
// the axis or the core circle, where e has no gradient.
bool torusResidualGradient(const TorusParams& t, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                           const Eigen::Vector3d& p, double& e, Eigen::Matrix<double, 7, 1>& J);

}  // namespace cadseg::fit
