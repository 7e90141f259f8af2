// Per-B-rep-face surface facts for the STEP tessellator (beyond the paper:
// issue 7; data/README.md "How the ground truth was made"): analytic type and
// parameters, flat freeform faces recognized as planes, same-surface test.
#include "face_surface.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <GeomLib_IsPlanarSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_Surface.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pln.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

#include <algorithm>
#include <cmath>

namespace cadseg::step_detail {
namespace {

constexpr double kAngTol = 1e-6;  // radians
constexpr int kGrid = 15;         // (u,v) grid confirming a flat freeform face

Vec3 toVec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 toVec(const gp_Pnt& p) { return toVec(p.XYZ()); }
Vec3 toVec(const gp_Dir& d) { return toVec(d.XYZ()); }

const char* occtTypeName(GeomAbs_SurfaceType t) {
  switch (t) {
    case GeomAbs_Plane: return "GeomAbs_Plane";
    case GeomAbs_Cylinder: return "GeomAbs_Cylinder";
    case GeomAbs_Cone: return "GeomAbs_Cone";
    case GeomAbs_Sphere: return "GeomAbs_Sphere";
    case GeomAbs_Torus: return "GeomAbs_Torus";
    case GeomAbs_BezierSurface: return "GeomAbs_BezierSurface";
    case GeomAbs_BSplineSurface: return "GeomAbs_BSplineSurface";
    case GeomAbs_SurfaceOfRevolution: return "GeomAbs_SurfaceOfRevolution";
    case GeomAbs_SurfaceOfExtrusion: return "GeomAbs_SurfaceOfExtrusion";
    case GeomAbs_OffsetSurface: return "GeomAbs_OffsetSurface";
    default: return "GeomAbs_OtherSurface";
  }
}

// Outward unit normal of the face at (u,v), or false where the surface is
// singular there.
bool outwardNormal(const Handle(Geom_Surface)& s, bool reversed, double u, double v, gp_Vec& n) {
  gp_Pnt p;
  gp_Vec du, dv;
  s->D1(u, v, p, du, dv);
  n = du.Crossed(dv);
  const double m = n.Magnitude();
  if (!(m > 1e-12 * du.Magnitude() * dv.Magnitude()) || m <= 0) return false;
  n /= m;
  if (reversed) n.Reverse();
  return true;
}

// A non-analytic face that is exactly flat: GeomLib_IsPlanarSurface on the
// surface restricted to the face's (u,v) box, confirmed on a grid. Fills the
// plane (outward normal, d).
bool recognizePlane(const TopoDS_Face& face, double tol, Primitive& prim) {
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  if (s.IsNull()) return false;
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  if (!(u1 > u0) || !(v1 > v0) || !std::isfinite(u1 - u0) || !std::isfinite(v1 - v0)) return false;
  Handle(Geom_Surface) trimmed;
  try {
    trimmed = new Geom_RectangularTrimmedSurface(s, u0, u1, v0, v1);
  } catch (const Standard_Failure&) {
    trimmed = s;
  }
  GeomLib_IsPlanarSurface check(trimmed, tol);
  if (!check.IsPlanar()) return false;
  const gp_Pln pln = check.Plan();
  const gp_Dir pn = pln.Axis().Direction();
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  double orient = 0;  // sign of the outward normal along pn
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double u = u0 + (u1 - u0) * i / (kGrid - 1), v = v0 + (v1 - v0) * j / (kGrid - 1);
      const gp_Pnt p = s->Value(u, v);
      if (pln.Distance(p) > tol) return false;
      gp_Vec n;
      if (!outwardNormal(s, reversed, u, v, n)) continue;
      const double c = n.Dot(gp_Vec(pn));
      if (std::acos(std::min(1.0, std::abs(c))) > kAngTol) return false;
      if (orient == 0) orient = c > 0 ? 1 : -1;
      else if ((c > 0 ? 1 : -1) != orient) return false;  // folded over itself
    }
  }
  if (orient == 0) return false;
  Vec3 n = toVec(pn) * orient;
  prim.type = SurfaceType::Plane;
  prim.axis = n;
  prim.offset = dot(n, toVec(pln.Location()));
  return true;
}

