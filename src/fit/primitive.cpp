// Analytic primitives shared by every stage (src/fit, beyond the paper): names, point-to-surface
// distance, surface normal, and fit evaluation (segmentation.h, fit.h).
#include <algorithm>
#include <cmath>
#include <string_view>

#include "cadseg/fit.h"
#include "cadseg/segmentation.h"
#include "fit/basis.h"

namespace cadseg {

const char* toString(SurfaceType t) {
  switch (t) {
    case SurfaceType::Plane: return "plane";
    case SurfaceType::Cylinder: return "cylinder";
    case SurfaceType::Cone: return "cone";
    case SurfaceType::Sphere: return "sphere";
    case SurfaceType::Torus: return "torus";
    case SurfaceType::Freeform: return "freeform";
  }
  return "freeform";
}

std::optional<SurfaceType> parseSurfaceType(std::string_view s) {
  for (SurfaceType t : {SurfaceType::Plane, SurfaceType::Cylinder, SurfaceType::Cone, SurfaceType::Sphere,
                        SurfaceType::Torus, SurfaceType::Freeform})
    if (s == toString(t)) return t;
  return std::nullopt;
}

namespace {
// Any unit vector perpendicular to the unit vector a.
Vec3 anyPerpendicular(const Vec3& a) { return fit::perpendicularPair(a).e1; }
}  // namespace

double distanceTo(const Primitive& prim, const Vec3& p) {
  const Vec3 v = p - prim.point;
  switch (prim.type) {
    case SurfaceType::Plane: return std::fabs(dot(prim.axis, p) - prim.offset);
    case SurfaceType::Cylinder: {
      const double h = dot(v, prim.axis);
      return std::fabs(norm(v - prim.axis * h) - prim.radius);
    }
    case SurfaceType::Cone: {
      // Single nappe from the apex along axis; work in the (h, d) half plane.
      const double h = dot(v, prim.axis);
      const double d = norm(v - prim.axis * h);
      const double c = std::cos(prim.angle), s = std::sin(prim.angle);
      if (h * c + d * s < 0) return norm(v);  // behind the apex
      return std::fabs(-h * s + d * c);
    }
    case SurfaceType::Sphere: return std::fabs(norm(v) - prim.radius);
    case SurfaceType::Torus: {
      const double h = dot(v, prim.axis);
      const double d = norm(v - prim.axis * h);
      return std::fabs(std::hypot(d - prim.radius, h) - prim.radius2);
    }
    case SurfaceType::Freeform: break;
  }
  return 0.0;
}

Vec3 normalAt(const Primitive& prim, const Vec3& p) {
  const Vec3 v = p - prim.point;
  switch (prim.type) {
    case SurfaceType::Plane: return normalized(prim.axis);
    case SurfaceType::Cylinder: {
      const Vec3 r = v - prim.axis * dot(v, prim.axis);
      const Vec3 n = normalized(r);
      return norm2(n) > 0 ? n : anyPerpendicular(prim.axis);
    }
    case SurfaceType::Cone: {
      const double h = dot(v, prim.axis);
      Vec3 r = normalized(v - prim.axis * h);
      if (norm2(r) == 0) r = anyPerpendicular(prim.axis);
      // Normal in the (axis, r) plane, perpendicular to the generator.
      return normalized(r * std::cos(prim.angle) - prim.axis * std::sin(prim.angle));
    }
    case SurfaceType::Sphere: {
      const Vec3 n = normalized(v);
      return norm2(n) > 0 ? n : Vec3{0, 0, 1};
    }
    case SurfaceType::Torus: {
      const double h = dot(v, prim.axis);
      Vec3 r = normalized(v - prim.axis * h);
      if (norm2(r) == 0) r = anyPerpendicular(prim.axis);
      const Vec3 tube_centre = prim.point + r * prim.radius;
      const Vec3 n = normalized(p - tube_centre);
      return norm2(n) > 0 ? n : r;
    }
    case SurfaceType::Freeform: break;
  }
  return {};
}

FitResult evaluateFit(const Primitive& prim, const std::vector<Vec3>& pts) {
  FitResult r;
  r.prim = prim;
  double s = 0;
  for (const Vec3& p : pts) {
    const double d = distanceTo(prim, p);
    s += d * d;
    r.max_dev = std::max(r.max_dev, d);
  }
  r.rms = pts.empty() ? 0.0 : std::sqrt(s / double(pts.size()));
  return r;
}

}  // namespace cadseg
