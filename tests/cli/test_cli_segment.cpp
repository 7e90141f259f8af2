// `cadseg segment` / `cadseg params` end to end (issue 6 acceptance): the
// three outputs and their contents, determinism across runs, thread counts and
// seeds, the parameter file round trip, and every verb's --help.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cadseg/io.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

namespace {

std::string readAll(const std::string& path) { return test::readBytes(path); }

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// `cadseg demo --part NAME` into dir; returns the STL path.
std::string demoPart(const test::TempDir& dir, const std::string& name) {
  std::string out;
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " demo --part " + name + " --out " + dir.path.string(), &out), 0)
      << out;
  return dir.file(name + ".stl");
}

int segmentCmd(const std::string& mesh, const std::string& prefix, const std::string& extra = "",
               std::string* out = nullptr) {
  std::string o;
  const int rc = test::runCommand(test::cadsegBinary() + " segment --quiet " + mesh + " -o " + prefix + " " + extra, &o);
  if (out) *out = o;
  return rc;
}

nlohmann::json jsonWithoutTimings(const std::string& path) {
  auto j = nlohmann::json::parse(readAll(path));
  j.erase("timings");
  return j;
}

struct Pred {
  std::vector<int64_t> id;
  std::vector<std::string> type;
};

Pred parsePred(const std::string& path) {
  Pred p;
  for (const std::string& l : lines(readAll(path))) {
    std::istringstream in(l);
    int64_t id;
    std::string t, rest;
    EXPECT_TRUE(bool(in >> id >> t)) << "bad line '" << l << "' in " << path;
    EXPECT_FALSE(bool(in >> rest)) << "extra column in '" << l << "'";
    p.id.push_back(id);
    p.type.push_back(t);
  }
  return p;
}

// Same partition and types, whatever the region numbering.
::testing::AssertionResult samePartition(const Pred& a, const Pred& b) {
  if (a.id.size() != b.id.size()) return ::testing::AssertionFailure() << "face counts differ";
  std::map<int64_t, int64_t> ab, ba;
  for (size_t f = 0; f < a.id.size(); ++f) {
    if (a.type[f] != b.type[f])
      return ::testing::AssertionFailure() << "face " << f << ": type " << a.type[f] << " vs " << b.type[f];
    auto [i, new_a] = ab.emplace(a.id[f], b.id[f]);
    auto [k, new_b] = ba.emplace(b.id[f], a.id[f]);
    if (i->second != b.id[f] || k->second != a.id[f])
      return ::testing::AssertionFailure() << "face " << f << ": regions " << a.id[f] << "/" << b.id[f]
                                           << " do not correspond one to one";
  }
  return ::testing::AssertionSuccess();
}

