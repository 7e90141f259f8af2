// `cadseg batch` end to end: a folder of three meshes (one broken, failing
// alone), the JSONL, restart skipping finished parts, --shard, a worker
// killed by a signal or by --timeout, --retry-errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cadseg/io.h"
#include "test_util.h"

using namespace cadseg;
namespace fs = std::filesystem;

namespace {

std::vector<nlohmann::json> jsonl(const std::string& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> out;
  for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l));
  return out;
}

// in/a.stl (cube with ground truth), in/sub/b.stl (a bigger cube),
// in/sub/broken.stl (not a mesh).
struct Fixture {
  test::TempDir dir;
  std::string in = dir.file("in"), out = dir.file("out");
  Fixture() {
    fs::create_directories(dir.path / "in" / "sub");
    writeStlBinary(dir.file("in/a.stl"), test::unitCube());
    std::string gt;
    for (int f = 0; f < 12; ++f) gt += std::to_string(f / 2) + " plane " + std::to_string(f / 2) + "\n";
    test::writeBytes(dir.file("in/a.gt.txt"), gt);
    Mesh big = test::unitCube();
    for (Vec3& p : big.positions) p = p * 7.0;
    writeStlBinary(dir.file("in/sub/b.stl"), big);
    test::writeBytes(dir.file("in/sub/broken.stl"), "this is not a mesh");
  }
  int batch(const std::string& extra, std::string* output, const std::string& env = "") const {
    return test::runCommand(env + " " + test::cadsegBinary() + " batch " + in + " -o " + out + " --jobs 2 " + extra,
                            output);
  }
};

}  // namespace

