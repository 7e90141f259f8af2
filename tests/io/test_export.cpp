// The solver-ready encoders (cadseg/export.h) and the ZIP writer under 3MF:
// structure and values checked here; independent readers (gmsh, meshio,
// zipfile) in test_export_readback.cpp.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <sstream>

#include "cadseg/error.h"
#include "cadseg/export.h"
#include "cadseg/io.h"
#include "io/zip.h"
#include "mesh_builder.h"

using namespace cadseg;

namespace {

// The cube with faces 0-3 a plane region 1, 4-9 a cylinder region 0 (any
// labelling will do for the encoders), 10-11 in no region.
Segmentation cubeSegmentation() {
  Segmentation seg;
  seg.region_of_face = {1, 1, 1, 1, 0, 0, 0, 0, 0, 0, -1, -1};
  seg.regions.resize(2);
  seg.regions[0].id = 0;
  seg.regions[0].type = SurfaceType::Cylinder;
  seg.regions[1].id = 1;
  seg.regions[1].type = SurfaceType::Plane;
  return seg;
}

uint32_t le32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

}  // namespace

TEST(Export, FormatListParsesCommasCaseAndRepeatsAndNamesUnknownItems) {
  const auto f = parseExportFormats({"STL,msh", "3mf,stl", ""});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0], ExportFormat::Stl);
  EXPECT_EQ(f[1], ExportFormat::Msh);
  EXPECT_EQ(f[2], ExportFormat::ThreeMf);
  EXPECT_STREQ(exportSuffix(ExportFormat::Stl), ".regions.stl");
  try {
    parseExportFormats({"ply,vtk"});
    FAIL() << "vtk accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'vtk'"), std::string::npos) << e.what();
  }
}

TEST(Export, TypeCodesAndNames) {
  EXPECT_EQ(surfaceTypeCode(SurfaceType::Plane), 0);
  EXPECT_EQ(surfaceTypeCode(SurfaceType::Torus), 4);
  EXPECT_EQ(surfaceTypeCode(SurfaceType::Freeform), 5);
  const Segmentation seg = cubeSegmentation();
  EXPECT_EQ(regionName(seg, 0), "region_0_cylinder");
  EXPECT_EQ(regionName(seg, -1), "unassigned");
}

TEST(Export, MismatchedSegmentationIsAnError) {
  Segmentation seg = cubeSegmentation();
  seg.region_of_face.pop_back();
  EXPECT_THROW(encodeMsh(test::unitCube(), seg), Error);
  seg = cubeSegmentation();
  seg.region_of_face[0] = 7;
  EXPECT_THROW(encodeRegionsStl(test::unitCube(), seg), Error);
}

TEST(Export, StlSolidsInIdOrderFacesInInputOrderCoordinatesRoundTrip) {
  Mesh cube = test::unitCube();
  cube.positions[6] = {1.0000000000000002, 0.1 + 0.2, 1.0 / 3.0};  // needs 17 digits
  const std::string s = encodeRegionsStl(cube, cubeSegmentation());
  std::istringstream in(s);
  std::vector<std::string> solids;
  std::vector<Vec3> corners;
  for (std::string w; in >> w;) {
    if (w == "solid") { in >> w; solids.push_back(w); }
    if (w == "vertex") { Vec3 p; in >> p.x >> p.y >> p.z; corners.push_back(p); }
  }
  EXPECT_EQ(solids, (std::vector<std::string>{"region_0_cylinder", "region_1_plane", "unassigned"}));
  ASSERT_EQ(corners.size(), 36u);
  const int order[] = {4, 5, 6, 7, 8, 9, 0, 1, 2, 3, 10, 11};
  for (int k = 0; k < 12; ++k)
    for (int c = 0; c < 3; ++c) {
      const Vec3& want = cube.corner(order[k], c);
      const Vec3& got = corners[3 * k + c];
      EXPECT_TRUE(got.x == want.x && got.y == want.y && got.z == want.z) << "facet " << k << " corner " << c;
    }
  EXPECT_NE(s.find("endsolid unassigned\n"), std::string::npos);
}