// Checks the three (four) outputs of one run against each other and the mesh.
void checkOutputs(const std::string& mesh_path, const std::string& prefix, bool obj) {
  SCOPED_TRACE(mesh_path);
  const ReadResult in = readMesh(mesh_path);
  const size_t nf = in.mesh.numFaces();
  ASSERT_GT(nf, 0u);

  // pred.txt: one `<id> <type>` line per triangle, valid types.
  const Pred pred = parsePred(prefix + ".pred.txt");
  ASSERT_EQ(pred.id.size(), nf);
  const std::set<std::string> types = {"plane", "cylinder", "cone", "sphere", "torus", "freeform"};
  for (size_t f = 0; f < nf; ++f) {
    EXPECT_TRUE(types.count(pred.type[f])) << "face " << f << ": type '" << pred.type[f] << "'";
    EXPECT_GE(pred.id[f], 0) << "face " << f;
  }

  // PLY reads back with the same faces.
  const ReadResult ply = readMesh(prefix + ".ply");
  EXPECT_EQ(ply.mesh.numFaces(), nf);
  // The PLY holds the welded mesh `cadseg segment` worked on, faces in input order.
  const Mesh welded = weld(in.mesh).mesh;
  EXPECT_EQ(ply.mesh.triangles, welded.triangles);
  EXPECT_EQ(ply.mesh.numVertices(), welded.numVertices());

  // JSON: documented keys; regions consistent with pred.txt.
  const auto j = nlohmann::json::parse(readAll(prefix + ".json"));
  ASSERT_TRUE(j.contains("parameters") && j["parameters"].is_object());
  for (const char* s : {"split", "sparse", "curvature", "meanshift", "typing"})
    EXPECT_TRUE(j["parameters"].contains(s)) << s;
  for (const char* k : {"f", "f_d", "r_s", "r_d", "n_f"}) {
    ASSERT_TRUE(j["stats"].contains(k)) << k;
    EXPECT_TRUE(j["stats"][k].is_number_unsigned()) << k;
  }
  EXPECT_EQ(j["stats"]["f"].get<size_t>(), nf);
  EXPECT_LE(j["stats"]["f_d"].get<size_t>(), nf);
  for (const char* k : {"T_c", "T_s", "T_u", "T_m"}) {
    ASSERT_TRUE(j["timings"].contains(k)) << k;
    EXPECT_TRUE(j["timings"][k].is_number()) << k;
    EXPECT_GE(j["timings"][k].get<double>(), 0.0) << k;
  }
  // Typing's passes that always run, each timed.
  for (const char* k : {"bodies", "type", "graph", "refit"}) {
    ASSERT_TRUE(j["timings"]["typing_passes"].contains(k)) << k;
    EXPECT_GE(j["timings"]["typing_passes"][k].get<double>(), 0.0) << k;
  }
  const auto& regions = j["regions"];
  ASSERT_TRUE(regions.is_array());
  ASSERT_GT(regions.size(), 0u);
  EXPECT_EQ(j["stats"]["regions"].get<size_t>(), regions.size());
  std::vector<size_t> faces_of(regions.size(), 0);
  for (size_t f = 0; f < nf; ++f) {
    ASSERT_LT(size_t(pred.id[f]), regions.size()) << "face " << f;
    faces_of[pred.id[f]]++;
    EXPECT_EQ(regions[pred.id[f]]["type"], pred.type[f]) << "face " << f;
  }
  size_t sum = 0;
  double area = 0;
  for (size_t i = 0; i < regions.size(); ++i) {
    const auto& r = regions[i];
    SCOPED_TRACE("region " + std::to_string(i));
    for (const char* k : {"id", "type", "faces", "area", "params", "rms", "neighbours"})
      ASSERT_TRUE(r.contains(k)) << k;
    EXPECT_EQ(r["id"].get<size_t>(), i);
    EXPECT_TRUE(types.count(r["type"].get<std::string>()));
    EXPECT_EQ(r["faces"].get<size_t>(), faces_of[i]);
    EXPECT_GT(r["area"].get<double>(), 0.0);
    EXPECT_TRUE(r["params"].is_object());
    EXPECT_TRUE(r["rms"].is_number());
    EXPECT_GE(r["rms"].get<double>(), 0.0);
    const std::string t = r["type"];
    if (t == "plane") {
      EXPECT_TRUE(r["params"].contains("normal"));
    } else if (t == "cylinder" || t == "sphere") {
      EXPECT_TRUE(r["params"].contains("radius"));
    } else if (t == "cone") {
      EXPECT_TRUE(r["params"].contains("half_angle"));
    } else if (t == "torus") {
      EXPECT_TRUE(r["params"].contains("major") && r["params"].contains("minor"));
    }
    ASSERT_TRUE(r["neighbours"].is_array());
    for (const auto& n : r["neighbours"]) {
      const size_t k = n.get<size_t>();
      ASSERT_LT(k, regions.size());
      EXPECT_NE(k, i) << "a region is its own neighbour";
      // Neighbourhood is symmetric.
      const auto& back = regions[k]["neighbours"];
      EXPECT_NE(std::find(back.begin(), back.end(), i), back.end()) << i << " -> " << k << " but not back";
    }
    sum += r["faces"].get<size_t>();
    area += r["area"].get<double>();
  }
  EXPECT_EQ(sum, nf);
  EXPECT_NEAR(area, j["input"]["total_area"].get<double>(), 1e-6 * j["input"]["total_area"].get<double>());

  if (obj) {
    // One group per region: each group's faces are that region's faces.
    std::map<std::string, size_t> group_faces;
    std::string cur;
    size_t f_lines = 0;
    for (const std::string& l : lines(readAll(prefix + ".obj"))) {
      if (l.rfind("g ", 0) == 0) cur = l.substr(2);
      if (l.rfind("f ", 0) == 0) {
        ASSERT_FALSE(cur.empty()) << "face before any group";
        group_faces[cur]++;
        ++f_lines;
      }
    }
    EXPECT_EQ(f_lines, nf);
    EXPECT_EQ(group_faces.size(), regions.size());
    for (size_t i = 0; i < regions.size(); ++i) {
      const std::string name = "r" + std::to_string(i) + "_" + regions[i]["type"].get<std::string>();
      EXPECT_EQ(group_faces[name], faces_of[i]) << name;
    }
    EXPECT_EQ(readMesh(prefix + ".obj").mesh.numFaces(), nf);
  }
}

