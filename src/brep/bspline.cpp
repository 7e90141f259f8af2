// B-rep export, beyond the paper (issue 16, "freeform regions become
// B-spline surfaces"): a freeform region's surface as a bicubic B-spline
// height field over its mean plane, least-squares fitted to the region's
// mesh vertices. The region must be a height field over that plane (every
// triangle's normal within 80° of the area-weighted mean normal); the fit
// refines its control net (1, 2, 4, ... spans per side) until every vertex
// is within the tolerance, and fails otherwise. Scattered-data least squares
// (rather than a resampled grid) puts the surface through the vertices,
// which lie on the CAD surface, not through the chords between them.
#include <Geom_BSplineSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

constexpr int kDegree = 3;
constexpr double kMinNormalCos = 0.17;  // cos 80°: steeper triangles make no height field
constexpr int kMaxSpans = 48;           // per side
constexpr double kSmoothing = 1e-4;     // second-difference weight, per control value

// The kDegree + 1 non-zero clamped uniform B-spline basis values at t in
// [0, spans] (The NURBS Book, A2.2); *first: the index of the first.
void basis(double t, int spans, double* out, int* first) {
  int k = std::clamp(int(std::floor(t)), 0, spans - 1);
  auto knot = [spans](int i) { return double(std::clamp(i - kDegree, 0, spans)); };
  const int span = k + kDegree;  // knot index of [t_span, t_span+1)
  double left[kDegree + 1], right[kDegree + 1];
  out[0] = 1;
  for (int j = 1; j <= kDegree; ++j) {
    left[j] = t - knot(span + 1 - j);
    right[j] = knot(span + j) - t;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double d = right[r + 1] + left[j - r];
      const double tmp = d != 0 ? out[r] / d : 0;
      out[r] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    out[j] = saved;
  }
  *first = k;
}

struct Frame {
  Vec3 origin, e1, e2, e3;
  double x0 = 0, y0 = 0, wx = 1, wy = 1;  // the fit's rectangle
};

struct Net {
  int su = 1, sv = 1;
  std::vector<double> c;  // (su + 3) x (sv + 3), row-major in u
  int nu() const { return su + kDegree; }
  int nv() const { return sv + kDegree; }
  // Height and its gradient (local units) at local (x, y).
  double eval(const Frame& f, double x, double y, double* gx, double* gy) const;
};

double Net::eval(const Frame& f, double x, double y, double* gx, double* gy) const {
  const double tu = std::clamp((x - f.x0) / f.wx * su, 0.0, double(su));
  const double tv = std::clamp((y - f.y0) / f.wy * sv, 0.0, double(sv));
  double bu[4], bv[4];
  int iu = 0, iv = 0;
  basis(tu, su, bu, &iu);
  basis(tv, sv, bv, &iv);
  double z = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) z += bu[a] * bv[b] * c[size_t(iu + a) * size_t(nv()) + size_t(iv + b)];
  // Slopes by central differences of the same evaluation (cheap, enough for
  // the distance's first-order correction).
  if (gx) {
    const double h = 1e-4;
    auto at = [&](double du, double dv) {
      double pu[4], pv[4];
      int ju = 0, jv = 0;
      basis(std::clamp(tu + du, 0.0, double(su)), su, pu, &ju);
      basis(std::clamp(tv + dv, 0.0, double(sv)), sv, pv, &jv);
      double s = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) s += pu[a] * pv[b] * c[size_t(ju + a) * size_t(nv()) + size_t(jv + b)];
      return s;
    };
    *gx = (at(h, 0) - at(-h, 0)) / (2 * h) * su / f.wx;
    *gy = (at(0, h) - at(0, -h)) / (2 * h) * sv / f.wy;
  }
  return z;
}

// Least squares of the net's heights to the points (local coordinates),
// with a small second-difference penalty so that controls without data stay
// defined and smooth. False when the solve fails.
bool solve(const Frame& f, const std::vector<Vec3>& local, Net* net) {
  const int nu = net->nu(), nv = net->nv();
  const int n = nu * nv;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(local.size() * 256 + size_t(n) * 27);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (const Vec3& p : local) {
    double bu[4], bv[4];
    int iu = 0, iv = 0;
    basis(std::clamp((p.x - f.x0) / f.wx * net->su, 0.0, double(net->su)), net->su, bu, &iu);
    basis(std::clamp((p.y - f.y0) / f.wy * net->sv, 0.0, double(net->sv)), net->sv, bv, &iv);
    int idx[16];
    double w[16];
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        idx[a * 4 + b] = (iu + a) * nv + iv + b;
        w[a * 4 + b] = bu[a] * bv[b];
      }
    for (int r = 0; r < 16; ++r) {
      rhs[idx[r]] += w[r] * p.z;
      for (int s = 0; s < 16; ++s) trip.emplace_back(idx[r], idx[s], w[r] * w[s]);
    }
  }
  const double lambda = kSmoothing * std::max(1.0, double(local.size()) / n);
  auto penalise = [&](int a, int b, int c) {  // (x_a - 2 x_b + x_c)^2
    const int id[3] = {a, b, c};
    const double k[3] = {1, -2, 1};
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s) trip.emplace_back(id[r], id[s], lambda * k[r] * k[s]);
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      if (i + 2 < nu) penalise(i * nv + j, (i + 1) * nv + j, (i + 2) * nv + j);
      if (j + 2 < nv) penalise(i * nv + j, i * nv + j + 1, i * nv + j + 2);
    }
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(m);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::VectorXd x = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !x.allFinite()) return false;
  net->c.assign(x.data(), x.data() + n);
  return true;
}