TEST(Export, MshHasPhysicalGroupsEntitiesAndFaceIndexElementTags) {
  const std::string s = encodeMsh(test::unitCube(), cubeSegmentation());
  EXPECT_EQ(s.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n3\n", 0), 0u);
  EXPECT_NE(s.find("2 1 \"region_0_cylinder\"\n2 2 \"region_1_plane\"\n2 3 \"unassigned\"\n"), std::string::npos);
  EXPECT_NE(s.find("$Entities\n0 0 3 0\n"), std::string::npos);
  EXPECT_NE(s.find("$Nodes\n1 8 1 8\n2 1 0 8\n"), std::string::npos);
  // Region 1 (plane, faces 0-3): surface 2, element tags 1-4.
  EXPECT_NE(s.find("2 2 2 4\n1 1 3 2\n2 1 4 3\n"), std::string::npos) << s;
  EXPECT_NE(s.find("$Elements\n3 12 1 12\n2 1 2 6\n5 1 2 6\n"), std::string::npos) << s;
  EXPECT_EQ(s.substr(s.size() - 13), "$EndElements\n");
}

TEST(Export, PlyCarriesRegionAndTypeAfterTheColours) {
  const Mesh cube = test::unitCube();
  const Segmentation seg = cubeSegmentation();
  const std::string s = encodeSegmentPly(cube, seg);
  const size_t body = s.find("end_header\n") + 11;
  EXPECT_NE(s.find("property uchar blue\nproperty int region\nproperty uchar type\nend_header\n"), std::string::npos);
  EXPECT_NE(s.find("comment face region"), std::string::npos);
  const size_t face0 = body + 12 * cube.numVertices();
  ASSERT_EQ(s.size(), face0 + 12 * (1 + 12 + 3 + 4 + 1));
  for (size_t f = 0; f < 12; ++f) {
    const size_t at = face0 + f * 21;
    EXPECT_EQ(int32_t(le32(s, at + 16)), seg.region_of_face[f]) << f;
    const uint8_t want = seg.region_of_face[f] < 0 ? 5 : surfaceTypeCode(seg.regions[seg.region_of_face[f]].type);
    EXPECT_EQ(uint8_t(s[at + 20]), want) << f;
  }
  // cadseg's own reader skips the extra properties and gets the mesh back.
  const ReadResult r = readMeshFromMemory(s, "x.ply");
  EXPECT_EQ(r.mesh.triangles, cube.triangles);
}

TEST(Export, ZipCrcAndStoredEntries) {
  EXPECT_EQ(io::crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(io::crc32(""), 0u);
  const std::string z = io::zipStore({{"a.txt", "hello"}, {"d/b.xml", "<x/>"}});
  ASSERT_GE(z.size(), 22u);
  const size_t eocd = z.size() - 22;
  EXPECT_EQ(le32(z, eocd), 0x06054b50u);
  EXPECT_EQ(uint8_t(z[eocd + 10]), 2);  // entries
  const uint32_t cd = le32(z, eocd + 16);
  EXPECT_EQ(le32(z, cd), 0x02014b50u);
  EXPECT_EQ(le32(z, 0), 0x04034b50u);
  EXPECT_EQ(le32(z, 14), io::crc32("hello"));
  EXPECT_EQ(z.substr(30, 10), "a.txthello");
}

TEST(Export, ThreeMfHoldsTheModelWithOneMaterialPerRegion) {
  const std::string z = encode3mf(test::unitCube(), cubeSegmentation());
  EXPECT_NE(z.find("[Content_Types].xml"), std::string::npos);
  EXPECT_NE(z.find("_rels/.rels"), std::string::npos);
  EXPECT_NE(z.find("<base name=\"region_1_plane\""), std::string::npos);
  EXPECT_NE(z.find("<base name=\"unassigned\""), std::string::npos);
  EXPECT_NE(z.find("<triangle v1=\"0\" v2=\"2\" v3=\"1\" pid=\"1\" p1=\"1\"/>"), std::string::npos);
  EXPECT_NE(z.find("<triangle v1=\"3\" v2=\"4\" v3=\"7\" pid=\"1\" p1=\"2\"/>"), std::string::npos);
}
