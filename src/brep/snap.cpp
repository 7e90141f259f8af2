// B-rep export, beyond the paper: `--snap` (issue 16, deliver item 3).
// Fitted parameters snapped to design intent where the mesh allows it: a
// radius or a cone's half-angle to the roundest value within the precision
// the mesh carries for it, and coaxial cylinders onto one common axis.
//
// The precision of a region (input units) is the fit's residual: the
// largest distance of the region's vertices to its fitted surface (vertices
// of a CAD tessellation lie on the designed surface, so the designed value
// is within about that of the fit), plus the float32 rounding of the
// coordinates (what an STL holds). For a half-angle it is that precision
// over the region's extent along the generator (an angle); for an axis, that
// precision in offset and over the region's axial extent in direction.
// "Roundest": the nearest multiple of the coarsest step among 5, 2.5 and 1
// times a power of ten that is within the precision. A snap is made only
// where that is design intent and the mesh agrees: the step is at least
// 1e-3 of the value (three or four significant digits: 14.025, 3.175; finer values
// are left as fitted), and the RMS distance of the region's vertices to the
// snapped surface is at most twice the fit's (plus the float32 rounding).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct RegionView {
  std::vector<Vec3> verts;  // the region's vertices, each once
  double precision = 0;     // input units
  double rms = 0;           // of the vertices to the fit
  double floor = 0;         // float32 rounding of the coordinates
  Vec3 centroid{};
};

double rmsDistance(const Primitive& prim, const std::vector<Vec3>& verts) {
  double s = 0;
  for (const Vec3& v : verts) s += distanceTo(prim, v) * distanceTo(prim, v);
  return verts.empty() ? 0 : std::sqrt(s / double(verts.size()));
}

RegionView view(const Mesh& mesh, const std::vector<uint32_t>& faces, const Primitive& prim) {
  RegionView rv;
  std::vector<uint32_t> ids;
  for (uint32_t f : faces) ids.insert(ids.end(), mesh.triangles[f].begin(), mesh.triangles[f].end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  double big = 0;
  for (uint32_t v : ids) {
    const Vec3& p = mesh.positions[v];
    rv.verts.push_back(p);
    rv.centroid += p;
    rv.precision = std::max(rv.precision, distanceTo(prim, p));
    big = std::max({big, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  }
  if (!ids.empty()) rv.centroid = rv.centroid / double(ids.size());
  rv.floor = big * std::ldexp(1.0, -23);
  rv.precision += rv.floor;
  rv.rms = rmsDistance(prim, rv.verts);
  return rv;
}

// Extent of the vertices along the axis through `point`.
double axialExtent(const Vec3& point, const Vec3& axis, const std::vector<Vec3>& verts) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Vec3& v : verts) {
    const double h = dot(v - point, axis);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  return verts.empty() ? 0 : hi - lo;
}

// Distance of p to the line through q along unit d.
double lineDistance(const Vec3& p, const Vec3& q, const Vec3& d) {
  const Vec3 v = p - q;
  return norm(v - d * dot(v, d));
}

class Snapper {
 public:
  Snapper(const std::vector<RegionView>& views, std::vector<Primitive>* prim, std::vector<BrepSnap>* out)
      : views_(views), prim_(*prim), out_(*out) {}

  // Sets one parameter through `set` (on a copy) when the snapped surface
  // fits the region's vertices about as well as the fit; records the snap.
  template <class Set>
  void apply(int32_t l, const char* param, double before, double after, double tol, Set set) {
    if (after == before) return;
    Primitive p = prim_[l];
    set(&p);
    if (rmsDistance(p, views_[l].verts) > 2 * views_[l].rms + views_[l].floor) return;
    prim_[l] = p;
    out_.push_back({l, param, before, after, tol, -1});
  }

  void radius(int32_t l) {
    const double tol = views_[l].precision;
    Primitive& p = prim_[l];
    switch (p.type) {
      case SurfaceType::Cylinder:
      case SurfaceType::Sphere:
        apply(l, "radius", p.radius, roundestValue(p.radius, tol), tol, [&](Primitive* q) { q->radius = roundestValue(p.radius, tol); });
        break;
      case SurfaceType::Torus:
        if (p.radius > 0)
          apply(l, "major_radius", p.radius, roundestValue(p.radius, tol), tol,
                [&](Primitive* q) { q->radius = roundestValue(p.radius, tol); });
        apply(l, "minor_radius", p.radius2, roundestValue(p.radius2, tol), tol,
              [&](Primitive* q) { q->radius2 = roundestValue(p.radius2, tol); });
        break;
      default: break;
    }
  }

  // The half-angle, the cone kept through the region's centroid height at
  // the radius it had there (the apex moves along the axis).
  void halfAngle(int32_t l) {
    const Primitive p = prim_[l];
    const RegionView& rv = views_[l];
    double lo = INFINITY, hi = 0;
    for (const Vec3& v : rv.verts) {
      lo = std::min(lo, norm(v - p.point));
      hi = std::max(hi, norm(v - p.point));
    }
    if (!(hi > lo)) return;
    const double tol_deg = std::atan(rv.precision / (hi - lo)) * 180 / kPi;
    const double before = p.angle * 180 / kPi, after = roundestValue(before, tol_deg);
    if (!(after > 0 && after < 90)) return;
    const double hm = dot(rv.centroid - p.point, p.axis), rm = hm * std::tan(p.angle);
    const double a = after * kPi / 180;
    apply(l, "half_angle_deg", before, after, tol_deg, [&](Primitive* q) {
      q->angle = a;
      q->point = p.point + p.axis * (hm - rm / std::tan(a));
    });
  }

  // Cylinders whose axes agree within both regions' precision (offset, and
  // direction over the longer axial extent) go onto one axis: the weighted
  // mean direction and position (weights: axial extent over the fit's
  // variance).
  void coaxial(const std::vector<int32_t>& cyl) {
    const size_t n = cyl.size();
    std::vector<Vec3> foot(n);  // each axis's point nearest its region's centroid
    std::vector<double> len(n);
    for (size_t i = 0; i < n; ++i) {
      const Primitive& p = prim_[cyl[i]];
      foot[i] = p.point + p.axis * dot(views_[cyl[i]].centroid - p.point, p.axis);
      len[i] = axialExtent(p.point, p.axis, views_[cyl[i]].verts);
    }
    std::vector<size_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        const Primitive &a = prim_[cyl[i]], &b = prim_[cyl[j]];
        const double tol = views_[cyl[i]].precision + views_[cyl[j]].precision;
        const double sin_ab = norm(cross(a.axis, b.axis));
        if (sin_ab * std::max(len[i], len[j]) > tol) continue;
        if (lineDistance(foot[j], a.point, a.axis) > tol || lineDistance(foot[i], b.point, b.axis) > tol) continue;
        parent[root(j)] = root(i);
      }
    for (size_t g = 0; g < n; ++g) {
      std::vector<size_t> members;
      for (size_t i = 0; i < n; ++i)
        if (root(i) == g) members.push_back(i);
      if (members.size() >= 2) shareAxis(cyl, members, foot, len);
    }
  }

 private:
  void shareAxis(const std::vector<int32_t>& cyl, const std::vector<size_t>& members, const std::vector<Vec3>& foot,
                 const std::vector<double>& len) {
    // Weights: axial extent over the fit's variance, so a region fitted
    // better keeps its axis and the others come to it.
    std::vector<double> wt(cyl.size(), 0);
    for (size_t i : members) {
      const RegionView& rv = views_[cyl[i]];
      wt[i] = len[i] / (rv.rms * rv.rms + rv.floor * rv.floor);
    }
    const Vec3 d0 = prim_[cyl[members[0]]].axis;
    Vec3 d{};
    double w = 0;
    for (size_t i : members) {
      const Vec3 a = prim_[cyl[i]].axis;
      d += a * (dot(a, d0) < 0 ? -wt[i] : wt[i]);
      w += wt[i];
    }
    if (!(w > 0) || !std::isfinite(w) || norm(d) == 0) return;
    d = normalized(d);
    Vec3 q{};
    for (size_t i : members) q += (foot[i] - d * dot(foot[i], d)) * wt[i];
    q = q / w;
    const int32_t first = cyl[members[0]];
    for (size_t i : members) {
      const int32_t l = cyl[i];
      const Primitive p = prim_[l];
      const Vec3 axis = dot(p.axis, d) < 0 ? d * -1.0 : d;
      const Vec3 point = q + d * dot(foot[i], d);
      const double offset = lineDistance(foot[i], point, axis);
      const size_t before = out_.size();
      apply(l, "axis_offset", offset, 0, views_[l].precision, [&](Primitive* s) {
        s->axis = axis;
        s->point = point;
      });
      if (out_.size() > before) out_.back().axis_of = first;
    }
  }

  const std::vector<RegionView>& views_;
  std::vector<Primitive>& prim_;
  std::vector<BrepSnap>& out_;
};

}  // namespace

