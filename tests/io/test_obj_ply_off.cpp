#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

TEST(Obj, PolygonsAreFannedAndMapped) {
  const std::string obj =
      "# a quad and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
      "g first\nf 1 2 3 4\ng second\nf 2/1 5/1 3/1\n";
  ReadResult r = readMeshFromMemory(obj, "q.obj");
  EXPECT_EQ(r.format, MeshFormat::Obj);
  ASSERT_EQ(r.mesh.numFaces(), 3u);
  EXPECT_EQ(r.mesh.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(r.mesh.triangles[1], (Tri{0, 2, 3}));
  EXPECT_EQ(r.mesh.triangles[2], (Tri{1, 4, 2}));
  EXPECT_EQ(r.source_face, (std::vector<uint32_t>{0, 0, 1}));
}

TEST(Obj, NegativeIndicesAreRelative) {
  ReadResult r = readMeshFromMemory("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", "n.obj");
  ASSERT_EQ(r.mesh.numFaces(), 1u);
  EXPECT_EQ(r.mesh.triangles[0], (Tri{0, 1, 2}));
}

TEST(Obj, IndexOutOfRangeIsAnError) {
  EXPECT_THROW(readMeshFromMemory("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "bad.obj"), Error);
}

TEST(Obj, EmptyIsAnError) { EXPECT_THROW(readMeshFromMemory("", "e.obj"), Error); }

namespace {

const char* kPlyHeader =
    "ply\nformat %s 1.0\ncomment test\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar flags\nelement face 2\nproperty list uchar int vertex_indices\nelement extra 1\n"
    "property list uchar short junk\nend_header\n";

template <class T>
void put(std::string& s, T v, bool big) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  if (big) std::reverse(b, b + sizeof v);
  s.append(reinterpret_cast<char*>(b), sizeof v);
}

std::string binaryPly(bool big) {
  char head[512];
  std::snprintf(head, sizeof head, kPlyHeader, big ? "binary_big_endian" : "binary_little_endian");
  std::string s = head;
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5f}};
  for (auto& p : v) {
    for (float c : p) put(s, c, big);
    put<uint8_t>(s, 7, big);
  }
  put<uint8_t>(s, 3, big);
  for (int i : {0, 1, 2}) put<int32_t>(s, i, big);
  put<uint8_t>(s, 4, big);  // a quad: fanned into two triangles
  for (int i : {0, 2, 3, 1}) put<int32_t>(s, i, big);
  put<uint8_t>(s, 2, big);
  put<int16_t>(s, 5, big);
  put<int16_t>(s, 6, big);
  return s;
}

}  // namespace

TEST(Ply, AsciiLittleAndBigEndianAgree) {
  char head[512];
  std::snprintf(head, sizeof head, kPlyHeader, "ascii");
  const std::string ascii = std::string(head) + "0 0 0 7\n1 0 0 7\n1 1 0 7\n0 1 0.5 7\n3 0 1 2\n4 0 2 3 1\n2 5 6\n";
  for (const std::string& data : {ascii, binaryPly(false), binaryPly(true)}) {
    ReadResult r = readMeshFromMemory(data, "t.ply");
    EXPECT_EQ(r.format, MeshFormat::Ply);
    ASSERT_EQ(r.mesh.numVertices(), 4u);
    ASSERT_EQ(r.mesh.numFaces(), 3u);
    EXPECT_EQ(r.mesh.positions[3], (Vec3{0, 1, 0.5}));
    EXPECT_EQ(r.mesh.triangles[1], (Tri{0, 2, 3}));
    EXPECT_EQ(r.mesh.triangles[2], (Tri{0, 3, 1}));
    EXPECT_EQ(r.source_face, (std::vector<uint32_t>{0, 1, 1}));
  }
}

