// `cadseg transfer`: ground truth files for a genuine export, and a refusal
// (exit 2, one message, nothing written) for a mesh of another part.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_util.h"

namespace fs = std::filesystem;
namespace test = cadseg::test;

TEST(CliTransfer, WritesGroundTruthOrRefusesWithNothingWritten) {
  const std::string step = test::dataDir() + "/real/ps2_portable__Lower_Display_Mount_REF2009.step";
  const std::string stl = test::dataDir() + "/genuine/Lower_Display_Mount_REF2009.stl";
  if (!fs::exists(step) || !fs::exists(stl)) GTEST_SKIP() << "shared data absent";
  std::string help;
  test::runCommand(test::cadsegBinary() + " --help", &help);
  if (help.find("transfer") == std::string::npos) GTEST_SKIP() << "built without OCCT";
  test::TempDir dir;
  const std::string prefix = (dir.path / "ldm").string();
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " transfer " + step + " " + stl + " -o " + prefix, &out), 0) << out;
  EXPECT_NE(out.find("7996 triangles on 52 segments"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(prefix + ".gt.txt"));
  EXPECT_TRUE(fs::exists(prefix + ".gt.json"));

  const std::string other = test::dataDir() + "/real/occt__screw.stl";
  const std::string bad = (dir.path / "bad").string();
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " transfer " + step + " " + other + " -o " + bad, &out), 2);
  EXPECT_NE(out.find("cadseg: error: "), std::string::npos) << out;
  EXPECT_NE(out.find("bounding boxes"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(bad + ".gt.txt"));
  EXPECT_FALSE(fs::exists(bad + ".gt.json"));
}
