// `cadseg split` end to end (apps/cli/cmd_split.cpp): its files, its
// summary, and --quiet.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "test_util.h"

using namespace cadseg;

namespace {

TEST(CliSplit, QuietPrintsNothingAndWritesTheSameFiles) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " demo --part box --out " + dir.path.string(), &out), 0) << out;
  const std::string stl = dir.file("box.stl");
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " split " + stl + " -o " + dir.file("loud"), &out), 0) << out;
  EXPECT_NE(out.find("faces"), std::string::npos) << out;
  EXPECT_NE(out.find("dense"), std::string::npos) << out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " split --quiet --plot " + stl + " -o " + dir.file("quiet"), &out),
            0)
      << out;
  EXPECT_EQ(out, "");
  const std::string loud = test::readBytes(dir.file("loud.split.txt"));
  EXPECT_EQ(test::readBytes(dir.file("quiet.split.txt")), loud);
  EXPECT_GT(std::count(loud.begin(), loud.end(), '\n'), 0);
  EXPECT_TRUE(std::filesystem::exists(dir.file("quiet.split.ply")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("quiet.logm.svg")));
}

}  // namespace