double axisAngle(const Vec3& a, const Vec3& b) {  // lines: sign ignored
  const double t = angleBetween(a, b);
  return std::min(t, M_PI - t);
}
double lineDistance(const Vec3& p, const Vec3& q, const Vec3& dir) { return norm(cross(q - p, normalized(dir))); }

}  // namespace

FaceInfo describeFace(const TopoDS_Face& face, double diag) {
  FaceInfo fi;
  BRepAdaptor_Surface ad(face, Standard_False);
  const GeomAbs_SurfaceType t = ad.GetType();
  fi.occt_type = occtTypeName(t);
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  Primitive& p = fi.prim;
  switch (t) {
    case GeomAbs_Plane: {
      const gp_Pln pln = ad.Plane();
      gp_Dir n = pln.Axis().Direction();
      // The surface normal is XDir x YDir: against the axis in a left-handed frame.
      if (!pln.Position().Direct()) n.Reverse();
      if (reversed) n.Reverse();
      p.type = SurfaceType::Plane;
      p.axis = toVec(n);
      p.offset = dot(p.axis, toVec(pln.Location()));
      break;
    }
    case GeomAbs_Cylinder: {
      const gp_Cylinder c = ad.Cylinder();
      p.type = SurfaceType::Cylinder;
      p.point = toVec(c.Location());
      p.axis = toVec(c.Axis().Direction());
      p.radius = c.Radius();
      break;
    }
    case GeomAbs_Cone: {
      const gp_Cone k = ad.Cone();
      p.type = SurfaceType::Cone;
      p.point = toVec(k.Apex());
      p.axis = toVec(k.Axis().Direction());
      p.angle = std::abs(k.SemiAngle());
      double u0, u1, v0, v1;
      BRepTools::UVBounds(face, u0, u1, v0, v1);
      const Vec3 mid = toVec(ad.Value(0.5 * (u0 + u1), 0.5 * (v0 + v1)));
      if (dot(mid - p.point, p.axis) < 0) p.axis = -p.axis;  // axis from the apex into the face
      break;
    }
    case GeomAbs_Sphere: {
      const gp_Sphere s = ad.Sphere();
      p.type = SurfaceType::Sphere;
      p.point = toVec(s.Location());
      p.radius = s.Radius();
      break;
    }
    case GeomAbs_Torus: {
      const gp_Torus tor = ad.Torus();
      p.type = SurfaceType::Torus;
      p.point = toVec(tor.Location());
      p.axis = toVec(tor.Axis().Direction());
      p.radius = tor.MajorRadius();
      p.radius2 = tor.MinorRadius();
      break;
    }
    default:
      p.type = SurfaceType::Freeform;
      try {
        if (recognizePlane(face, kRelTol * diag, p)) fi.recognized = true;
      } catch (const Standard_Failure&) {
        p = Primitive{};
      }
      break;
  }
  fi.type = p.type;
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  fi.brep_area = props.Mass();
  return fi;
}

// Two faces on the same analytic surface (lengths within tol, angles within kAngTol).
bool sameSurface(const Primitive& a, const Primitive& b, double tol) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case SurfaceType::Plane:
      return angleBetween(a.axis, b.axis) <= kAngTol && std::abs(a.offset - b.offset) <= tol;
    case SurfaceType::Cylinder:
      return axisAngle(a.axis, b.axis) <= kAngTol && std::abs(a.radius - b.radius) <= tol &&
             lineDistance(a.point, b.point, a.axis) <= tol;
    case SurfaceType::Cone:
      return angleBetween(a.axis, b.axis) <= kAngTol && std::abs(a.angle - b.angle) <= kAngTol &&
             norm(a.point - b.point) <= tol;
    case SurfaceType::Sphere:
      return norm(a.point - b.point) <= tol && std::abs(a.radius - b.radius) <= tol;
    case SurfaceType::Torus:
      return axisAngle(a.axis, b.axis) <= kAngTol && norm(a.point - b.point) <= tol &&
             std::abs(a.radius - b.radius) <= tol && std::abs(a.radius2 - b.radius2) <= tol;
    case SurfaceType::Freeform: return false;  // never merged
  }
  return false;
}

}  // namespace cadseg::step_detail
