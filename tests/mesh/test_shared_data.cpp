// The mesh facts of every shared model against the table in
// ../shared/data/README.md (exact welding).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

TEST(SharedData, MeshFactsMatchTheReadmeTable) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data at " << test::dataDir();
  std::ifstream in(test::dataDir() + "/README.md");
  const std::regex row(R"(^\| (\S+\.(stl|STL)) \| (\w+) \| (\d+) \| (\d+) \| (\d+) \| (\d+) \|)");
  std::string line;
  size_t checked = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const std::string path = test::dataDir() + "/" + m[1].str();
    SCOPED_TRACE(path);
    ReadResult r = readMesh(path);
    EXPECT_EQ(std::string(toString(r.format)), "stl-" + m[3].str());
    const Mesh w = weld(r.mesh).mesh;
    const MeshInfo i = meshInfo(w, buildAdjacency(w));
    EXPECT_EQ(i.triangles, std::stoul(m[4]));
    EXPECT_EQ(i.vertices, std::stoul(m[5]));
    EXPECT_EQ(i.boundary_edges, std::stoul(m[6]));
    EXPECT_EQ(i.non_manifold_edges, std::stoul(m[7]));
    ++checked;
  }
  EXPECT_GE(checked, 130u);
}
