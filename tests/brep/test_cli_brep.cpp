// `cadseg brep` end to end: the three outputs on a demo part (a valid closed
// solid whose STEP reads back with the B-rep's volume), and bad input:
// exit 2, one message, no STEP.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cadseg/brep.h"
#include "test_util.h"

using namespace cadseg;

TEST(BrepCli, DemoPartGivesAValidSolidStepThatReadsBack) {
  const test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " demo --part stepped_shaft --out " + dir.path.string(), &out), 0)
      << out;
  const std::string prefix = dir.file("shaft");
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " brep " + dir.file("stepped_shaft.stl") + " -o " + prefix +
                                 " --check --quiet",
                             &out),
            0)
      << out;
  EXPECT_EQ(out, "");
  std::ifstream in(prefix + ".brep.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["solids"].get<int>(), 1);
  EXPECT_TRUE(j["step_readback"]["valid"].get<bool>());
  EXPECT_NEAR(j["step_readback"]["volume"].get<double>(), j["brep_volume"].get<double>(),
              1e-6 * j["brep_volume"].get<double>());
  EXPECT_EQ(j["step_readback"]["named_faces"].get<int>(), j["faces"].get<int>());
  EXPECT_EQ(j["step_readback"]["coloured_faces"].get<int>(), j["faces"].get<int>());
  EXPECT_TRUE(std::filesystem::exists(prefix + ".roundtrip.txt"));
}

TEST(BrepCli, BadInputExitsTwoWithoutAStep) {
  const test::TempDir dir;
  test::writeBytes(dir.file("bad.stl"), "solid x\nendsolid x\n");
  std::string out;
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " brep " + dir.file("bad.stl") + " -o " + dir.file("bad"), &out), 2);
  EXPECT_NE(out.find("cadseg: error:"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.step")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.step.partial")));
}