// The net as an OCCT surface: poles at the Greville abscissae, so that the
// surface at (u, v) is the local point (u, v, height(u, v)) exactly.
Handle(Geom_Surface) toSurface(const Frame& f, const Net& net) {
  const int nu = net.nu(), nv = net.nv();
  auto greville = [](int i, int spans) {
    double s = 0;
    for (int k = 1; k <= kDegree; ++k) s += std::clamp(i + k - kDegree, 0, spans);
    return s / kDegree / spans;
  };
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double x = f.x0 + f.wx * greville(i, net.su), y = f.y0 + f.wy * greville(j, net.sv);
      const Vec3 p = f.origin + f.e1 * x + f.e2 * y + f.e3 * net.c[size_t(i) * size_t(nv) + size_t(j)];
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
    }
  auto fill = [](int spans, double lo, double w, TColStd_Array1OfReal* k, TColStd_Array1OfInteger* m) {
    for (int i = 0; i <= spans; ++i) {
      k->SetValue(i + 1, lo + w * i / spans);
      m->SetValue(i + 1, i == 0 || i == spans ? kDegree + 1 : 1);
    }
  };
  TColStd_Array1OfReal uk(1, net.su + 1), vk(1, net.sv + 1);
  TColStd_Array1OfInteger um(1, net.su + 1), vm(1, net.sv + 1);
  fill(net.su, f.x0, f.wx, &uk, &um);
  fill(net.sv, f.y0, f.wy, &vk, &vm);
  return new Geom_BSplineSurface(poles, uk, vk, um, vm, kDegree, kDegree);
}

std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

FreeformFit fitFreeform(const Mesh& mesh, const std::vector<uint32_t>& faces, double tol) {
  FreeformFit out;
  Vec3 sum{0, 0, 0};
  std::vector<uint32_t> verts;
  for (uint32_t t : faces) {
    sum += cross(mesh.corner(t, 1) - mesh.corner(t, 0), mesh.corner(t, 2) - mesh.corner(t, 0));
    verts.insert(verts.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  if (verts.size() < 3 || norm2(sum) == 0) {
    out.why = "B-spline: too few vertices or no mean normal";
    return out;
  }
  Frame f;
  f.e3 = normalized(sum);
  for (uint32_t t : faces) {
    const Vec3 n = cross(mesh.corner(t, 1) - mesh.corner(t, 0), mesh.corner(t, 2) - mesh.corner(t, 0));
    if (norm2(n) > 0 && dot(normalized(n), f.e3) < kMinNormalCos) {
      out.why = fmt("B-spline: not a height field over its mean plane (a triangle turns %.0f deg from it)",
                    std::acos(std::clamp(dot(normalized(n), f.e3), -1.0, 1.0)) * 180 / M_PI);
      return out;
    }
  }
  f.e1 = normalized(std::fabs(f.e3.x) < 0.9 ? cross(f.e3, Vec3{1, 0, 0}) : cross(f.e3, Vec3{0, 1, 0}));
  f.e2 = cross(f.e3, f.e1);
  f.origin = mesh.positions[verts[0]];
  std::vector<Vec3> local;
  double x1 = -1e300, y1 = -1e300;
  f.x0 = f.y0 = 1e300;
  for (uint32_t v : verts) {
    const Vec3 d = mesh.positions[v] - f.origin;
    local.push_back({dot(d, f.e1), dot(d, f.e2), dot(d, f.e3)});
    f.x0 = std::min(f.x0, local.back().x), x1 = std::max(x1, local.back().x);
    f.y0 = std::min(f.y0, local.back().y), y1 = std::max(y1, local.back().y);
  }
  // A margin so the boundary edges' projections stay inside the surface.
  const double mx = 0.02 * (x1 - f.x0) + tol, my = 0.02 * (y1 - f.y0) + tol;
  f.x0 -= mx, f.y0 -= my;
  f.wx = x1 - f.x0 + mx, f.wy = y1 - f.y0 + my;
  const double longer = std::max(f.wx, f.wy);
  double worst = 0;
  for (int s = 1; s <= kMaxSpans; s *= 2) {
    Net net;
    net.su = std::max(1, int(std::lround(s * f.wx / longer)));
    net.sv = std::max(1, int(std::lround(s * f.wy / longer)));
    if (size_t(net.nu() * net.nv()) > 2 * local.size() + 16) break;  // more controls than the data carries
    if (!solve(f, local, &net)) break;
    worst = 0;
    double dsum = 0;
    for (const Vec3& p : local) {
      double gx = 0, gy = 0;
      const double z = net.eval(f, p.x, p.y, &gx, &gy);
      // Distance to the tangent plane at the foot: first order in the error.
      const double d = std::fabs(z - p.z) / std::sqrt(1 + gx * gx + gy * gy);
      worst = std::max(worst, d);
      dsum += d;
      if (worst > tol) break;
    }
    if (worst <= tol) {
      try {
        out.surf = toSurface(f, net);
      } catch (const Standard_Failure& e) {
        out.why = std::string("B-spline: OCCT: ") + e.GetMessageString();
        return out;
      }
      out.max_dev = worst;
      out.mean_dev = dsum / double(local.size());
      out.poles_u = net.nu(), out.poles_v = net.nv();
      return out;
    }
  }
  out.why = fmt("B-spline: no fit within the tolerance %.3g (%.3g left at the finest net)", tol, worst);
  return out;
}

}  // namespace cadseg::brep
