// buildBrep's --snap (BrepParams::snap): radii and half-angles snapped to
// round values within the fit's precision, coaxial cylinders onto one axis,
// every snap listed; off by default.
#include <gtest/gtest.h>

#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Writer.hxx>
#include <gp_Ax2.hxx>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "brep/internal.h"
#include "cadseg/brep.h"
#include "cadseg/pipeline.h"
#include "cadseg/step.h"
#include "cadseg/synth.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

namespace {

constexpr double kPi = 3.14159265358979323846;

int32_t regionOfType(const Segmentation& seg, SurfaceType t) {
  for (size_t i = 0; i < seg.regions.size(); ++i)
    if (seg.regions[i].type == t) return int32_t(i);
  return -1;
}

const BrepSnap* findSnap(const BrepResult& r, int32_t region, const std::string& param) {
  for (const BrepSnap& s : r.snaps)
    if (s.region == region && s.parameter == param) return &s;
  return nullptr;
}

BrepParams snapOn() {
  BrepParams p;
  p.snap = true;
  return p;
}

// An OCCT cylinder of radius 5 (height 20) written as STEP, tessellated
// coarsely as `cadseg tessellate` does, welded.
Mesh occtCylinderMesh() {
  test::TempDir dir;
  const std::string path = dir.file("cyl5.step");
  Message::DefaultMessenger()->ChangePrinters().Clear();
  STEPControl_Writer w;
  w.Transfer(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(1, 2, 3), gp_Dir(0, 0, 1)), 5.0, 20.0).Shape(), STEPControl_AsIs);
  w.Write(path.c_str());
  TessellateParams tp;
  tp.linear_deflection = 0.02;
  tp.angular_deflection = 0.3;
  return weld(tessellateStep(path, tp).mesh).mesh;
}

}  // namespace

TEST(BrepSnap, RoundestValueTakesTheCoarsestStepWithinTheTolerance) {
  EXPECT_DOUBLE_EQ(brep::roundestValue(4.996, 0.005), 5.0);
  EXPECT_DOUBLE_EQ(brep::roundestValue(4.7012, 0.002), 4.7);
  EXPECT_DOUBLE_EQ(brep::roundestValue(3.1752, 0.001), 3.175);
  EXPECT_DOUBLE_EQ(brep::roundestValue(45.00001, 0.0005), 45.0);
  EXPECT_DOUBLE_EQ(brep::roundestValue(12.69, 0.02), 12.7);
  // Within 1e-6 of 14.0253958 only values with more digits than design
  // intent has: left as fitted. No tolerance: left as fitted.
  EXPECT_DOUBLE_EQ(brep::roundestValue(14.0253958, 1e-6), 14.0253958);
  EXPECT_DOUBLE_EQ(brep::roundestValue(4.996, 0), 4.996);
}

TEST(BrepSnap, ATessellatedOcctCylinderOfRadius5GetsRadius5) {
  const Mesh mesh = occtCylinderMesh();
  Segmentation seg = segment(mesh);
  const int32_t c = regionOfType(seg, SurfaceType::Cylinder);
  ASSERT_GE(c, 0);
  EXPECT_NEAR(seg.regions[c].fit.radius, 5.0, 0.01);
  // A fit 0.003 short (as a fit biased by the chords gives 4.99x): the
  // vertices' residual carries that much, so 5 is within it.
  seg.regions[c].fit.radius = 4.997;
  const BrepResult off = buildBrep(mesh, seg);
  EXPECT_FALSE(off.snap);
  EXPECT_TRUE(off.snaps.empty());
  EXPECT_DOUBLE_EQ(off.regions[c].surface.radius, 4.997);
  const BrepResult on = buildBrep(mesh, seg, snapOn());
  EXPECT_TRUE(on.snap);
  EXPECT_TRUE(on.valid);
  EXPECT_EQ(on.solids, 1u);
  EXPECT_FALSE(on.regions[c].faceted);
  EXPECT_DOUBLE_EQ(on.regions[c].surface.radius, 5.0);
  const BrepSnap* s = findSnap(on, c, "radius");
  ASSERT_NE(s, nullptr);
  EXPECT_DOUBLE_EQ(s->before, 4.997);
  EXPECT_DOUBLE_EQ(s->after, 5.0);
  EXPECT_GE(s->tolerance, 0.003);
  EXPECT_LT(s->tolerance, 0.004);
  // The solid's volume is the radius-5 cylinder's, not the fit's.
  const double v5 = kPi * 25 * 20;
  EXPECT_LT(std::fabs(on.brep_volume - v5), std::fabs(off.brep_volume - v5));
  EXPECT_NEAR(on.brep_volume, v5, v5 * 1e-4);
  // The JSON lists it.
  const auto j = nlohmann::json::parse(encodeBrepJson(on));
  ASSERT_TRUE(j.contains("snaps"));
  bool listed = false;
  for (const auto& e : j["snaps"])
    listed |= e["region"] == c && e["parameter"] == "radius" && e["after"] == 5.0;
  EXPECT_TRUE(listed);
  EXPECT_FALSE(nlohmann::json::parse(encodeBrepJson(off)).contains("snaps"));
}

