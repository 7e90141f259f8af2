// apps/cli/main.cpp and common.cpp: `cadseg` itself loads no Open CASCADE
// library; its STEP verbs run in the cadseg-occt helper beside it, and a
// `cadseg` without its helper says so (exit 2) instead of crashing.
#include <gtest/gtest.h>

#include <filesystem>

#include "cadseg/synth.h"
#include "cadseg/io.h"
#include "test_util.h"

using namespace cadseg;

namespace {

std::filesystem::path helperBeside() {
  return std::filesystem::path(test::cadsegBinary()).parent_path() / "cadseg-occt";
}

}  // namespace

TEST(CliMain, TheToolLoadsNoOcctLibrary) {
  if (!std::filesystem::exists(helperBeside())) GTEST_SKIP() << "built without Open CASCADE";
  std::string out;
  ASSERT_EQ(test::runCommand("ldd '" + test::cadsegBinary() + "'", &out), 0) << out;
  EXPECT_EQ(out.find("libTK"), std::string::npos) << out;
  ASSERT_EQ(test::runCommand("ldd '" + helperBeside().string() + "'", &out), 0) << out;
  EXPECT_NE(out.find("libTKernel"), std::string::npos) << out;
}

TEST(CliMain, StepVerbsRunThroughTheHelperOrSayItIsMissing) {
  if (!std::filesystem::exists(helperBeside())) GTEST_SKIP() << "built without Open CASCADE";
  test::TempDir dir;
  writeStlBinary(dir.file("part.stl"), steppedShaft().mesh);
  // Through the helper: a B-rep of the part, written as STEP, meshed back.
  std::string out;
  ASSERT_EQ(test::runCommand("'" + test::cadsegBinary() + "' brep " + dir.file("part.stl") + " -o " +
                                 dir.file("b") + " --quiet",
                             &out),
            0)
      << out;
  ASSERT_EQ(test::runCommand("'" + test::cadsegBinary() + "' tessellate " + dir.file("b.step") + " -o " +
                                 dir.file("t") + " --quiet",
                             &out),
            0)
      << out;
  EXPECT_GT(readMesh(dir.file("t.stl")).mesh.numFaces(), 20u);
  // A copy of `cadseg` with no helper beside it (or in ../libexec/cadseg):
  // the verb still parses, then fails with one message, exit 2, no output.
  const std::string lone = dir.file("cadseg");
  std::filesystem::copy_file(test::cadsegBinary(), lone);
  EXPECT_EQ(test::runCommand("'" + lone + "' tessellate " + dir.file("b.step") + " -o " + dir.file("u"), &out), 2);
  EXPECT_NE(out.find("cadseg-occt, which is missing"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir.file("u.stl")));
  EXPECT_EQ(test::runCommand("'" + lone + "' tessellate --help", &out), 0) << out;
  EXPECT_NE(out.find("--angular-deflection"), std::string::npos) << out;
  EXPECT_EQ(test::runCommand("'" + lone + "' --version", &out), 0) << out;
}
