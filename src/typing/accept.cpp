// Acceptance tests of the typing passes (beyond the paper): fit
// tolerances, facet normals, facet spans, coaxiality.
#include "typing/accept.h"

#include "fit/basis.h"

#include <algorithm>
#include <cmath>

namespace cadseg::typing {

bool accepts(const FitResult& f, double tol, const TypingParams& p) {
  return std::isfinite(f.rms) && f.rms <= tol && f.max_dev <= p.max_dev_factor * tol;
}

bool planeNormalsAgree(const FaceMetrics& fm, const std::vector<uint32_t>& faces, const Vec3& n, double max_deg) {
  const double c = std::cos(max_deg * M_PI / 180.0);
  for (uint32_t f : faces) {
    const Vec3& fn = fm.normal[f];
    if (norm2(fn) == 0) continue;  // zero-area faces have no normal
    if (std::fabs(dot(fn, n)) < c) return false;
  }
  return true;
}

double offPlaneAreaShare(const FaceMetrics& fm, const std::vector<uint32_t>& faces, const Vec3& n, double max_deg) {
  const double c = std::cos(max_deg * M_PI / 180.0);
  double off = 0, all = 0;
  for (uint32_t f : faces) {
    all += fm.area[f];
    if (std::fabs(dot(fm.normal[f], n)) < c) off += fm.area[f];
  }
  return all > 0 ? off / all : 0.0;
}

double maxFacetSpan(const Mesh& m, const std::vector<uint32_t>& faces, const Primitive& pr) {
  if (pr.type != SurfaceType::Cylinder && pr.type != SurfaceType::Cone) return 0;
  const auto [e1, e2] = fit::perpendicularPair(normalized(pr.axis));
  double worst = 0;
  for (uint32_t f : faces) {
    double th[3], rho[3], far = 0;
    for (int c = 0; c < 3; ++c) {
      const Vec3 v = m.corner(f, c) - pr.point;
      const double x = dot(v, e1), y = dot(v, e2);
      th[c] = std::atan2(y, x);
      rho[c] = std::hypot(x, y);
      far = std::max(far, rho[c]);
    }
    // A corner on the axis (a cone's apex: there to float noise) has no
    // angle around it. Not a tuning knob: the other corners of an apex
    // facet lie a whole row out.
    constexpr double kOnAxis = 1e-3;  // of the facet's farthest corner's distance
    const double near = kOnAxis * far;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        if (rho[i] <= near || rho[j] <= near) continue;
        double d = std::fabs(th[i] - th[j]);
        if (d > M_PI) d = 2 * M_PI - d;
        worst = std::max(worst, d);
      }
  }
  return worst * 180.0 / M_PI;
}

// Vertices alone can lie on a wrong surface (both rims of a closed cylinder
// lie on one sphere); facets of the right surface deviate only by their
// chord angle.
double meanNormalDeviation(const FaceMetrics& fm, const std::vector<uint32_t>& faces, const Primitive& pr) {
  double wsum = 0, asum = 0;
  for (uint32_t f : faces) {
    const double a = fm.area[f];
    if (a <= 0) continue;
    const double c = std::min(1.0, std::fabs(dot(fm.normal[f], normalAt(pr, fm.centroid(f)))));
    wsum += a * std::acos(c);
    asum += a;
  }
  return asum > 0 ? wsum / asum * 180.0 / M_PI : 0.0;
}

double faceNormalDeg(const FaceMetrics& fm, uint32_t f, const Primitive& pr) {
  const double c = std::fabs(dot(fm.normal[f], normalAt(pr, fm.centroid(f))));
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

bool rowLike(const Primitive& q) { return q.type == SurfaceType::Cone || q.type == SurfaceType::Torus; }

bool coaxial(const Primitive& a, const Primitive& b, const TypingParams& p) {
  auto axial = [](const Primitive& q) {
    return q.type == SurfaceType::Cylinder || q.type == SurfaceType::Cone || q.type == SurfaceType::Torus;
  };
  if (!axial(a) || !axial(b)) return false;
  const Vec3 da = normalized(a.axis), db = normalized(b.axis);
  if (std::fabs(dot(da, db)) < std::cos(p.coaxial_deg * M_PI / 180.0)) return false;
  const Vec3 v = b.point - a.point;
  return norm(v - da * dot(v, da)) < p.coaxial_dist;
}

}  // namespace cadseg::typing
