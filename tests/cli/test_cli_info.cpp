// `cadseg info` end to end: JSON keys, exit codes, messages; `cadseg --version`.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cadseg/io.h"
#include "cadseg/version.h"
#include "test_util.h"

using namespace cadseg;

TEST(CliInfo, JsonHasTheDocumentedKeys) {
  test::TempDir dir;
  writeStlBinary(dir.file("cube.stl"), test::unitCube());
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " info --json " + dir.file("cube.stl"), &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["non_manifold_edges"], 0);
  EXPECT_EQ(j["degenerate_triangles"], 0);
  EXPECT_EQ(j["components"], 1);
}

TEST(CliInfo, BadInputExitsTwoWithOneMessage) {
  test::TempDir dir;
  test::writeBytes(dir.file("empty.stl"), "");
  std::string out;
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " info " + dir.file("empty.stl"), &out), 2);
  EXPECT_NE(out.find("empty.stl"), std::string::npos) << out;
  EXPECT_EQ(out.find("error"), out.rfind("error")) << "message printed more than once: " << out;
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " info " + dir.file("missing.stl"), &out), 2);
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " info", &out), 2);
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " nosuchverb", &out), 2);
}

TEST(CliInfo, HelpListsTheVerb) {
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " --help", &out), 0);
  EXPECT_NE(out.find("info"), std::string::npos);
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " info --help", &out), 0);
  EXPECT_NE(out.find("--weld-tolerance"), std::string::npos);
}

TEST(CliInfo, VersionIsTheLibraryVersion) {
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " --version", &out), 0) << out;
  EXPECT_EQ(out, std::string("cadseg ") + cadseg::version() + "\n");
  EXPECT_EQ(std::string(cadseg::version()), std::to_string(CADSEG_VERSION_MAJOR) + "." +
                                                std::to_string(CADSEG_VERSION_MINOR) + "." +
                                                std::to_string(CADSEG_VERSION_PATCH));
}
