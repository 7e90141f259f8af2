// stepDistance (src/step/distance.cpp): one STEP part's faces against
// another's, on OCCT solids with known offsets.
#include <gtest/gtest.h>

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <STEPControl_Writer.hxx>
#include <gp_Ax2.hxx>

#include <string>

#include "cadseg/error.h"
#include "cadseg/step.h"
#include "test_util.h"

using namespace cadseg;

namespace {

std::string write(const test::TempDir& dir, const std::string& name, const TopoDS_Shape& s) {
  const std::string path = dir.file(name);
  STEPControl_Writer w;
  w.Transfer(s, STEPControl_AsIs);
  w.Write(path.c_str());
  return path;
}

}  // namespace

TEST(StepDistance, APartIsOnItselfWithinTheReferenceMesh) {
  const test::TempDir dir;
  const std::string a = write(dir, "cyl.step", BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 10, 30).Shape());
  const StepDistance d = stepDistance(a, a);
  EXPECT_GT(d.points, 100u);
  EXPECT_EQ(d.far, 0u);
  EXPECT_LE(d.max, d.reference_deflection * 1.01);
  EXPECT_GT(d.reference_deflection, 0);
}

TEST(StepDistance, AThickerCylinderIsItsRadiusDifferenceAway) {
  const test::TempDir dir;
  const gp_Ax2 ax(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1));
  const std::string a = write(dir, "a.step", BRepPrimAPI_MakeCylinder(ax, 10.05, 30).Shape());
  const std::string b = write(dir, "b.step", BRepPrimAPI_MakeCylinder(ax, 10.0, 30).Shape());
  const StepDistance d = stepDistance(a, b);
  // The side is 0.05 out, and so are the caps' nodes (OCCT meshes a disk
  // from its rim); a cap point within radius 10 would lie on b's cap.
  EXPECT_NEAR(d.max, 0.05, 0.05 * 0.05 + d.reference_deflection);
  EXPECT_GT(d.mean, 0.04);
  EXPECT_LE(d.mean, d.max);
  EXPECT_EQ(d.far, 0u);
}

TEST(StepDistance, PointsBeyondReachAreFar) {
  const test::TempDir dir;
  const std::string a = write(dir, "a.step", BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape());
  const std::string b = write(dir, "b.step", BRepPrimAPI_MakeBox(gp_Pnt(5, 0, 0), 10, 10, 10).Shape());
  StepDistanceParams p;
  p.reach = 0.1;  // of b's diagonal, about 1.7
  const StepDistance d = stepDistance(a, b, p);
  EXPECT_GT(d.far, 0u);
  EXPECT_LT(d.far, d.points);
  EXPECT_NEAR(d.max, 0.1 * std::sqrt(300.0), 1e-9);
  p.reach = 0;
  EXPECT_THROW(stepDistance(a, b, p), Error);
  EXPECT_THROW(stepDistance(dir.file("missing.step"), b), Error);
}

// The input mesh's own deviation from the source beside the part's: OCCT's
// mesh of a cylinder at deflection 0.05 strays at most about that far.
TEST(StepDistance, ComparesAPartAndAMeshToOneSource) {
  const test::TempDir dir;
  const std::string a = write(dir, "cyl.step", BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 10, 30).Shape());
  TessellateParams tp;
  tp.linear_deflection = 0.05;
  const Mesh mesh = tessellateStep(a, tp).mesh;
  const SourceComparison c = compareToSource(a, mesh, a);
  EXPECT_LE(c.part.max, c.part.reference_deflection * 1.01);
  EXPECT_GT(c.mesh.max, 0.02);
  EXPECT_LE(c.mesh.max, 0.05 + c.mesh.reference_deflection);
  EXPECT_EQ(c.mesh.points, mesh.numVertices() + 4 * mesh.numFaces());
}
