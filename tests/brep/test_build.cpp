// buildBrep on the analytic fixtures: a valid closed solid, the exact volume,
// one face per region of the region's type, and the round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "cadseg/brep.h"
#include "cadseg/error.h"
#include "cadseg/eval.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"
#include "test_util.h"

using namespace cadseg;

namespace {

struct Built {
  Fixture fx;
  Segmentation seg;
  BrepResult r;
};

Built build(Fixture fx) {
  Built b{std::move(fx), {}, {}};
  b.seg = segment(b.fx.mesh);
  b.r = buildBrep(b.fx.mesh, b.seg);
  return b;
}

// Each region one face of its type; no faceted region unless freeform.
void expectOneFacePerRegion(const Built& b) {
  ASSERT_EQ(b.r.regions.size(), b.seg.regions.size());
  for (size_t i = 0; i < b.seg.regions.size(); ++i) {
    EXPECT_EQ(b.r.regions[i].type, b.seg.regions[i].type) << "region " << i;
    if (b.seg.regions[i].type == SurfaceType::Freeform) continue;
    EXPECT_FALSE(b.r.regions[i].faceted) << "region " << i << " " << toString(b.seg.regions[i].type);
    EXPECT_EQ(b.r.regions[i].brep_faces, 1u) << "region " << i;
  }
}

void expectValidSolid(const Built& b) {
  EXPECT_TRUE(b.r.valid);
  EXPECT_EQ(b.r.solids, 1u);
  EXPECT_EQ(b.r.shells, 1u);
  expectOneFacePerRegion(b);
}

// seg_miou of the round-trip labels against the fixture's ground truth.
Scores roundTrip(const Built& b, const std::vector<int32_t>& labels) {
  std::vector<int64_t> gt(b.fx.segment.begin(), b.fx.segment.end()), pred(labels.begin(), labels.end());
  std::vector<std::string> gt_t, pred_t;
  for (size_t f = 0; f < gt.size(); ++f) {
    gt_t.push_back(toString(b.fx.type[f]));
    pred_t.push_back(labels[f] >= 0 ? toString(b.seg.regions[labels[f]].type) : "freeform");
  }
  return score(gt, gt_t, pred, pred_t, scorerAreas(b.fx.mesh));
}

// buildBrep on a shared mesh (read and welded as the CLI does), segmented
// with default parameters.
BrepResult buildShared(const std::string& relative, const PipelineParams& p = {}) {
  const Mesh mesh = weld(readMesh(test::dataDir() + "/" + relative).mesh).mesh;
  return buildBrep(mesh, segment(mesh, p));
}

size_t warningsWith(const BrepResult& r, const std::string& text) {
  size_t n = 0;
  for (const std::string& w : r.warnings) n += w.find(text) != std::string::npos;
  return n;
}

}  // namespace

TEST(BrepBuild, BoxIsAValidSolidOfSixPlanesWithTheExactVolume) {
  const Built b = build(box(40, 30, 20));
  EXPECT_TRUE(b.r.valid);
  EXPECT_TRUE(b.r.closed);
  EXPECT_EQ(b.r.solids, 1u);
  EXPECT_EQ(b.r.faces, 6u);
  EXPECT_EQ(b.r.edges_line, 12u);
  EXPECT_EQ(b.r.faceted_faces, 0u);
  EXPECT_NEAR(b.r.brep_volume, 24000.0, 24000.0 * 1e-9);
  expectOneFacePerRegion(b);
  EXPECT_LE(b.r.mesh_to_brep_max, 1e-9);
}

TEST(BrepBuild, CylinderGetsCircularEdgesAndTheExactVolume) {
  const double r = 20, h = 40;
  const Built b = build(cylinder(r, h, 256));
  EXPECT_TRUE(b.r.valid);
  EXPECT_EQ(b.r.solids, 1u);
  EXPECT_EQ(b.r.faces, 3u);
  EXPECT_EQ(b.r.edges_circle, 2u);
  expectOneFacePerRegion(b);
  const double exact = M_PI * r * r * h;
  EXPECT_NEAR(b.r.brep_volume, exact, exact * 1e-3);
  // The mesh, chords inside the circle, has less volume than the solid.
  EXPECT_GT(b.r.brep_volume, b.r.mesh_volume);
}

