// tessellateStep on analytic B-reps built with OCCT and written as STEP:
// known surface types, parameters, outward orientation and volumes.
#include <gtest/gtest.h>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Builder.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Writer.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax2.hxx>

#include <cmath>
#include <filesystem>
#include <map>
#include <unistd.h>
#include <utility>
#include <vector>

#include "cadseg/error.h"
#include "cadseg/step.h"

namespace fs = std::filesystem;
using namespace cadseg;

namespace {

// A box with a through hole (a reversed cylinder face), a cone, a sphere and
// a torus: 4 solids, 7 + 2 + 1 + 1 segments.
TessellateResult tessellateFixture() {
  static int counter = 0;
  const std::string p = (fs::temp_directory_path() / ("cadseg_step_fixture_" + std::to_string(::getpid()) + "_" +
                                                      std::to_string(counter++) + ".step"))
                            .string();
  {
    Message::DefaultMessenger()->ChangePrinters().Clear();
    const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 20, 30).Shape();
    const TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 10, -1), gp_Dir(0, 0, 1)), 3, 32).Shape();
    const TopoDS_Shape drilled = BRepAlgoAPI_Cut(box, hole).Shape();
    const TopoDS_Shape cone = BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(50, 0, 0), gp_Dir(0, 0, 1)), 4, 0, 6).Shape();
    const TopoDS_Shape sphere = BRepPrimAPI_MakeSphere(gp_Pnt(0, 60, 0), 5).Shape();
    const TopoDS_Shape torus = BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(60, 60, 0), gp_Dir(0, 0, 1)), 8, 2).Shape();
    TopoDS_Compound all;
    BRep_Builder b;
    b.MakeCompound(all);
    for (const TopoDS_Shape& s : {drilled, cone, sphere, torus}) b.Add(all, s);
    STEPControl_Writer w;
    w.Transfer(all, STEPControl_AsIs);
    w.Write(p.c_str());
  }
  TessellateResult r = tessellateStep(p);
  fs::remove(p);
  return r;
}

TEST(StepFixture, TypesParametersAndOrientation) {
  const TessellateResult r = tessellateFixture();
  EXPECT_EQ(r.solids, 4u);
  ASSERT_EQ(r.segments.size(), 11u);
  std::map<SurfaceType, int> count;
  for (const auto& s : r.segments) ++count[s.type];
  EXPECT_EQ(count[SurfaceType::Plane], 7);  // 6 box sides + the cone's base
  EXPECT_EQ(count[SurfaceType::Cylinder], 1);
  EXPECT_EQ(count[SurfaceType::Cone], 1);
  EXPECT_EQ(count[SurfaceType::Sphere], 1);
  EXPECT_EQ(count[SurfaceType::Torus], 1);
  EXPECT_TRUE(r.faces_without_triangles.empty());

  const double eps = 1e-9;
  for (const auto& s : r.segments) {
    const Primitive& p = s.params;
    switch (s.type) {
      case SurfaceType::Plane: {
        // Outward normal and offset: one of the known sides.
        int matches = 0;
        for (const auto& [n, d] : std::vector<std::pair<Vec3, double>>{
                 {{1, 0, 0}, 10}, {{-1, 0, 0}, 0}, {{0, 1, 0}, 20}, {{0, -1, 0}, 0}, {{0, 0, 1}, 30}, {{0, 0, -1}, 0}})
          matches += norm(p.axis - n) < eps && std::abs(p.offset - d) < eps;
        EXPECT_EQ(matches, 1) << "segment " << s.id << " normal " << p.axis.x << " " << p.axis.y << " " << p.axis.z
                              << " d " << p.offset;
        for (size_t t = 0; t < r.mesh.numFaces(); ++t) {
          if (r.segment[t] != s.id) continue;
          const Vec3 n = faceNormal(r.mesh, t);
          EXPECT_GT(dot(n, p.axis), 0.999) << "segment " << s.id;
        }
        break;
      }
      case SurfaceType::Cylinder:
        EXPECT_NEAR(p.radius, 3, eps);
        EXPECT_NEAR(std::abs(p.axis.z), 1, eps);
        EXPECT_NEAR(p.point.x, 5, eps);
        EXPECT_NEAR(p.point.y, 10, eps);
        EXPECT_NEAR(p.point.z, 15, 1e-3);  // foot of the area centroid
        break;
      case SurfaceType::Cone:
        EXPECT_NEAR(norm(p.point - Vec3{50, 0, 6}), 0, eps);
        EXPECT_NEAR(p.axis.z, -1, eps);  // from the apex into the face
        EXPECT_NEAR(p.angle, std::atan(4.0 / 6.0), eps);
        break;
      case SurfaceType::Sphere:
        EXPECT_NEAR(norm(p.point - Vec3{0, 60, 0}), 0, eps);
        EXPECT_NEAR(p.radius, 5, eps);
        EXPECT_NEAR(s.brep_area, 4 * M_PI * 25, 1e-6);
        break;
      case SurfaceType::Torus:
        EXPECT_NEAR(norm(p.point - Vec3{60, 60, 0}), 0, eps);
        EXPECT_NEAR(std::abs(p.axis.z), 1, eps);
        EXPECT_NEAR(p.radius, 8, eps);
        EXPECT_NEAR(p.radius2, 2, eps);
        break;
      default: ADD_FAILURE() << "unexpected freeform segment";
    }
  }

  // Triangles face outward (the hole's reversed face too): per-triangle
  // normals against the analytic ones, and the signed volume.
  double volume = 0;
  for (size_t t = 0; t < r.mesh.numFaces(); ++t) {
    const Vec3 &a = r.mesh.corner(t, 0), &b = r.mesh.corner(t, 1), &c = r.mesh.corner(t, 2);
    volume += dot(a, cross(b, c)) / 6;
    const StepSegment& s = r.segments[r.segment[t]];
    const Vec3 n = faceNormal(r.mesh, t), m = faceCentroid(r.mesh, t);
    if (s.type == SurfaceType::Sphere) {
      EXPECT_GT(dot(n, m - s.params.point), 0);
    }
    if (s.type == SurfaceType::Cylinder) {  // the hole: normals point at the axis
      const Vec3 radial{m.x - 5, m.y - 10, 0};
      EXPECT_LT(dot(n, radial), 0);
    }
  }
  const double exact = 10 * 20 * 30 - M_PI * 9 * 30 + M_PI * 16 * 6 / 3 + 4.0 / 3 * M_PI * 125 +
                       2 * M_PI * M_PI * 8 * 4;
  EXPECT_NEAR(volume, exact, 0.01 * exact);
}

TEST(StepFixture, SameInputSameOutput) {
  TessellateResult a = tessellateFixture();
  TessellateResult b = tessellateFixture();
  a.source = b.source = "fixture.step";  // the temporary files' names differ
  EXPECT_EQ(encodeGtJson(a), encodeGtJson(b));
  EXPECT_EQ(encodeGtText(a), encodeGtText(b));
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
}

TEST(StepFixture, StepWithoutFacesIsAnError) {
  // A valid STEP file holding only a wire edge: nothing to tessellate.
  Message::DefaultMessenger()->ChangePrinters().Clear();
  const std::string p = (fs::temp_directory_path() / ("cadseg_step_edge_" + std::to_string(::getpid()) + ".step")).string();
  STEPControl_Writer w;
  w.Transfer(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(1, 2, 3)).Edge(), STEPControl_AsIs);
  ASSERT_EQ(w.Write(p.c_str()), IFSelect_RetDone);
  EXPECT_THROW(tessellateStep(p), Error);
  fs::remove(p);
}

}  // namespace
