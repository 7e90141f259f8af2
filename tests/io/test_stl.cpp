#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

namespace {

std::string binaryStl(const Mesh& m, const std::string& header, uint32_t claimed = UINT32_MAX) {
  std::string s = encodeStlBinary(m, header);
  if (claimed != UINT32_MAX) std::memcpy(s.data() + 80, &claimed, 4);
  return s;
}

std::string asciiStl(const Mesh& m, const char* eol = "\n") {
  std::string s = std::string("solid part") + eol;
  for (size_t f = 0; f < m.numFaces(); ++f) {
    s += std::string("  facet normal 0 0 1") + eol + "    outer loop" + eol;
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = m.corner(f, c);
      char buf[128];
      std::snprintf(buf, sizeof buf, "      vertex %.9g %.9g %.9g%s", p.x, p.y, p.z, eol);
      s += buf;
    }
    s += std::string("    endloop") + eol + "  endfacet" + eol;
  }
  return s + "endsolid part" + eol;
}

}  // namespace

TEST(Stl, BinaryRoundTripKeepsOrder) {
  const Mesh cube = test::unitCube();
  ReadResult r = readMeshFromMemory(binaryStl(cube, "cadseg test"), "cube.stl");
  EXPECT_EQ(r.format, MeshFormat::StlBinary);
  ASSERT_EQ(r.mesh.numFaces(), 12u);
  for (size_t f = 0; f < 12; ++f)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.mesh.corner(f, c), cube.corner(f, c));
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Stl, BinaryWithSolidHeaderIsBinary) {
  const Mesh cube = test::unitCube();
  ReadResult r = readMeshFromMemory(binaryStl(cube, "solid cube exported by SolidWorks"), "cube.stl");
  EXPECT_EQ(r.format, MeshFormat::StlBinary);
  EXPECT_EQ(r.mesh.numFaces(), 12u);
}

TEST(Stl, AsciiLfAndCrlfGiveTheSameMesh) {
  const Mesh cube = test::unitCube();
  ReadResult a = readMeshFromMemory(asciiStl(cube, "\n"), "a.stl");
  ReadResult b = readMeshFromMemory(asciiStl(cube, "\r\n"), "b.stl");
  EXPECT_EQ(a.format, MeshFormat::StlAscii);
  EXPECT_EQ(b.format, MeshFormat::StlAscii);
  ASSERT_EQ(a.mesh.numFaces(), 12u);
  ASSERT_EQ(b.mesh.numFaces(), 12u);
  for (size_t i = 0; i < a.mesh.positions.size(); ++i) EXPECT_EQ(a.mesh.positions[i], b.mesh.positions[i]);
  EXPECT_EQ(weld(a.mesh).mesh.numVertices(), 8u);
}

TEST(Stl, EmptyFileIsAnError) {
  EXPECT_THROW(readMeshFromMemory("", "empty.stl"), Error);
}

TEST(Stl, ZeroFacetBinaryIsAnEmptyMesh) {
  ReadResult r = readMeshFromMemory(binaryStl(Mesh{}, "x"), "none.stl");
  EXPECT_EQ(r.mesh.numFaces(), 0u);
}

TEST(Stl, TruncatedBinaryIsAClearError) {
  std::string s = binaryStl(test::unitCube(), "x");
  s.resize(s.size() - 30);
  try {
    readMeshFromMemory(s, "cut.stl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cut.stl"), std::string::npos);
  }
}

TEST(Stl, HugeClaimOnTinyFileFailsWithoutAllocating) {
  std::string s = binaryStl(test::unitCube(), "x", 0x7FFFFFFFu);
  EXPECT_THROW(readMeshFromMemory(s, "liar.stl"), Error);
}

TEST(Stl, TrailingBytesAreToleratedWithAWarning) {
  std::string s = binaryStl(test::unitCube(), "x") + std::string(17, '\0');
  ReadResult r = readMeshFromMemory(s, "tail.stl");
  EXPECT_EQ(r.mesh.numFaces(), 12u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("17 bytes"), std::string::npos);
}

TEST(Stl, NanCoordinateIsAClearError) {
  Mesh m = test::unitCube();
  m.positions[3].y = std::numeric_limits<double>::quiet_NaN();
  try {
    readMeshFromMemory(binaryStl(m, "x"), "nan.stl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("facet 1"), std::string::npos) << e.what();
  }
  std::string a = asciiStl(test::unitCube());
  a.replace(a.find("vertex 1 1 0"), 12, "vertex 1 nan 0");
  EXPECT_THROW(readMeshFromMemory(a, "nan_ascii.stl"), Error);
}

TEST(Stl, AsciiMissingEndloopNamesTheLine) {
  std::string a = asciiStl(test::unitCube());
  a.erase(a.find("endloop"), 7);
  try {
    readMeshFromMemory(a, "broken.stl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.stl:8"), std::string::npos) << e.what();
  }
}

TEST(Stl, MaxTrianglesGuard) {
  ReadOptions o;
  o.max_triangles = 11;
  EXPECT_THROW(readMeshFromMemory(binaryStl(test::unitCube(), "x"), "big.stl", o), Error);
  o.max_triangles = 12;
  EXPECT_NO_THROW(readMeshFromMemory(binaryStl(test::unitCube(), "x"), "ok.stl", o));
}

TEST(Stl, WriterIsAtomicAndReadable) {
  test::TempDir dir;
  const std::string p = dir.file("cube.stl");
  writeStlBinary(p, test::unitCube());
  ReadResult r = readMesh(p);
  EXPECT_EQ(r.mesh.numFaces(), 12u);
  size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path)) { (void)e; ++files; }
  EXPECT_EQ(files, 1u);  // no temporary left behind
  EXPECT_THROW(writeStlBinary(dir.file("no/such/folder/x.stl"), test::unitCube()), Error);
}

TEST(Stl, MissingFileIsAnError) { EXPECT_THROW(readMesh("/nonexistent/cadseg/none.stl"), Error); }
