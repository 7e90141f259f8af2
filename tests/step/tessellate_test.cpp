// cadseg tessellate (issue 7): reproduces the shipped ground truth of
// data/real on small parts; bad input gives cadseg::Error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cadseg/error.h"
#include "cadseg/step.h"

namespace fs = std::filesystem;
using namespace cadseg;

namespace {

const std::string kReal = CADSEG_SHARED_DIR "/data/real/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Vertex coordinates of a binary STL, 9 floats per facet, in order.
std::vector<float> stlVertices(const std::string& bytes) {
  std::vector<float> v;
  if (bytes.size() < 84) return v;
  uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (bytes.size() < 84 + size_t(n) * 50) return v;
  v.resize(size_t(n) * 9);
  for (size_t f = 0; f < n; ++f) std::memcpy(&v[f * 9], bytes.data() + 84 + f * 50 + 12, 36);
  return v;
}

struct GtText {
  std::vector<long> seg;
  std::vector<std::string> type;
  std::vector<long> face;
};
GtText readGt(const std::string& path) {
  GtText g;
  std::ifstream in(path);
  long s, f;
  std::string t;
  while (in >> s >> t >> f) {
    g.seg.push_back(s);
    g.type.push_back(t);
    g.face.push_back(f);
  }
  return g;
}

// Share of mesh area per type label.
std::map<std::string, double> areaShare(const std::vector<float>& v, const std::vector<std::string>& type) {
  std::map<std::string, double> share;
  double total = 0;
  for (size_t f = 0; f < type.size() && (f + 1) * 9 <= v.size(); ++f) {
    const float* p = &v[f * 9];
    const Vec3 a{p[0], p[1], p[2]}, b{p[3], p[4], p[5]}, c{p[6], p[7], p[8]};
    const double ar = 0.5 * norm(cross(b - a, c - a));
    share[type[f]] += ar;
    total += ar;
  }
  for (auto& [k, x] : share) x /= total;
  return share;
}

std::vector<float> resultVertices(const TessellateResult& r) {
  std::vector<float> v;
  v.reserve(r.mesh.numFaces() * 9);
  for (size_t f = 0; f < r.mesh.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = r.mesh.corner(f, c);
      v.push_back(float(p.x));
      v.push_back(float(p.y));
      v.push_back(float(p.z));
    }
  return v;
}

std::vector<std::string> typeNames(const TessellateResult& r) {
  std::vector<std::string> t;
  const std::string txt = encodeGtText(r);
  std::istringstream in(txt);
  long s, f;
  std::string ty;
  while (in >> s >> ty >> f) t.push_back(ty);
  return t;
}

class ShippedPart : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedPart, MatchesShippedGroundTruth) {
  const std::string name = GetParam();
  const std::string step = kReal + name + ".step";
  if (!fs::exists(step)) GTEST_SKIP() << "shared data absent: " << step;
  const TessellateResult r = tessellateStep(step);
  const GtText gt = readGt(kReal + name + ".gt.txt");
  const std::vector<float> shipped = stlVertices(slurp(kReal + name + ".stl"));
  ASSERT_EQ(shipped.size(), gt.seg.size() * 9);

  long nseg = 0;
  for (long s : gt.seg) nseg = std::max(nseg, s + 1);
  EXPECT_EQ(long(r.segments.size()), nseg);

  const std::vector<float> mine = resultVertices(r);
  const auto shareGt = areaShare(shipped, gt.type);
  const auto shareMine = areaShare(mine, typeNames(r));
  for (const char* t : {"plane", "cylinder", "cone", "sphere", "torus", "freeform"}) {
    const double a = shareGt.count(t) ? shareGt.at(t) : 0.0, b = shareMine.count(t) ? shareMine.at(t) : 0.0;
    EXPECT_NEAR(a, b, 0.01) << t;
  }
  // Same triangles, vertex by vertex, and the same labels.
  ASSERT_EQ(mine.size(), shipped.size());
  EXPECT_TRUE(std::memcmp(mine.data(), shipped.data(), mine.size() * sizeof(float)) == 0);
  EXPECT_EQ(encodeGtText(r), slurp(kReal + name + ".gt.txt"));

  // JSON document: same keys and per-segment facts as the shipped one.
  const auto js = nlohmann::json::parse(encodeGtJson(r));
  const auto ref = nlohmann::json::parse(slurp(kReal + name + ".gt.json"));
  for (const auto& [k, v] : ref.items()) EXPECT_TRUE(js.contains(k)) << k;
  EXPECT_EQ(js["triangles"], ref["triangles"]);
  EXPECT_EQ(js["brep_faces"], ref["brep_faces"]);
  EXPECT_EQ(js["solids"], ref["solids"]);
  EXPECT_NEAR(js["bbox"]["diag"].get<double>(), ref["bbox"]["diag"].get<double>(), 1e-9 * r.diagonal);
  ASSERT_EQ(js["segments"].size(), ref["segments"].size());
  for (size_t i = 0; i < ref["segments"].size(); ++i) {
    const auto& a = js["segments"][i];
    const auto& b = ref["segments"][i];
    EXPECT_EQ(a["type"], b["type"]) << i;
    EXPECT_EQ(a["occt_type"], b["occt_type"]) << i;
    EXPECT_EQ(a["faces"], b["faces"]) << i;
    EXPECT_EQ(a["triangles"], b["triangles"]) << i;
    EXPECT_EQ(a.contains("recognized"), b.contains("recognized")) << i;
    EXPECT_NEAR(a["area"].get<double>(), b["area"].get<double>(), 1e-6 * b["area"].get<double>()) << i;
    for (const auto& [k, v] : b["params"].items()) {
      ASSERT_TRUE(a["params"].contains(k)) << i << " " << k;
      if (v.is_array())
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(a["params"][k][c].get<double>(), v[c].get<double>(), 1e-9 * r.diagonal) << i << " " << k;
      else
        EXPECT_NEAR(a["params"][k].get<double>(), v.get<double>(), 1e-9 * r.diagonal) << i << " " << k;
    }
  }
}