// Small models from the shared data (skipped when absent).
std::vector<std::string> sharedModels() {
  std::vector<std::string> out;
  for (const char* m : {"/real/mfcad__4-12-13-13-19.stl", "/real/occt__bug33569.stl", "/synth/s30.stl"})
    if (std::filesystem::exists(test::dataDir() + m)) out.push_back(test::dataDir() + m);
  return out;
}

const char* kFixtures[] = {"box", "cone", "stepped_shaft", "capsule"};

}  // namespace

TEST(CliSegment, FixturesWriteConsistentOutputs) {
  test::TempDir dir;
  for (const char* part : kFixtures) {
    const std::string stl = demoPart(dir, part);
    const std::string prefix = dir.file(std::string(part) + "_out");
    std::string out;
    ASSERT_EQ(segmentCmd(stl, prefix, "--obj", &out), 0) << out;
    checkOutputs(stl, prefix, true);
  }
}

TEST(CliSegment, BoxIsSixPlanes) {
  test::TempDir dir;
  const std::string stl = demoPart(dir, "box");
  ASSERT_EQ(segmentCmd(stl, dir.file("b")), 0);
  const auto j = nlohmann::json::parse(readAll(dir.file("b.json")));
  ASSERT_EQ(j["regions"].size(), 6u);
  for (const auto& r : j["regions"]) {
    EXPECT_EQ(r["type"], "plane");
    EXPECT_EQ(r["faces"], 2);
    EXPECT_EQ(r["neighbours"].size(), 4u);  // a box face touches four others
  }
}

// --format: the extra files only for the items named; an unknown item stops
// the run before anything is written (exit 2, the item named).
TEST(CliSegment, FormatWritesTheNamedFilesAndRejectsUnknownItems) {
  test::TempDir dir;
  const std::string stl = demoPart(dir, "box");
  std::string out;
  ASSERT_EQ(segmentCmd(stl, dir.file("b"), "--format msh,PLY", &out), 0) << out;
  EXPECT_TRUE(std::filesystem::exists(dir.file("b.msh")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.3mf")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.regions.stl")));
  EXPECT_NE(readAll(dir.file("b.ply")).find("property int region\nproperty uchar type\n"), std::string::npos);
  EXPECT_EQ(segmentCmd(stl, dir.file("c"), "--format stl,step", &out), 2);
  EXPECT_NE(out.find("'step'"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.pred.txt")));
}

TEST(CliSegment, SharedModelsWriteConsistentOutputs) {
  const auto models = sharedModels();
  if (models.empty()) GTEST_SKIP() << "no shared data at " << test::dataDir();
  test::TempDir dir;
  for (size_t i = 0; i < models.size(); ++i) {
    const std::string prefix = dir.file(std::string("m").append(std::to_string(i)));
    std::string out;
    ASSERT_EQ(segmentCmd(models[i], prefix, "--obj", &out), 0) << models[i] << "\n" << out;
    checkOutputs(models[i], prefix, true);
  }
}

TEST(CliSegment, DeterministicAcrossRunsAndThreads) {
  test::TempDir dir;
  std::vector<std::string> meshes = {demoPart(dir, "stepped_shaft"), demoPart(dir, "capsule")};
  for (const auto& m : sharedModels()) meshes.push_back(m);
  for (size_t i = 0; i < meshes.size(); ++i) {
    SCOPED_TRACE(meshes[i]);
    const std::string p = dir.file(std::string("d").append(std::to_string(i)));
    ASSERT_EQ(segmentCmd(meshes[i], p + "a"), 0);
    ASSERT_EQ(segmentCmd(meshes[i], p + "b"), 0);
    ASSERT_EQ(segmentCmd(meshes[i], p + "t1", "--threads 1"), 0);
    ASSERT_EQ(segmentCmd(meshes[i], p + "t2", "--threads 2"), 0);
    const std::string ref_pred = readAll(p + "a.pred.txt"), ref_ply = readAll(p + "a.ply");
    const auto ref_json = jsonWithoutTimings(p + "a.json");
    ASSERT_FALSE(ref_pred.empty());
    for (const char* s : {"b", "t1", "t2"}) {
      SCOPED_TRACE(s);
      EXPECT_EQ(readAll(p + s + ".pred.txt"), ref_pred);
      EXPECT_EQ(readAll(p + s + ".ply"), ref_ply);
      EXPECT_EQ(jsonWithoutTimings(p + s + ".json"), ref_json);
    }
  }
}

TEST(CliSegment, SeedDoesNotChangeTheRegionsOnFixtures) {
  test::TempDir dir;
  for (const char* part : kFixtures) {
    SCOPED_TRACE(part);
    const std::string stl = demoPart(dir, part);
    ASSERT_EQ(segmentCmd(stl, dir.file("s1"), "--seed 1"), 0);
    ASSERT_EQ(segmentCmd(stl, dir.file("s2"), "--seed 12345"), 0);
    const auto j2 = nlohmann::json::parse(readAll(dir.file("s2.json")));
    EXPECT_EQ(j2["parameters"]["sparse"]["seed"], 12345);
    EXPECT_TRUE(samePartition(parsePred(dir.file("s1.pred.txt")), parsePred(dir.file("s2.pred.txt"))));
  }
}

TEST(CliParams, PrintedDefaultsReproduceTheDefaultRun) {
  test::TempDir dir;
  std::string params;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " params > " + dir.file("p.json"), &params), 0) << params;
  const auto pj = nlohmann::json::parse(readAll(dir.file("p.json")));
  ASSERT_TRUE(pj.is_object());
  const std::string stl = demoPart(dir, "stepped_shaft");
  ASSERT_EQ(segmentCmd(stl, dir.file("def")), 0);
  std::string out;
  ASSERT_EQ(segmentCmd(stl, dir.file("file"), "--params " + dir.file("p.json"), &out), 0) << out;
  EXPECT_EQ(readAll(dir.file("file.pred.txt")), readAll(dir.file("def.pred.txt")));
  EXPECT_EQ(readAll(dir.file("file.ply")), readAll(dir.file("def.ply")));
  const auto jd = jsonWithoutTimings(dir.file("def.json"));
  EXPECT_EQ(jsonWithoutTimings(dir.file("file.json")), jd);
  // The run records exactly the printed defaults.
  EXPECT_EQ(jd["parameters"], pj);
}

