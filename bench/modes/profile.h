// A planar CAD profile for bench/make_modes (issue 15's failure-mode parts,
// beyond the paper): a closed chain of lines, tangent arcs and splines drawn
// like a turtle in a plane (u, v) of space, then made a face to extrude or
// revolve. Arcs and splines start tangent to what precedes them, so the
// B-rep joins there are exactly tangent; turn() makes a deliberate kink.
#pragma once

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <ElSLib.hxx>
#include <GC_MakeSegment.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TopoDS_Face.hxx>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace modes {

inline double rad(double deg) { return deg * M_PI / 180.0; }

class Profile {
 public:
  // Starts at (u, v) heading `deg` degrees from the u axis, in the plane of
  // `ax` (its X direction is u, its Y direction v).
  Profile(const gp_Ax3& ax, double u, double v, double deg) : ax_(ax), start_(u, v), p_(u, v), h_(rad(deg)) {}

  double u() const { return p_.X(); }
  double v() const { return p_.Y(); }

  void line(double len) { lineTo(p_.X() + len * std::cos(h_), p_.Y() + len * std::sin(h_)); }
  void lineTo(double u, double v) {
    const gp_Pnt2d q = snap(gp_Pnt2d(u, v));
    if (q.Distance(p_) < 1e-9) throw std::runtime_error("profile: zero-length line");
    h_ = std::atan2(q.Y() - p_.Y(), q.X() - p_.X());
    add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(at(p_), at(q)).Value()).Edge());
    p_ = q;
  }
  // A corner: the next element starts `deg` degrees left of the last one.
  void turn(double deg) { h_ += rad(deg); }
  // An arc of radius r tangent to the heading, turning `deg` degrees (left > 0).
  // The circle is built on the plane's own axes (not from points) so that
  // its axis is exactly the plane normal: a revolved arc is then a torus,
  // not a surface of revolution.
  void arc(double r, double deg) {
    const double s = deg > 0 ? 1.0 : -1.0;
    const gp_Pnt2d c(p_.X() - s * r * std::sin(h_), p_.Y() + s * r * std::cos(h_));
    const double a0 = std::atan2(p_.Y() - c.Y(), p_.X() - c.X()), a1 = a0 + rad(deg);
    const gp_Pnt2d q = snap(gp_Pnt2d(c.X() + r * std::cos(a1), c.Y() + r * std::sin(a1)));
    // Clockwise: the reversed normal, on which the parameter runs as -angle.
    const gp_Dir n = s > 0 ? ax_.Direction() : ax_.Direction().Reversed();
    auto circle = new Geom_Circle(gp_Ax2(at(c), n, ax_.XDirection()), r);
    add(BRepBuilderAPI_MakeEdge(circle, at(p_), at(q), s * a0, s * a1).Edge());
    p_ = q;
    h_ += rad(deg);
  }
  // An interpolated B-spline through `via` to `end`, tangent to the heading at
  // its start and leaving `end` at `endDeg` degrees.
  void spline(const std::vector<gp_Pnt2d>& via, gp_Pnt2d end, double endDeg) {
    end = snap(end);
    auto pts = new TColgp_HArray1OfPnt(1, static_cast<int>(via.size()) + 2);
    pts->SetValue(1, at(p_));
    for (size_t i = 0; i < via.size(); ++i) pts->SetValue(static_cast<int>(i) + 2, at(via[i]));
    pts->SetValue(pts->Upper(), at(end));
    GeomAPI_Interpolate ip(pts, false, 1e-9);
    ip.Load(dir(h_), dir(rad(endDeg)));
    ip.Perform();
    if (!ip.IsDone()) throw std::runtime_error("profile: spline interpolation failed");
    add(BRepBuilderAPI_MakeEdge(ip.Curve()).Edge());
    p_ = end;
    h_ = rad(endDeg);
  }
  void close() { lineTo(start_.X(), start_.Y()); }

  TopoDS_Wire wire() {
    if (!wire_.IsDone()) throw std::runtime_error("profile: wire not connected");
    return wire_.Wire();
  }
  TopoDS_Face face() {
    BRepBuilderAPI_MakeFace f(wire(), true);
    if (!f.IsDone()) throw std::runtime_error("profile: wire is not a planar face");
    return f.Face();
  }

 private:
  gp_Pnt at(const gp_Pnt2d& q) const { return ElSLib::PlaneValue(q.X(), q.Y(), ax_); }
  gp_Vec dir(double h) const {
    return gp_Vec(ax_.XDirection()) * std::cos(h) + gp_Vec(ax_.YDirection()) * std::sin(h);
  }
  // A point that closes the profile is its start, bit for bit.
  gp_Pnt2d snap(const gp_Pnt2d& q) const { return q.Distance(start_) < 1e-7 ? start_ : q; }
  void add(const TopoDS_Edge& e) {
    wire_.Add(e);
    if (!wire_.IsDone()) throw std::runtime_error("profile: edge does not connect to the wire");
  }

  gp_Ax3 ax_;
  gp_Pnt2d start_, p_;
  double h_;
  BRepBuilderAPI_MakeWire wire_;
};

// The plane z = 0 (u = x, v = y), for extruded outlines.
inline gp_Ax3 planeXY() { return gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)); }
// The plane y = 0 (u = x the radius, v = z the axis), for turned profiles.
inline gp_Ax3 planeXZ() { return gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, -1, 0), gp_Dir(1, 0, 0)); }

}  // namespace modes
