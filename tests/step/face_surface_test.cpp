// src/step/face_surface.cpp: per-face surface facts of the STEP tessellator
// (type, parameters, outward plane normal, B-rep area) on OCCT primitives,
// and the same-surface test that merges faces into one GT segment.
#include <gtest/gtest.h>

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <cmath>

#include "step/face_surface.h"

using namespace cadseg;
using step_detail::describeFace;
using step_detail::sameSurface;

TEST(StepFaceSurface, BoxFacesArePlanesWithOutwardNormals) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 20, 30).Shape();
  int planes = 0;
  double area = 0;
  for (TopExp_Explorer ex(box, TopAbs_FACE); ex.More(); ex.Next()) {
    const step_detail::FaceInfo fi = describeFace(TopoDS::Face(ex.Current()), std::sqrt(1400.0));
    ASSERT_EQ(fi.type, SurfaceType::Plane);
    EXPECT_EQ(fi.occt_type, "GeomAbs_Plane");
    // Outward: the box centre lies behind every face's plane.
    EXPECT_LT(dot(fi.prim.axis, Vec3{5, 10, 15}) - fi.prim.offset, 0);
    EXPECT_NEAR(norm(fi.prim.axis), 1.0, 1e-12);
    area += fi.brep_area;
    ++planes;
  }
  EXPECT_EQ(planes, 6);
  EXPECT_NEAR(area, 2 * (10 * 20 + 20 * 30 + 10 * 30), 1e-6);
}

TEST(StepFaceSurface, CylinderRadiusAxisAndArea) {
  const TopoDS_Shape cyl = BRepPrimAPI_MakeCylinder(4, 9).Shape();
  int cylinders = 0;
  for (TopExp_Explorer ex(cyl, TopAbs_FACE); ex.More(); ex.Next()) {
    const step_detail::FaceInfo fi = describeFace(TopoDS::Face(ex.Current()), 20);
    if (fi.type != SurfaceType::Cylinder) continue;
    ++cylinders;
    EXPECT_NEAR(fi.prim.radius, 4, 1e-12);
    EXPECT_NEAR(std::abs(fi.prim.axis.z), 1, 1e-12);
    EXPECT_NEAR(fi.brep_area, 2 * M_PI * 4 * 9, 1e-6);
  }
  EXPECT_EQ(cylinders, 1);
}

TEST(StepFaceSurface, SameSurfaceWithinTolerances) {
  Primitive a;
  a.type = SurfaceType::Cylinder;
  a.point = {0, 0, 0};
  a.axis = {0, 0, 1};
  a.radius = 5;
  Primitive b = a;
  b.point = {0, 0, 7};  // elsewhere on the same axis
  b.axis = {0, 0, -1};  // a line: the sign does not matter
  EXPECT_TRUE(sameSurface(a, b, 1e-6));
  b.radius = 5 + 1e-3;
  EXPECT_FALSE(sameSurface(a, b, 1e-6));
  EXPECT_TRUE(sameSurface(a, b, 1e-2));
  b = a;
  b.point = {1e-3, 0, 0};  // a parallel axis
  EXPECT_FALSE(sameSurface(a, b, 1e-6));

  Primitive p;
  p.type = SurfaceType::Plane;
  p.axis = {0, 0, 1};
  p.offset = 2;
  Primitive q = p;
  EXPECT_TRUE(sameSurface(p, q, 1e-9));
  q.axis = {0, 0, -1};  // opposite side: a different face orientation
  q.offset = -2;
  EXPECT_FALSE(sameSurface(p, q, 1e-9));
  EXPECT_FALSE(sameSurface(p, a, 1.0));  // different types

  Primitive f;  // freeform faces are never merged
  EXPECT_FALSE(sameSurface(f, f, 1.0));
}