TEST(BatchCli, ThreePartsBrokenOneFailsAloneOneLineEachAndSummary) {
  const Fixture fx;
  std::string o;
  ASSERT_EQ(fx.batch("", &o), 0) << o;
  const auto lines = jsonl(fx.out + "/batch.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["part"], "a");
  EXPECT_EQ(lines[1]["part"], "sub.b");
  EXPECT_EQ(lines[2]["part"], "sub.broken");
  EXPECT_EQ(lines[0]["status"], "ok");
  EXPECT_EQ(lines[1]["status"], "ok");
  EXPECT_EQ(lines[2]["status"], "error");
  EXPECT_FALSE(lines[2]["error"].get<std::string>().empty());
  EXPECT_EQ(lines[0]["regions"], 6);
  EXPECT_DOUBLE_EQ(lines[0]["scores"]["seg_miou"].get<double>(), 1.0);
  EXPECT_TRUE(lines[1]["scores"].is_null());
  for (const auto& j : lines)
    for (const char* k : {"part", "group", "mesh", "status", "triangles", "regions", "seconds", "scores"})
      EXPECT_TRUE(j.contains(k)) << k << " in " << j.dump();
  for (const char* f : {"a.pred.txt", "a.json", "a.ply", "sub.b.pred.txt", "sub.b.line.json"})
    EXPECT_TRUE(fs::exists(fx.out + "/" + f)) << f;
  EXPECT_NE(o.find("3 parts: 0 done before, 3 to run"), std::string::npos) << o;
  EXPECT_NE(o.find("[3/3]"), std::string::npos) << o;
  EXPECT_NE(o.find("seg_miou"), std::string::npos) << o;
  // Summary rows: group "(top)" with a's mean seg_miou 1, group "sub" with one error.
  EXPECT_NE(o.find("(top)"), std::string::npos) << o;
  EXPECT_NE(o.find("1.0000"), std::string::npos) << o;
}

TEST(BatchCli, RestartSkipsFinishedPartsAndRunsTheRest) {
  const Fixture fx;
  std::string o;
  ASSERT_EQ(fx.batch("--quiet", &o), 0) << o;
  EXPECT_EQ(o, "");
  const auto before = fs::last_write_time(fx.out + "/a.pred.txt");
  fs::remove(fx.out + "/sub.b.line.json");  // as if b had been interrupted
  ASSERT_EQ(fx.batch("", &o), 0) << o;
  EXPECT_NE(o.find("3 parts: 2 done before, 1 to run"), std::string::npos) << o;
  EXPECT_NE(o.find("sub.b: ok"), std::string::npos) << o;
  EXPECT_EQ(fs::last_write_time(fx.out + "/a.pred.txt"), before);
  EXPECT_EQ(jsonl(fx.out + "/batch.jsonl").size(), 3u);
  ASSERT_EQ(fx.batch("--retry-errors", &o), 0) << o;
  EXPECT_NE(o.find("2 done before, 1 to run"), std::string::npos) << o;
  EXPECT_NE(o.find("sub.broken: error"), std::string::npos) << o;
}

TEST(BatchCli, ShardsPartitionThePartsByIndexModuloN) {
  const Fixture fx;
  std::string o;
  ASSERT_EQ(fx.batch("--shard 0/2 --quiet", &o), 0) << o;
  ASSERT_EQ(fx.batch("--shard 1/2 --quiet", &o), 0) << o;
  const auto s0 = jsonl(fx.out + "/batch.0of2.jsonl"), s1 = jsonl(fx.out + "/batch.1of2.jsonl");
  ASSERT_EQ(s0.size(), 2u);
  ASSERT_EQ(s1.size(), 1u);
  EXPECT_EQ(s0[0]["part"], "a");
  EXPECT_EQ(s0[1]["part"], "sub.broken");
  EXPECT_EQ(s1[0]["part"], "sub.b");
  // A run without --shard finds everything done and collects all lines.
  ASSERT_EQ(fx.batch("", &o), 0) << o;
  EXPECT_NE(o.find("3 done before, 0 to run"), std::string::npos) << o;
  EXPECT_EQ(jsonl(fx.out + "/batch.jsonl").size(), 3u);
  EXPECT_NE(fx.batch("--shard 2/2", &o), 0);
  EXPECT_NE(o.find("--shard"), std::string::npos) << o;
}

TEST(BatchCli, WorkerKilledBySignalOrTimeoutIsReportedAndTheBatchGoesOn) {
  const Fixture fx;
  std::string o;
  ASSERT_EQ(fx.batch("", &o, "CADSEG_BATCH_TEST_CRASH=a"), 0) << o;
  auto lines = jsonl(fx.out + "/batch.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["status"], "error");
  EXPECT_NE(lines[0]["error"].get<std::string>().find("killed by signal 11"), std::string::npos) << lines[0].dump();
  EXPECT_EQ(lines[1]["status"], "ok");
  fs::remove_all(fx.out);
  ASSERT_EQ(fx.batch("--timeout 1", &o, "CADSEG_BATCH_TEST_HANG=sub.b"), 0) << o;
  lines = jsonl(fx.out + "/batch.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["status"], "ok");
  EXPECT_NE(lines[1]["error"].get<std::string>().find("timed out"), std::string::npos) << lines[1].dump();
}

TEST(BatchCli, UnknownFormatAndMissingInputFailBeforeAnyWork) {
  const Fixture fx;
  std::string o;
  EXPECT_EQ(fx.batch("--format vtk", &o), 2) << o;
  EXPECT_NE(o.find("vtk"), std::string::npos) << o;
  EXPECT_FALSE(fs::exists(fx.out));
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " batch " + fx.dir.file("nope") + " -o " + fx.out, &o), 2) << o;
}

TEST(BatchCli, InterruptedRunRecordsNoLineForTheRunningPartAndARerunFinishesTheRest) {
  const Fixture fx;
  std::string o;
  // sub.b hangs; a is done long before the SIGINT.
  const std::string cmd = "CADSEG_BATCH_TEST_HANG=sub.b " + test::cadsegBinary() + " batch " + fx.in + " -o " + fx.out +
                          " --jobs 1 2>&1 & p=$!; sleep 3; kill -INT $p; wait $p; echo rc=$?";
  ASSERT_EQ(test::runCommand(cmd, &o), 0) << o;
  EXPECT_NE(o.find("rc=130"), std::string::npos) << o;
  EXPECT_NE(o.find("interrupted: 1 of 3 parts done"), std::string::npos) << o;
  EXPECT_FALSE(fs::exists(fx.out + "/sub.b.line.json"));
  EXPECT_FALSE(fs::exists(fx.out + "/batch.jsonl"));
  ASSERT_EQ(fx.batch("", &o), 0) << o;
  EXPECT_NE(o.find("3 parts: 1 done before, 2 to run"), std::string::npos) << o;
  EXPECT_EQ(jsonl(fx.out + "/batch.jsonl").size(), 3u);
}