TEST(BrepBuild, SphereIsOneNaturalBoundsFace) {
  const Built b = build(sphere(10));
  ASSERT_EQ(b.seg.regions.size(), 1u);
  EXPECT_TRUE(b.r.valid);
  EXPECT_EQ(b.r.solids, 1u);
  EXPECT_EQ(b.r.faces, 1u);
  const double exact = 4.0 / 3.0 * M_PI * 1000;
  EXPECT_NEAR(b.r.brep_volume, exact, exact * 1e-3);
}

// A whole torus (no boundary loop): one face on the torus's natural bounds,
// not on the v window a bounded torus face is trimmed to (it was faceted).
TEST(BrepBuild, TorusIsOneNaturalBoundsFace) {
  const Built b = build(torus(30, 10));
  ASSERT_EQ(b.seg.regions.size(), 1u);
  EXPECT_TRUE(b.r.valid);
  EXPECT_EQ(b.r.solids, 1u);
  EXPECT_EQ(b.r.faces, 1u);
  EXPECT_EQ(b.r.faceted_regions, 0u);
  const double exact = 2 * M_PI * M_PI * 30 * 10 * 10;
  EXPECT_NEAR(b.r.brep_volume, exact, exact * 1e-3);
}

TEST(BrepBuild, SteppedShaftIsAValidSolid) {
  const Built b = build(steppedShaft());
  expectValidSolid(b);
  const double exact = M_PI * (20.0 * 20 * 30 + 12.0 * 12 * 40);
  EXPECT_NEAR(b.r.brep_volume, exact, exact * 1e-3);
}

TEST(BrepBuild, FilletedBlockRoundTripKeepsTheSegmentation) {
  const Built b = build(filletedBlock());
  expectValidSolid(b);
  EXPECT_NEAR(b.r.brep_volume, b.r.mesh_volume, std::fabs(b.r.mesh_volume) * 1e-3);
  const Scores direct = roundTrip(b, b.seg.region_of_face);
  const Scores rt = roundTrip(b, b.r.face_of_triangle);
  EXPECT_GE(rt.seg_miou, 0.97 * direct.seg_miou);
}

TEST(BrepBuild, WritesStepAndJson) {
  const Built b = build(box());
  const std::string p = (std::filesystem::temp_directory_path() / ("cadseg_brep_" + std::to_string(::getpid()) + ".step")).string();
  writeBrepStep(b.r, p);
  std::ifstream in(p);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "ISO-10303-21;");
  std::filesystem::remove(p);
  const std::string j = encodeBrepJson(b.r);
  EXPECT_NE(j.find("\"valid\": true"), std::string::npos);
  EXPECT_THROW(writeBrepStep(b.r, "/nonexistent-folder/x.step"), Error);
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-folder/x.step.partial"));
}

TEST(BrepBuild, MismatchedSegmentationIsAnError) {
  const Fixture fx = box();
  Segmentation seg = segment(fx.mesh);
  seg.region_of_face.pop_back();
  EXPECT_THROW(buildBrep(fx.mesh, seg), Error);
}

// synth/s44 segmented without typing.absorb_tiny and claim_exact and with 4
// merge rounds (the defaults when the case was found; its tiny regions are
// those that made it, and 16 rounds or the claims merge them): boundary vertices of a few regions project
// onto one point, so a chain has a zero-length segment with no edge. Such a
// face is faceted with that reason (it crashed OCCT's wire builder before),
// and the B-rep stays a valid solid.
TEST(BrepBuild, DegenerateBoundaryEdgeFacetsTheFaceInsteadOfCrashing) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  PipelineParams p;
  p.typing.absorb_tiny = false;
  p.typing.merge_rounds = 4;
  p.typing.claim_exact = false;
  const BrepResult r = buildShared("synth/s44.stl", p);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.solids, 1u);
  EXPECT_GE(warningsWith(r, "a boundary edge is degenerate"), 1u);
}

