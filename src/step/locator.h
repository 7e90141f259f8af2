// The STEP transfer's reference mesh with a BVH, and exact projection of
// points on its B-rep faces (src/step/transfer.cpp). Internal to src/step.
#pragma once
#include <BRepClass_FaceClassifier.hxx>
#include <BRep_Tool.hxx>
#include <GeomLProp_SLProps.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "cadseg/step.h"
#include "dense/bvh.h"

namespace cadseg::step_detail {

// Closest point on triangle abc to p (Ericson, Real-Time Collision
// Detection, 5.1.5), as a squared distance.
inline double distance2ToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto d2to = [&](const Vec3& q) { return dot(p - q, p - q); };
  if (d1 <= 0 && d2 <= 0) return d2to(a);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return d2to(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return d2to(a + ab * (d1 / (d1 - d3)));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return d2to(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return d2to(a + ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return d2to(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1 / (va + vb + vc);
  return d2to(a + ab * (vb * denom) + ac * (vc * denom));
}

// The reference mesh with its BVH, and exact projection on its faces.
class Locator {
 public:
  Locator(const TessellateResult& ref, const TopTools_IndexedMapOfShape& faces, double vertex_tol)
      : ref_(ref), faces_(faces), bvh_(ref.mesh), tol_(vertex_tol), sas_(faces.Extent()) {}

  // Reference faces near p, nearest first, with the reference distance;
  // empty when no reference triangle is within reach.
  std::vector<std::pair<double, uint32_t>> candidates(const Vec3& p, double reach, double slack) {
    hits_.clear();
    bvh_.queryBall(p, reach, hits_);
    std::vector<std::pair<double, uint32_t>> c;
    for (uint32_t t : hits_) {
      const double d = std::sqrt(distance2ToTriangle(p, ref_.mesh.corner(t, 0), ref_.mesh.corner(t, 1), ref_.mesh.corner(t, 2)));
      if (d <= reach) c.push_back({d, ref_.brep_face[t]});
    }
    std::sort(c.begin(), c.end());
    std::vector<std::pair<double, uint32_t>> out;
    for (const auto& [d, f] : c) {
      if (d > c.front().first + slack) break;
      if (std::none_of(out.begin(), out.end(), [f = f](const auto& o) { return o.second == f; })) out.push_back({d, f});
    }
    return out;
  }

  // Distance from p to face f's surface where p projects inside the face;
  // infinity when it projects outside (or OCCT fails).
  double onFace(uint32_t f, const Vec3& p) {
    try {
      const gp_Pnt2d uv = surface(f).ValueOfUV(gp_Pnt(p.x, p.y, p.z), tol_);
      const double gap = surface(f).Gap();
      BRepClass_FaceClassifier clf(TopoDS::Face(faces_(int(f) + 1)), uv, tol_);
      if (clf.State() == TopAbs_IN || clf.State() == TopAbs_ON) return gap;
    } catch (const Standard_Failure&) {
    }
    return std::numeric_limits<double>::infinity();
  }

  // Distance from p to face f's (untrimmed) surface.
  double toSurface(uint32_t f, const Vec3& p) {
    try {
      surface(f).ValueOfUV(gp_Pnt(p.x, p.y, p.z), tol_);
      return surface(f).Gap();
    } catch (const Standard_Failure&) {
      return std::numeric_limits<double>::infinity();
    }
  }

  // The point of face f's surface nearest p and the unit normal there;
  // false when OCCT fails or the normal is undefined.
  bool foot(uint32_t f, const Vec3& p, Vec3* at, Vec3* normal) {
    try {
      const gp_Pnt2d uv = surface(f).ValueOfUV(gp_Pnt(p.x, p.y, p.z), tol_);
      GeomLProp_SLProps props(surface(f).Surface(), uv.X(), uv.Y(), 1, 1e-9);
      if (!props.IsNormalDefined()) return false;
      const gp_Pnt q = props.Value();
      const gp_Dir n = props.Normal();
      *at = {q.X(), q.Y(), q.Z()};
      *normal = {n.X(), n.Y(), n.Z()};
      return true;
    } catch (const Standard_Failure&) {
      return false;
    }
  }

 private:
  ShapeAnalysis_Surface& surface(uint32_t f) {
    if (sas_[f].IsNull()) sas_[f] = new ShapeAnalysis_Surface(BRep_Tool::Surface(TopoDS::Face(faces_(int(f) + 1))));
    return *sas_[f];
  }
  const TessellateResult& ref_;
  const TopTools_IndexedMapOfShape& faces_;
  dense::TriangleBvh bvh_;
  double tol_;
  std::vector<Handle(ShapeAnalysis_Surface)> sas_;
  std::vector<uint32_t> hits_;
};

}  // namespace cadseg::step_detail