// Small parts covering planes, cylinders, cones, tori, spheres, merged
// half-faces, a flat B-spline face and reversed faces.
INSTANTIATE_TEST_SUITE_P(Real, ShippedPart,
                         ::testing::Values("mfcad__0-0-0-11-11-23", "occt__screw", "kicad__MMCX_Molex_73415-1471_Vertical",
                                           "odri__motor_antigravity_4004_custom_shaft", "occt__bug32745_pmi1",
                                           "occt__trj2_io1-ca-214"));

class TempDir : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("cadseg_step_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                       "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& content) {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
};

TEST_F(TempDir, NonStepFileIsAnError) {
  EXPECT_THROW(tessellateStep(write("a.step", "solid x\nendsolid x\n")), Error);
  EXPECT_THROW(tessellateStep(write("b.stp", "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n")),
               Error);
}

TEST_F(TempDir, EmptyAndMissingFilesAreErrors) {
  EXPECT_THROW(tessellateStep(write("empty.step", "")), Error);
  EXPECT_THROW(tessellateStep((dir / "missing.step").string()), Error);
}

TEST_F(TempDir, TruncatedStepNeverCrashes) {
  const std::string step = kReal + "occt__screw.step";
  if (!fs::exists(step)) GTEST_SKIP() << "shared data absent";
  const std::string full = slurp(step);
  for (double keep : {0.05, 0.5, 0.9}) {
    const std::string p = write("cut.step", full.substr(0, size_t(keep * full.size())));
    try {
      const TessellateResult r = tessellateStep(p);
      EXPECT_EQ(r.segment.size(), r.mesh.numFaces());  // a partial model may still mesh
    } catch (const Error&) {
    }
  }
}

TEST_F(TempDir, BadParamsAreErrors) {
  TessellateParams p;
  p.angular_deflection = 0;
  EXPECT_THROW(tessellateStep(write("x.step", "x"), p), Error);
}

TEST_F(TempDir, WritesThreeConsistentFiles) {
  const std::string step = kReal + "mfcad__0-4-9-9-10-23.step";
  if (!fs::exists(step)) GTEST_SKIP() << "shared data absent";
  const TessellateResult r = tessellateStep(step);
  const std::string prefix = (dir / "out").string();
  writeTessellation(r, prefix);
  const auto stl = stlVertices(slurp(prefix + ".stl"));
  EXPECT_EQ(stl.size(), r.mesh.numFaces() * 9);
  EXPECT_EQ(readGt(prefix + ".gt.txt").seg.size(), r.mesh.numFaces());
  const auto js = nlohmann::json::parse(slurp(prefix + ".gt.json"));
  EXPECT_EQ(js["triangles"].get<size_t>(), r.mesh.numFaces());
  EXPECT_EQ(js["segments"].size(), r.segments.size());
  // No temporary files left behind.
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  EXPECT_EQ(n, 3u);
}

TEST_F(TempDir, FinerDeflectionGivesMoreTriangles) {
  const std::string step = kReal + "occt__screw.step";
  if (!fs::exists(step)) GTEST_SKIP() << "shared data absent";
  TessellateParams p;
  p.linear_deflection = 0.0002;
  p.relative = true;
  const TessellateResult fine = tessellateStep(step, p);
  const TessellateResult coarse = tessellateStep(step);
  EXPECT_GT(fine.mesh.numFaces(), 2 * coarse.mesh.numFaces());
  EXPECT_EQ(fine.segments.size(), coarse.segments.size());
  EXPECT_NEAR(fine.linear_deflection, 0.0002 * fine.diagonal, 1e-12 * fine.diagonal);
  // Finer mesh, closer to the exact B-rep area.
  double mf = 0, mc = 0, b = 0;
  for (const auto& s : fine.segments) mf += s.area, b += s.brep_area;
  for (const auto& s : coarse.segments) mc += s.area;
  EXPECT_LT(std::abs(mf - b), std::abs(mc - b));
}

TEST_F(TempDir, CliFailsCleanlyOnBadInput) {
  const std::string bad = write("bad.step", "not a step file\n");
  const std::string prefix = (dir / "o").string();
  const std::string cmd = std::string(CADSEG_BINARY) + " tessellate " + bad + " -o " + prefix + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_FALSE(fs::exists(prefix + ".stl"));
  EXPECT_FALSE(fs::exists(prefix + ".gt.txt"));
  EXPECT_FALSE(fs::exists(prefix + ".gt.json"));
}

TEST_F(TempDir, CliStdoutHasNoOcctChatter) {
  const std::string step = kReal + "mfcad__0-4-9-9-10-23.step";
  if (!fs::exists(step)) GTEST_SKIP() << "shared data absent";
  const std::string prefix = (dir / "o").string();
  const std::string out = (dir / "stdout.txt").string();
  const std::string cmd = std::string(CADSEG_BINARY) + " tessellate " + step + " -o " + prefix + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string text = slurp(out);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2) << text;
  EXPECT_TRUE(fs::exists(prefix + ".gt.json"));
}

}  // namespace