// real/occt__as1_motor: a cone face whose one loop runs around its axis sent
// OCCT 7.6's ShapeFix_Face into its periodic-degenerated fix, which crashed
// on the null reshape context. The B-rep is now built (an open mesh: shells).
TEST(BrepBuild, ConeLoopAroundTheAxisIsBuiltWithoutCrashing) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  const BrepResult r = buildShared("real/occt__as1_motor.stl");
  EXPECT_GT(r.shells, 0u);
  size_t faces = 0;
  for (const BrepFaceReport& f : r.regions) faces += f.brep_faces;
  EXPECT_EQ(faces, r.faces);
  EXPECT_LT(r.faceted_regions, r.regions.size() / 10);
}

// real/ps2_portable__PS2_Heatsink_REF3000: two plane faces check when built
// but fail in the assembled solid (edges healed by later neighbours, faces
// remade by sewing); their regions are faceted and the solid is valid.
TEST(BrepBuild, FacesFailingInTheAssembledBRepAreFacetedUntilItIsValid) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  const BrepResult r = buildShared("real/ps2_portable__PS2_Heatsink_REF3000.stl");
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.solids, 1u);
  EXPECT_GE(warningsWith(r, "fails BRepCheck in the assembled B-rep"), 1u);
  EXPECT_LE(r.faceted_regions, 5u);
}

// The round trip on fixtures whose regions are exact: every triangle lies
// on its own region's face.
TEST(BrepBuild, RoundTripGivesEachTriangleItsOwnRegionOnExactFixtures) {
  for (const char* name : {"cylinder256", "stepped_shaft", "capsule", "cone", "torus", "filleted_block"}) {
    const Built b = build(makeFixture(name));
    size_t other = 0;
    for (size_t f = 0; f < b.r.face_of_triangle.size(); ++f) other += b.r.face_of_triangle[f] != b.seg.region_of_face[f];
    EXPECT_EQ(other, 0u) << name;
  }
}

// synth/s21's tori and so_arm100's cylinders: a centroid's (u, v) can come a
// period away from where the face's pcurves run; it was counted outside its
// own face (228 of 996 and 588 of 6,690 triangles relabelled).
TEST(BrepBuild, RoundTripFindsPeriodicFacesAPeriodAway) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  for (const char* rel : {"synth/s21.stl", "real/so_arm100__Upper_arm_SO101.stl"}) {
    const Mesh mesh = weld(readMesh(test::dataDir() + "/" + rel).mesh).mesh;
    const Segmentation seg = segment(mesh);
    const BrepResult r = buildBrep(mesh, seg);
    size_t other = 0;
    for (size_t f = 0; f < mesh.numFaces(); ++f) other += r.face_of_triangle[f] != seg.region_of_face[f];
    EXPECT_EQ(other, 0u) << rel;
  }
}

// synth/s24: a fillet torus's face checked valid but bounded the band beside
// its region (469.5 against the triangles' 346.7), so the solid's volume
// was 1.3% off its source. The face's area now has to match its triangles'.
// Without typing.claim_exact, the default when the case was found: with it
// the case no longer arises on s24.
TEST(BrepBuild, AFaceBoundingAnotherPartOfItsSurfaceFails) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  PipelineParams p;
  p.typing.claim_exact = false;
  const BrepResult r = buildShared("synth/s24.stl", p);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.solids, 1u);
  EXPECT_GE(warningsWith(r, "bounds another part of its surface"), 1u);
  EXPECT_NEAR(r.brep_volume, r.mesh_volume, 2e-3 * r.mesh_volume);
}
