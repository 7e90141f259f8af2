// B-rep export, beyond the paper: boundary vertices moved onto the surfaces
// they lie between (a point on two surfaces: their intersection curve; a
// corner: the point common to three).
#include <Eigen/Dense>

#include <cmath>

#include "brep/internal.h"

namespace cadseg::brep {

double signedDistance(const Primitive& prim, const Vec3& p, Vec3* grad) {
  const Vec3 v = p - prim.point;
  *grad = normalAt(prim, p);  // the gradient of each expression below
  switch (prim.type) {
    case SurfaceType::Plane: return dot(prim.axis, p) - prim.offset;
    case SurfaceType::Cylinder: return norm(v - prim.axis * dot(v, prim.axis)) - prim.radius;
    case SurfaceType::Cone: {
      const double h = dot(v, prim.axis), d = norm(v - prim.axis * h);
      return -h * std::sin(prim.angle) + d * std::cos(prim.angle);
    }
    case SurfaceType::Sphere: return norm(v) - prim.radius;
    case SurfaceType::Torus: {
      const double h = dot(v, prim.axis), d = norm(v - prim.axis * h);
      return std::hypot(d - prim.radius, h) - prim.radius2;
    }
    case SurfaceType::Freeform: break;
  }
  *grad = {};
  return 0;
}

// Minimum-norm step onto the linearised constraints n_i . dx = -s_i, with a
// Tikhonov term so that near-parallel normals (tangent joins) do not blow up.
Vec3 projectOnto(const std::vector<const Primitive*>& prims, const Vec3& p0, int iterations, double damping) {
  const int k = int(prims.size());
  if (k == 0) return p0;
  Vec3 p = p0;
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd n(k, 3);
    Eigen::VectorXd s(k);
    double worst = 0;
    for (int i = 0; i < k; ++i) {
      Vec3 g;
      s(i) = signedDistance(*prims[i], p, &g);
      n.row(i) << g.x, g.y, g.z;
      worst = std::max(worst, std::fabs(s(i)));
    }
    if (worst < 1e-13 * (1 + norm(p))) break;
    Eigen::MatrixXd a = n * n.transpose();
    a.diagonal().array() += damping;
    const Eigen::VectorXd lambda = a.ldlt().solve(-s);
    const Eigen::Vector3d dx = n.transpose() * lambda;
    if (!dx.allFinite()) break;
    p += Vec3{dx(0), dx(1), dx(2)};
  }
  return p;
}

}  // namespace cadseg::brep
