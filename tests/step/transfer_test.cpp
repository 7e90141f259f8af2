// src/step/transfer.cpp: `cadseg transfer` labels a mesh export by the
// B-rep face each triangle lies on, aligned by unit scale and translation,
// and refuses a mesh that is not an export of the part.
#include <gtest/gtest.h>

#include <filesystem>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/step.h"
#include "test_util.h"

using namespace cadseg;
namespace fs = std::filesystem;

namespace {

// Fine enough that centroids lie within 3e-4 of the diagonal of the
// surface, as a CAD system's export does (OCCT's default 1e-3 does not).
TessellateParams fine() {
  TessellateParams p;
  p.linear_deflection = 1e-4;
  p.relative = true;
  p.angular_deflection = 0.2;
  return p;
}

}  // namespace

// The genuine SolidWorks export's shipped ground truth is reproduced
// exactly (the data's own transfer, data/README.md).
TEST(StepTransfer, ReproducesGenuineGroundTruth) {
  const std::string step = test::dataDir() + "/real/ps2_portable__Lower_Display_Mount_REF2009.step";
  const std::string stl = test::dataDir() + "/genuine/Lower_Display_Mount_REF2009.stl";
  if (!fs::exists(step) || !fs::exists(stl)) GTEST_SKIP() << "shared data absent";
  const TessellateResult r = transferStep(step, readMesh(stl).mesh, "Lower_Display_Mount_REF2009.stl");
  EXPECT_EQ(encodeGtText(r), test::readBytes(test::dataDir() + "/genuine/Lower_Display_Mount_REF2009.gt.txt"));
  ASSERT_TRUE(r.transfer);
  EXPECT_EQ(r.transfer->far_triangles, 0u);
  EXPECT_EQ(r.transfer->straddling_triangles, 0u);
  EXPECT_NEAR(r.transfer->translate.x, 400.7630615, 1e-3);  // the exporter moved the part
  EXPECT_LT(r.transfer->centroid_dist_max, 3e-4 * r.diagonal);
}

// OCCT's own mesh of a part, moved and converted from mm to inches, gets
// back the tessellator's labels; the plane offsets follow the mesh's frame.
TEST(StepTransfer, MovedAndScaledMeshGetsTessellatorLabels) {
  const std::string step = test::dataDir() + "/real/occt__screw.step";
  if (!fs::exists(step)) GTEST_SKIP() << "shared data absent";
  const TessellateResult t = tessellateStep(step, fine());
  Mesh moved = t.mesh;
  const Vec3 shift{120, -35, 7};
  for (Vec3& p : moved.positions) p = p / 25.4 + shift;
  const TessellateResult r = transferStep(step, moved, "screw_inches.stl");
  ASSERT_TRUE(r.transfer);
  EXPECT_NEAR(r.transfer->scale, 1 / 25.4, 1e-12);
  EXPECT_EQ(r.transfer->units, "STEP in mm, mesh in inches");
  EXPECT_EQ(r.brep_face, t.brep_face);
  EXPECT_EQ(r.segment, t.segment);
  ASSERT_EQ(r.segments.size(), t.segments.size());
  for (size_t s = 0; s < r.segments.size(); ++s) {
    EXPECT_EQ(r.segments[s].type, t.segments[s].type);
    EXPECT_EQ(r.segments[s].triangles, t.segments[s].triangles);
    if (t.segments[s].type == SurfaceType::Plane) {
      const Primitive &a = t.segments[s].params, &b = r.segments[s].params;
      EXPECT_NEAR(b.offset, a.offset / 25.4 + dot(a.axis, shift), 1e-3);
    }
    if (t.segments[s].type == SurfaceType::Cylinder) {
      EXPECT_NEAR(r.segments[s].params.radius, t.segments[s].params.radius / 25.4, 1e-6);
    }
  }
}

// Another part, or this part with a triangle moved off its surface, is
// refused with the reason.
TEST(StepTransfer, RefusesAMeshThatIsNotAnExport) {
  const std::string step = test::dataDir() + "/real/occt__screw.step";
  const std::string other = test::dataDir() + "/real/occt__bm2_ec_lever-A.stl";
  if (!fs::exists(step) || !fs::exists(other)) GTEST_SKIP() << "shared data absent";
  try {
    transferStep(step, readMesh(other).mesh, "lever.stl");
    FAIL() << "another part was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bounding boxes"), std::string::npos) << e.what();
  }
  const TessellateResult t = tessellateStep(step, fine());
  // Push one triangle's corners 1% of the diagonal inwards (the bbox stays).
  const Vec3 centre = (t.bbox_min + t.bbox_max) * 0.5;
  const size_t f = t.mesh.numFaces() / 2;
  Mesh m = t.mesh;
  for (int c = 0; c < 3; ++c) {
    m.positions.push_back(m.corner(f, c) + (centre - m.corner(f, c)) * (0.01 * t.diagonal / norm(centre - m.corner(f, c))));
    m.triangles[f][c] = uint32_t(m.positions.size() - 1);
  }
  try {
    transferStep(step, m, "dented.stl");
    FAIL() << "a triangle off the surface was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1 of " + std::to_string(m.numFaces()) + " triangles"), std::string::npos) << e.what();
  }
}

// An export with another up axis (y up: the part turned 90 degrees about x)
// is turned back: the same labels.
TEST(StepTransfer, TurnedAxesAreFound) {
  const std::string step = test::dataDir() + "/real/occt__bm2_ec_lever-A.step";
  if (!fs::exists(step)) GTEST_SKIP() << "shared data absent";
  const TessellateResult t = tessellateStep(step, fine());
  Mesh turned = t.mesh;
  for (Vec3& p : turned.positions) p = Vec3{p.x, -p.z, p.y} + Vec3{0, 40, 0};
  const TessellateResult r = transferStep(step, turned, "lever_y_up.stl");
  ASSERT_TRUE(r.transfer);
  EXPECT_EQ(r.transfer->rotation, (std::array<int, 9>{1, 0, 0, 0, 0, -1, 0, 1, 0}));
  EXPECT_EQ(r.brep_face, t.brep_face);
  EXPECT_EQ(r.segment, t.segment);
}
