// Issue 8: a corpus of broken inputs, generated here. Each must give either
// a correct result or exit code 2 with one clear message, never a crash or
// hang, and no output file left behind by a failed run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "test_util.h"

using namespace cadseg;

namespace {

std::string stlOf(const Mesh& m) { return encodeStlBinary(m, "corpus"); }

Mesh triangles(std::initializer_list<std::array<Vec3, 3>> ts) {
  Mesh m;
  for (auto& t : ts) {
    const uint32_t b = uint32_t(m.positions.size());
    for (auto& p : t) m.positions.push_back(p);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

struct Case {
  std::string name;  // file name (extension selects the reader)
  std::string bytes;
  bool valid;        // expected to be read (exit 0) rather than refused (exit 2)
};

std::vector<Case> corpus() {
  std::vector<Case> c;
  const Mesh cube = test::unitCube();
  const std::string good = stlOf(cube);
  c.push_back({"empty.stl", "", false});
  c.push_back({"empty.obj", "", false});
  c.push_back({"empty.ply", "", false});
  c.push_back({"empty.off", "", false});
  c.push_back({"truncated.stl", good.substr(0, good.size() - 20), false});
  c.push_back({"header_only.stl", good.substr(0, 60), false});
  {
    std::string s = good;
    const uint32_t n = 13;  // one more than the data holds
    std::memcpy(s.data() + 80, &n, 4);
    c.push_back({"count_too_large.stl", s, false});
    const uint32_t k = 11;  // one less: the last facet is trailing bytes
    std::memcpy(s.data() + 80, &k, 4);
    c.push_back({"count_too_small.stl", s, true});
    const uint32_t huge = 42949672;  // a 2 GB claim on a tiny file
    std::memcpy(s.data() + 80, &huge, 4);
    c.push_back({"claims_2gb.stl", s, false});
  }
  c.push_back({"missing_endloop.stl",
               "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendfacet\nendsolid x\n",
               false});
  c.push_back({"ascii_truncated.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0", false});
  {
    Mesh m = cube;
    m.positions[2].x = std::nan("");
    c.push_back({"nan.stl", stlOf(m), false});
    m = cube;
    m.positions[5].z = INFINITY;
    c.push_back({"inf.stl", stlOf(m), false});
    m = cube;
    for (auto& p : m.positions) p = p * 1e38;
    c.push_back({"huge_coords.stl", stlOf(m), true});
  }
  c.push_back({"all_degenerate.stl",
               stlOf(triangles({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}},
                                {Vec3{1, 1, 1}, Vec3{1, 1, 1}, Vec3{1, 1, 1}}})),
               true});
  {
    Mesh m = cube;
    m.triangles.insert(m.triangles.end(), cube.triangles.begin(), cube.triangles.end());
    c.push_back({"duplicate_faces.stl", stlOf(m), true});
  }
  c.push_back({"single_triangle.stl", stlOf(triangles({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}})), true});
  c.push_back({"nonmanifold_fan.stl",
               stlOf(triangles({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, 1, 0}},
                                {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0.5, -1, 0}},
                                {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, 0, 1}},
                                {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0.5, 0, -1}}})),
               true});
  {
    Mesh m = cube;
    for (int f : {0, 1, 4}) std::swap(m.triangles[f][1], m.triangles[f][2]);
    c.push_back({"flipped_patch.stl", stlOf(m), true});
    m = cube;
    m.triangles.resize(10);
    c.push_back({"open_box.stl", stlOf(m), true});
  }
  c.push_back({"obj_index_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", false});
  c.push_back({"obj_index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", false});
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face %d\nproperty list uchar int vertex_indices\nend_header\n";
  auto ply = [&](int faces, const std::string& body) {
    char h[512];
    std::snprintf(h, sizeof h, ply_head.c_str(), faces);
    return std::string(h) + body;
  };
  c.push_back({"ply_index_range.ply", ply(1, "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), false});
  c.push_back({"ply_lying_count.ply", ply(5, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), false});
  c.push_back({"ply_huge_count.ply", ply(2000000000, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), false});
  // Found by fuzzing: a property-less element with a huge count must not
  // make the reader spin (it was a 27 s timeout).
  c.push_back({"ply_empty_element.ply",
               "ply\nformat ascii 1.0\nelement junk 999999999\n" + ply(1, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").substr(21),
               true});
  c.push_back({"ply_ok.ply", ply(1, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), true});
  c.push_back({"off_lying.off", "OFF\n3 9 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", false});
  c.push_back({"garbage.stl", std::string(300, '\x7f'), false});
  c.push_back({"text.stl", "hello, this is not a mesh at all\n", false});
  return c;
}

}  // namespace

// Reads every case through the library: valid ones load, the others throw
// cadseg::Error (and nothing else).
TEST(Corpus, LibraryReadersRefuseOrRead) {
  for (const Case& k : corpus()) {
    SCOPED_TRACE(k.name);
    try {
      ReadResult r = readMeshFromMemory(k.bytes, k.name);
      EXPECT_TRUE(k.valid) << "read a file that should be refused";
    } catch (const Error& e) {
      EXPECT_FALSE(k.valid) << e.what();
      EXPECT_NE(std::string(e.what()).find(k.name), std::string::npos) << "message lacks the file: " << e.what();
    }
  }
}

// `cadseg info` on every case: exit 0 for valid input, 2 with one message
// for the others; and every verb that writes files leaves none on failure.
TEST(Corpus, CliExitCodesAndNoOutputLeftBehind) {
  test::TempDir dir;
  const std::string bin = test::cadsegBinary();
  std::string help;
  test::runCommand(bin + " --help", &help);
  const bool have_segment = help.find("\n  segment ") != std::string::npos;
  for (const Case& k : corpus()) {
    SCOPED_TRACE(k.name);
    const std::string in = dir.file(k.name);
    test::writeBytes(in, k.bytes);
    std::string out;
    const int rc = test::runCommand(bin + " info " + in, &out);
    EXPECT_EQ(rc, k.valid ? 0 : 2) << out;
    if (!k.valid) {
      EXPECT_NE(out.find("cadseg: error: "), std::string::npos) << out;
      EXPECT_EQ(out.find("error"), out.rfind("error")) << out;
    }
    if (have_segment) {
      const std::string outdir = dir.file("out_" + k.name);
      std::filesystem::create_directories(outdir);
      const int rs = test::runCommand(bin + " segment " + in + " -o " + outdir + "/r --quiet", &out);
      EXPECT_EQ(rs, k.valid ? 0 : 2) << out;
      size_t files = 0;
      for (auto& e : std::filesystem::directory_iterator(outdir)) { (void)e; ++files; }
      if (!k.valid) EXPECT_EQ(files, 0u) << "a failed run left files behind";
      else EXPECT_GE(files, 3u) << out;
    }
  }
}
