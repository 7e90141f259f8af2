// One batch part (cadseg/batch.h): part lists of folders and manifests,
// runBatchPart's outputs and JSON line, a bad part failing alone.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cadseg/batch.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "test_util.h"

using namespace cadseg;
namespace fs = std::filesystem;

namespace {

void touch(const fs::path& p, const std::string& bytes = "x") {
  fs::create_directories(p.parent_path());
  test::writeBytes(p.string(), bytes);
}

// The cube's ground truth: its six sides, two triangles each, in face order.
std::string cubeGt() {
  std::string s;
  for (int f = 0; f < 12; ++f) s += std::to_string(f / 2) + " plane " + std::to_string(f / 2) + "\n";
  return s;
}

}  // namespace

TEST(Batch, FolderPartsAreSortedNamedByRelativePathWithGroundTruth) {
  const test::TempDir d;
  touch(d.path / "real" / "abc.stl");
  touch(d.path / "real" / "abc.gt.txt");
  touch(d.path / "b.STL");
  touch(d.path / "real" / "deep" / "x.obj");
  touch(d.path / ".hidden.stl");
  touch(d.path / ".cache" / "y.stl");
  touch(d.path / "notes.txt");
  const auto parts = listBatchParts(d.path.string());
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].name, "b");
  EXPECT_EQ(parts[0].group, "");
  EXPECT_EQ(parts[0].gt_path, "");
  EXPECT_EQ(parts[1].name, "real.abc");
  EXPECT_EQ(parts[1].group, "real");
  EXPECT_EQ(parts[1].gt_path, (d.path / "real" / "abc.gt.txt").string());
  EXPECT_EQ(parts[1].mesh_path, (d.path / "real" / "abc.stl").string());
  EXPECT_EQ(parts[2].name, "real.deep.x");
}

TEST(Batch, ClashingNamesEmptyFoldersAndMissingInputsAreErrors) {
  const test::TempDir d;
  EXPECT_THROW(listBatchParts(d.path.string()), Error);
  EXPECT_THROW(listBatchParts(d.file("nope")), Error);
  touch(d.path / "a.stl");
  touch(d.path / "a.obj");
  try {
    listBatchParts(d.path.string());
    FAIL() << "clash accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'a'"), std::string::npos) << e.what();
  }
}

TEST(Batch, ManifestPathsAreRelativeToItsFolderWithComments) {
  const test::TempDir d;
  touch(d.path / "m" / "p" / "q.stl");
  touch(d.path / "m" / "p" / "q.gt.txt");
  touch(d.path / "m" / "list.txt", "# parts\n p/q.stl  \n\nmissing.off # fails when run\n");
  const auto parts = listBatchParts(d.file("m/list.txt"));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "p.q");
  EXPECT_EQ(parts[0].group, "p");
  EXPECT_FALSE(parts[0].gt_path.empty());
  EXPECT_EQ(parts[1].name, "missing");
  EXPECT_EQ(parts[1].mesh_path, (d.path / "m" / "missing.off").string());
}

TEST(Batch, PartWritesOutputsThenItsLineWithScores) {
  const test::TempDir d;
  writeStlBinary(d.file("cube.stl"), test::unitCube());
  test::writeBytes(d.file("cube.gt.txt"), cubeGt());
  fs::create_directories(d.path / "out");
  BatchOptions opt;
  opt.out_dir = d.file("out");
  opt.formats = {"msh"};
  const BatchPart part = listBatchParts(d.path.string()).at(0);
  EXPECT_EQ(batchDoneLine(part, opt), "");
  const std::string line = runBatchPart(part, opt);
  EXPECT_EQ(batchDoneLine(part, opt), line);
  for (const char* ext : {".pred.txt", ".json", ".ply", ".msh", ".line.json"})
    EXPECT_TRUE(fs::exists(d.file(std::string("out/cube") + ext))) << ext;
  const auto j = nlohmann::ordered_json::parse(line);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"part", "group", "mesh", "status", "triangles", "regions", "seconds",
                                            "scores"}));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["regions"], 6);
  EXPECT_DOUBLE_EQ(j["scores"]["seg_miou"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["scores"]["type_acc"].get<double>(), 1.0);
  EXPECT_EQ(j["scores"]["n_gt"], 6);
}

TEST(Batch, BadPartFailsAloneWithItsMessage) {
  const test::TempDir d;
  test::writeBytes(d.file("broken.stl"), "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 nan\n");
  BatchOptions opt;
  opt.out_dir = d.path.string();
  BatchPart part{"broken", d.file("broken.stl"), "", ""};
  const auto j = nlohmann::json::parse(runBatchPart(part, opt));
  EXPECT_EQ(j["status"], "error");
  EXPECT_TRUE(j["triangles"].is_null());
  EXPECT_TRUE(j["scores"].is_null());
  EXPECT_NE(j["error"].get<std::string>().find("broken.stl"), std::string::npos) << j.dump();
  EXPECT_FALSE(batchDoneLine(part, opt).empty());
  EXPECT_FALSE(fs::exists(d.file("broken.pred.txt")));
  opt.formats = {"vtk"};
  const auto k = nlohmann::json::parse(runBatchPart(part, opt));
  EXPECT_NE(k["error"].get<std::string>().find("vtk"), std::string::npos);
}