TEST(CliParams, BadFilesExitTwoWithAClearMessage) {
  test::TempDir dir;
  const std::string stl = demoPart(dir, "box");
  struct Case {
    const char* json;
    const char* expect;  // in the message
  } cases[] = {
      {R"({"sparse": {"no_such_key": 1}})", "no_such_key"},
      {R"({"no_such_section": {}})", "no_such_section"},
      {R"({"sparse": {"alpha_p": "high"}})", "wrong type"},
      {R"({"typing": {"merge": 3.5}})", "wrong type"},
      {R"({"split": {"rule": "sideways"}})", "rule"},
      {R"([1, 2])", "object"},
      {R"({"sparse": )", "not valid JSON"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.json);
    const std::string pf = dir.file("bad" + std::to_string(n++) + ".json");
    test::writeBytes(pf, c.json);
    std::string out;
    EXPECT_EQ(segmentCmd(stl, dir.file("x"), "--params " + pf, &out), 2) << out;
    EXPECT_NE(out.find(c.expect), std::string::npos) << out;
    EXPECT_NE(out.find(pf), std::string::npos) << "message does not name the file: " << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.pred.txt"))) << "output left behind";
  }
  std::string out;
  EXPECT_EQ(segmentCmd(stl, dir.file("x"), "--params " + dir.file("missing.json"), &out), 2) << out;
}

TEST(CliParams, CommandLineOverridesTheFile) {
  test::TempDir dir;
  const std::string stl = demoPart(dir, "box");
  test::writeBytes(dir.file("p.json"), R"({"sparse": {"seed": 7, "alpha_angle_deg": 25.0}, "typing": {"merge": false}})");
  std::string out;
  ASSERT_EQ(segmentCmd(stl, dir.file("o"), "--params " + dir.file("p.json") + " --seed 9 --typing-merge true", &out), 0)
      << out;
  const auto j = nlohmann::json::parse(readAll(dir.file("o.json")));
  EXPECT_EQ(j["parameters"]["sparse"]["seed"], 9);                 // command line wins
  EXPECT_EQ(j["parameters"]["sparse"]["alpha_angle_deg"], 25.0);  // file applies
  EXPECT_EQ(j["parameters"]["typing"]["merge"], true);
  // Without the overrides the file's values apply.
  ASSERT_EQ(segmentCmd(stl, dir.file("f"), "--params " + dir.file("p.json"), &out), 0) << out;
  const auto jf = nlohmann::json::parse(readAll(dir.file("f.json")));
  EXPECT_EQ(jf["parameters"]["sparse"]["seed"], 7);
  EXPECT_EQ(jf["parameters"]["typing"]["merge"], false);
}