TEST(Ply, LyingCountsAndBadIndicesAreErrors) {
  std::string s = binaryPly(false);
  std::string liar = s;
  liar.replace(liar.find("element vertex 4"), 16, "element vertex 999999999");
  EXPECT_THROW(readMeshFromMemory(liar, "liar.ply"), Error);
  std::string cut = s.substr(0, s.size() - 12);
  EXPECT_THROW(readMeshFromMemory(cut, "cut.ply"), Error);
  char head[512];
  std::snprintf(head, sizeof head, kPlyHeader, "ascii");
  EXPECT_THROW(readMeshFromMemory(std::string(head) + "0 0 0 7\n1 0 0 7\n1 1 0 7\n0 1 0 7\n3 0 1 9\n3 0 1 2\n2 5 6\n",
                                  "idx.ply"),
               Error);
  EXPECT_THROW(readMeshFromMemory("ply\nformat ascii 1.0\n", "nohead.ply"), Error);
}

TEST(Ply, WriterRoundTrip) {
  test::TempDir dir;
  const Mesh cube = test::unitCube();
  std::vector<uint8_t> rgb(3 * cube.numFaces(), 200);
  writePly(dir.file("c.ply"), cube, rgb);
  ReadResult r = readMesh(dir.file("c.ply"));
  ASSERT_EQ(r.mesh.numFaces(), 12u);
  for (size_t f = 0; f < 12; ++f) EXPECT_EQ(r.mesh.triangles[f], cube.triangles[f]);
}

// encodePly is writePly's bytes in memory.
TEST(Ply, EncodeIsWhatWritePlyWrites) {
  test::TempDir dir;
  const Mesh cube = test::unitCube();
  std::vector<uint8_t> rgb(3 * cube.numFaces());
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t(7 * i);
  writePly(dir.file("c.ply"), cube, rgb);
  const std::string enc = encodePly(cube, rgb);
  EXPECT_EQ(enc, test::readBytes(dir.file("c.ply")));
  EXPECT_EQ(enc.substr(enc.size() - 3), std::string({char(rgb[33]), char(rgb[34]), char(rgb[35])}));
  EXPECT_THROW(encodePly(cube, std::vector<uint8_t>(5)), Error);
  EXPECT_EQ(encodePly(cube, {}).find("property uchar red"), std::string::npos);
}

TEST(Off, ReadsPolygonsAndComments) {
  const std::string off = "OFF\n# comment\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3 255 0 0\n";
  ReadResult r = readMeshFromMemory(off, "s.off");
  EXPECT_EQ(r.format, MeshFormat::Off);
  ASSERT_EQ(r.mesh.numFaces(), 2u);
  EXPECT_EQ(r.mesh.triangles[1], (Tri{0, 2, 3}));
}

TEST(Off, ErrorsAreClear) {
  EXPECT_THROW(readMeshFromMemory("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "i.off"), Error);
  EXPECT_THROW(readMeshFromMemory("OFF\n300000000 1 0\n0 0 0\n", "liar.off"), Error);
  EXPECT_THROW(readMeshFromMemory("OFF\n3 1 0\n0 0 0\n1 0 0\n", "short.off"), Error);
  EXPECT_THROW(readMeshFromMemory("", "e.off"), Error);
}

TEST(Labels, ReadsGroundTruthAndPredictions) {
  test::TempDir dir;
  test::writeBytes(dir.file("a.gt.txt"), "0 plane 0\n0 Plane 1\r\n1 cylinder 2\n\n");
  Labels l = readLabels(dir.file("a.gt.txt"), 2);
  ASSERT_EQ(l.ids.size(), 3u);
  EXPECT_EQ(l.types[1], "plane");
  EXPECT_EQ(l.ids[2], 1);
  test::writeBytes(dir.file("b.pred.txt"), "3\n-1\n");
  Labels p = readLabels(dir.file("b.pred.txt"), 1);
  EXPECT_EQ(p.ids, (std::vector<int64_t>{3, -1}));
  EXPECT_EQ(p.types[0], "unknown");
  test::writeBytes(dir.file("c.gt.txt"), "0 plane\nx plane\n");
  EXPECT_THROW(readLabels(dir.file("c.gt.txt"), 2), Error);
}
