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
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"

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