TEST(BrepSnap, AValueNotRoundWithinThePrecisionIsLeftAsFitted) {
  // Radius 4.7123: the fit on the vertices is exact to float32, far finer
  // than any round value near it.
  const Fixture fx = cylinder(4.7123, 20, 64);
  const Segmentation seg = segment(fx.mesh);
  const int32_t c = regionOfType(seg, SurfaceType::Cylinder);
  ASSERT_GE(c, 0);
  const BrepResult r = buildBrep(fx.mesh, seg, snapOn());
  EXPECT_EQ(findSnap(r, c, "radius"), nullptr);
  EXPECT_NEAR(r.regions[c].surface.radius, 4.7123, 1e-5);
}

TEST(BrepSnap, AConeHalfAngleSnapsTo45Degrees) {
  const Fixture fx = coneFrustum(20, 5, 15, 64);  // half-angle atan(15 / 15)
  Segmentation seg = segment(fx.mesh);
  const int32_t c = regionOfType(seg, SurfaceType::Cone);
  ASSERT_GE(c, 0);
  Primitive& p = seg.regions[c].fit;
  // A fit 0.01 degrees off (the apex kept).
  p.angle += 0.01 * kPi / 180;
  const BrepResult r = buildBrep(fx.mesh, seg, snapOn());
  const BrepSnap* s = findSnap(r, c, "half_angle_deg");
  ASSERT_NE(s, nullptr);
  EXPECT_DOUBLE_EQ(s->after, 45.0);
  EXPECT_NEAR(r.regions[c].surface.angle, kPi / 4, 1e-12);
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.regions[c].faceted);
}

TEST(BrepSnap, CoaxialCylindersShareOneAxis) {
  const Fixture fx = steppedShaft(20, 30, 12, 40, 96);
  Segmentation seg = segment(fx.mesh);
  std::vector<int32_t> cyl;
  for (size_t i = 0; i < seg.regions.size(); ++i)
    if (seg.regions[i].type == SurfaceType::Cylinder) cyl.push_back(int32_t(i));
  ASSERT_EQ(cyl.size(), 2u);
  // Move one axis 2e-4 sideways: both regions' residuals carry that.
  seg.regions[cyl[1]].fit.point += Vec3{2e-4, 0, 0};
  const BrepResult r = buildBrep(fx.mesh, seg, snapOn());
  const Primitive& a = r.regions[cyl[0]].surface;
  const Primitive& b = r.regions[cyl[1]].surface;
  EXPECT_LT(norm(cross(a.axis, b.axis)), 1e-12);
  const Vec3 d = b.point - a.point;
  EXPECT_LT(norm(d - a.axis * dot(d, a.axis)), 1e-9);
  const BrepSnap* s = findSnap(r, cyl[1], "axis_offset");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->axis_of, cyl[0]);
  EXPECT_GT(s->before, 0);
  EXPECT_TRUE(r.valid);
  // Without --snap the axes stay apart.
  const BrepResult off = buildBrep(fx.mesh, seg);
  const Vec3 e = off.regions[cyl[1]].surface.point - off.regions[cyl[0]].surface.point;
  EXPECT_GT(norm(e - a.axis * dot(e, a.axis)), 1e-4);
}

TEST(BrepSnap, ASnappedBrepIsNeverLessValidThanTheFittedOne) {
  // synth/s39: one of its 30 snaps leaves a face that fails in the assembled
  // solid. That region is faceted, so its snap is undone and the face made
  // again on its fitted surface: the snapped B-rep is a valid solid with the
  // fitted one's faces, and the other snaps stay. (Before the assembled
  // B-rep was checked face by face, all 30 snaps were dropped here.)
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  const Mesh mesh = weld(readMesh(test::dataDir() + "/synth/s39.stl").mesh).mesh;
  const Segmentation seg = segment(mesh);
  const BrepResult off = buildBrep(mesh, seg);
  ASSERT_TRUE(off.valid);
  const BrepResult on = buildBrep(mesh, seg, snapOn());
  EXPECT_TRUE(on.valid);
  EXPECT_EQ(on.solids, off.solids);
  EXPECT_EQ(on.faceted_regions, off.faceted_regions);
  EXPECT_GE(on.snaps.size(), 20u);
  EXPECT_LT(on.snaps.size(), 30u);
  for (const BrepSnap& s : on.snaps) EXPECT_FALSE(on.regions[size_t(s.region)].faceted) << s.region;
}