TEST(CliHelp, EveryVerbHelpExitsZeroAndListsItsOptions) {
  std::string top;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " --help", &top), 0) << top;
  // The options each verb must list (tessellate and transfer exist only with OCCT).
  const std::map<std::string, std::vector<std::string>> expect = {
      {"info", {"--json", "--weld-tolerance", "--max-triangles"}},
      {"demo", {"--out", "--part", "--list"}},
      {"split", {"--output", "--quiet", "--plot", "--split-rule", "--split-log-m", "--no-split", "--tiny-area"}},
      {"segment",
       {"--output", "--threads", "--quiet", "--obj", "--params", "--seed", "--split-log-m", "--no-split", "--split-rule",
        "--alpha-p", "--needle-ratio", "--hough-angle", "--hough-rho", "--hough-votes", "--gauss-dist", "--alpha-angle",
        "--alpha-area", "--beta-r", "--refine-depth", "--beta-g", "--beta-c", "--fit-rel-tol",
        "--weld-tolerance", "--max-triangles", "--format"}},
      {"batch",
       {"--output", "--jobs", "--shard", "--format", "--timeout", "--threads", "--retry-errors", "--quiet", "--seed",
        "--split-log-m", "--weld-tolerance", "k % n == i"}},
      {"eval", {"--json"}},
      {"params", {"--help"}},
      {"view", {"--host", "--port", "--serve-seconds", "--threads", "--params", "--seed", "--split-log-m"}},
      {"tessellate", {"--output", "--linear-deflection", "--angular-deflection"}},
      {"transfer", {"--output", "--max-distance", "--reference-deflection", "--reference-angle", "--weld-tolerance"}},
  };
  size_t checked = 0;
  for (const auto& [verb, opts] : expect) {
    SCOPED_TRACE(verb);
    if (top.find(verb) == std::string::npos) {
      EXPECT_TRUE(verb == "tessellate" || verb == "transfer") << verb << ": verb missing from cadseg --help";
      continue;
    }
    std::string out;
    EXPECT_EQ(test::runCommand(test::cadsegBinary() + " " + verb + " --help", &out), 0) << out;
    for (const auto& o : opts) EXPECT_NE(out.find(o), std::string::npos) << o << " not in:\n" << out;
    ++checked;
  }
  EXPECT_GE(checked, 8u);
}

// Option values are parsed by the library's registry: malformed or out of
// range, the run stops with exit 2, the parameter's name and its range.
TEST(CliParams, FlagsAreParsedStrictlyWithTheRange) {
  test::TempDir dir;
  const std::string stl = demoPart(dir, "box");
  const struct {
    const char* args;
    const char* expect;
  } cases[] = {
      {"--seed 1abc", "sparse.seed"},       {"--seed 0x10", "[0, 9007199254740992]"},
      {"--tiny-area nan", "split.tiny_area"}, {"--hough-angle 181", "[0, 180] degrees"},
      {"--beta-r 0", "(0, 100]"},           {"--typing-merge maybe", "true or false"},
      {"--split-rule fast", "paper or robust"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    std::string out;
    EXPECT_EQ(segmentCmd(stl, dir.file("x"), c.args, &out), 2) << out;
    EXPECT_NE(out.find(c.expect), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.pred.txt"))) << "output left behind";
  }
  std::string out;
  EXPECT_EQ(segmentCmd(stl, dir.file("ok"), "--seed 3 --no-split --split-log-m -2.5 --typing-merge false", &out), 0)
      << out;
  const auto j = nlohmann::json::parse(readAll(dir.file("ok.json")));
  EXPECT_EQ(j["parameters"]["sparse"]["seed"], 3);
  EXPECT_EQ(j["parameters"]["split"]["no_split"], true);
  EXPECT_EQ(j["parameters"]["split"]["log_m_threshold"], -2.5);
  EXPECT_EQ(j["parameters"]["typing"]["merge"], false);
}
