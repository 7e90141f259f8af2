#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/report.h"
#include "mesh_builder.h"

using namespace cadseg;

TEST(Report, PredictionsOneLinePerFaceUnassignedIsFreeform) {
  Segmentation seg;
  seg.region_of_face = {0, -1, 1, 0};
  seg.regions.resize(2);
  seg.regions[0].type = SurfaceType::Plane;
  seg.regions[1].type = SurfaceType::Cylinder;
  EXPECT_EQ(encodePredictions(seg), "0 plane\n-1 freeform\n1 cylinder\n0 plane\n");
  const std::vector<uint8_t> rgb = regionFaceColors(seg);
  ASSERT_EQ(rgb.size(), 12u);
  const auto c0 = regionColor(0);
  EXPECT_EQ(rgb[9], c0[0]);
  EXPECT_EQ(rgb[11], c0[2]);
}

TEST(Report, CubeReportHasSixPlanesWithFitsAndTimingsLast) {
  const Mesh cube = test::unitCube();
  const Segmentation seg = segment(cube);
  ReportInput in;
  in.file = "cube.stl";
  in.format = "stl-binary";
  in.info = meshInfo(cube, buildAdjacency(cube));
  in.total_seconds = 1.5;
  const auto j = nlohmann::ordered_json::parse(encodeReport(seg, {}, in));
  EXPECT_EQ(j["input"]["triangles"], 12);
  EXPECT_EQ(j["stats"]["regions"], 6);
  EXPECT_EQ(j["stats"]["regions_by_type"]["plane"], 6);
  ASSERT_EQ(j["regions"].size(), 6u);
  for (const auto& r : j["regions"]) {
    EXPECT_EQ(r["type"], "plane");
    EXPECT_EQ(r["faces"], 2);
    EXPECT_NEAR(r["area"].get<double>(), 1.0, 1e-12);
    const double d = std::abs(r["params"]["d"].get<double>());
    EXPECT_TRUE(d < 1e-9 || std::abs(d - 1) < 1e-9) << d;
    EXPECT_EQ(r["neighbours"].size(), 4u);
  }
  EXPECT_EQ(j.back()["total"], 1.5);  // timings is the last member
  EXPECT_EQ(std::prev(j.end()).key(), "timings");
}