double roundestValue(double v, double tol) {
  if (!(tol > 0) || !(v > 0) || !std::isfinite(v)) return v;
  for (int e = int(std::ceil(std::log10(v))) + 1;; --e) {
    const double ten = std::pow(10.0, std::abs(e));
    for (double m : {5.0, 2.5, 1.0}) {
      const double s = e >= 0 ? m * ten : m / ten;
      if (s < 1e-3 * v) return v;  // not design intent: too many digits
      const double k = std::round(v / s);
      const double c = e >= 0 ? k * m * ten : k * m / ten;
      if (c > 0 && std::fabs(c - v) <= tol) return c;
    }
  }
}

std::vector<BrepSnap> snapPrimitives(const Mesh& mesh, const std::vector<std::vector<uint32_t>>& faces_of,
                                     const std::vector<uint8_t>& faceted, std::vector<Primitive>* prim) {
  std::vector<RegionView> views(prim->size());
  std::vector<int32_t> cyl;
  for (size_t l = 0; l < prim->size(); ++l) {
    if (faceted[l] || faces_of[l].empty()) continue;
    views[l] = view(mesh, faces_of[l], (*prim)[l]);
    if ((*prim)[l].type == SurfaceType::Cylinder) cyl.push_back(int32_t(l));
  }
  std::vector<BrepSnap> out;
  Snapper s(views, prim, &out);
  s.coaxial(cyl);
  for (size_t l = 0; l < prim->size(); ++l) {
    if (faceted[l] || faces_of[l].empty()) continue;
    if ((*prim)[l].type == SurfaceType::Cone) s.halfAngle(int32_t(l));
    else s.radius(int32_t(l));
  }
  return out;
}

}  // namespace cadseg::brep
