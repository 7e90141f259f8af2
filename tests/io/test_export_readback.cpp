// Issue 18: every `segment --format` output read back by a reader that shares
// no code with cadseg (tests/io/read_exports.py: Gmsh's Python API and meshio
// for .msh, a plain PLY parser, zipfile + xml.etree for .3mf, a plain STL
// parser matching triangles to the input by their corners), per face against
// PREFIX.pred.txt. Runs Debian's python3 (CADSEG_DEBIAN_PYTHON3, with
// python3-gmsh and python3-meshio from scripts/install-deps.sh).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_util.h"

namespace {

using cadseg::test::runCommand;

std::string python() { return CADSEG_DEBIAN_PYTHON3; }
std::string script() { return std::string(CADSEG_SOURCE_DIR) + "/tests/io/read_exports.py"; }

// Segments mesh into dir with every format and runs the readers.
void segmentAndReadBack(const std::string& mesh, const cadseg::test::TempDir& dir) {
  const std::string prefix = dir.file("out");
  std::string out;
  ASSERT_EQ(runCommand(cadseg::test::cadsegBinary() + " segment --quiet " + mesh + " -o " + prefix +
                           " --format stl,msh --format 3mf",
                       &out),
            0)
      << out;
  for (const char* ext : {".pred.txt", ".json", ".ply", ".regions.stl", ".msh", ".3mf"})
    ASSERT_TRUE(std::filesystem::exists(prefix + ext)) << ext;
  ASSERT_EQ(runCommand(python() + " " + script() + " " + mesh + " " + prefix, &out), 0) << out;
  EXPECT_NE(out.find("ok: "), std::string::npos) << out;
}

}  // namespace

TEST(ExportReadback, DemoPartEveryFormatAgreesWithPred) {
  if (python().empty()) GTEST_SKIP() << "no /usr/bin/python3 (Debian's, with python3-gmsh and python3-meshio)";
  const cadseg::test::TempDir dir;
  std::string out;
  ASSERT_EQ(runCommand(cadseg::test::cadsegBinary() + " demo --part filleted_block --out " + dir.path.string(), &out), 0)
      << out;
  segmentAndReadBack(dir.file("filleted_block.stl"), dir);
}

TEST(ExportReadback, SharedMeshesEveryFormatAgreesWithPred) {
  if (python().empty()) GTEST_SKIP() << "no /usr/bin/python3 (Debian's, with python3-gmsh and python3-meshio)";
  if (!cadseg::test::haveData()) GTEST_SKIP() << "no shared data";
  // Small ones of each folder (bench/check-formats.sh checks all of them).
  for (const char* m : {"real/mfcad__0-4-9-9-10-23.stl", "real/kicad__MMCX_Molex_73415-1471_Vertical.stl",
                        "genuine/featuretype.stl", "synth/s1.stl"}) {
    SCOPED_TRACE(m);
    const cadseg::test::TempDir dir;
    segmentAndReadBack(cadseg::test::dataDir() + "/" + m, dir);
  }
}

TEST(ExportReadback, ReaderCatchesAWrongRegion) {
  if (python().empty()) GTEST_SKIP() << "no /usr/bin/python3";
  const cadseg::test::TempDir dir;
  std::string out;
  ASSERT_EQ(runCommand(cadseg::test::cadsegBinary() + " demo --part filleted_block --out " + dir.path.string(), &out), 0);
  const std::string mesh = dir.file("filleted_block.stl"), prefix = dir.file("out");
  ASSERT_EQ(runCommand(cadseg::test::cadsegBinary() + " segment --quiet " + mesh + " -o " + prefix +
                           " --format stl,msh,3mf", &out), 0) << out;
  // Relabel the first face in pred.txt: the readers must now disagree.
  std::ifstream in(prefix + ".pred.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string pred = ss.str();
  pred.replace(0, pred.find('\n'), "99999 plane");
  cadseg::test::writeBytes(prefix + ".pred.txt", pred);
  EXPECT_EQ(runCommand(python() + " " + script() + " " + mesh + " " + prefix, &out), 1) << out;
  EXPECT_NE(out.find("MISMATCH"), std::string::npos) << out;
}
