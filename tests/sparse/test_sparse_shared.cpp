// §4 on real parts from ../shared/data: deterministic output and a quality
// floor (skipped when the data folder is absent).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/sparse.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

namespace {

bool analytic(const std::string& t) { return t == "plane" || t == "cylinder" || t == "cone"; }

struct Part {
  Mesh mesh;
  Adjacency adj;
  Labels gt;
  std::vector<uint8_t> dense;
};

Part load(const std::string& name) {
  Part p;
  p.mesh = normalized(weld(readMesh(test::dataDir() + "/" + name + ".stl").mesh).mesh);
  p.adj = buildAdjacency(p.mesh);
  p.gt = readLabels(test::dataDir() + "/" + name + ".gt.txt", 2);
  p.dense.resize(p.mesh.numFaces());
  for (size_t f = 0; f < p.dense.size(); ++f) p.dense[f] = !analytic(p.gt.types[f]);
  return p;
}

double analyticMiou(const Part& p, const std::vector<int32_t>& pred) {
  std::map<int64_t, double> ga;
  std::map<int32_t, double> pa;
  std::map<std::pair<int64_t, int32_t>, double> inter;
  std::map<int64_t, bool> an;
  for (size_t f = 0; f < pred.size(); ++f) {
    const double a = faceArea(p.mesh, f);
    ga[p.gt.ids[f]] += a;
    pa[pred[f]] += a;
    inter[{p.gt.ids[f], pred[f]}] += a;
    an[p.gt.ids[f]] = analytic(p.gt.types[f]);
  }
  std::map<int64_t, double> best;
  for (auto& [k, a] : inter)
    if (k.second >= 0) best[k.first] = std::max(best[k.first], a / (ga[k.first] + pa[k.second] - a));
  double s = 0;
  size_t n = 0;
  for (auto& [g, a] : ga)
    if (an[g]) s += best[g], ++n;
  return n ? s / double(n) : 1.0;
}

}  // namespace

TEST(SparseShared, ByteIdenticalForTheSameSeed) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data at " << test::dataDir();
  const Part p = load("real/occt__bug29241");
  const SparseResult a = segmentSparse(p.mesh, p.adj, p.dense), b = segmentSparse(p.mesh, p.adj, p.dense);
  EXPECT_EQ(a.region_of_face, b.region_of_face);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (size_t i = 0; i < a.regions.size(); ++i) {
    const Primitive &x = a.regions[i].fit, &y = b.regions[i].fit;
    EXPECT_EQ(std::memcmp(&x.point, &y.point, sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(&x.axis, &y.axis, sizeof(Vec3)), 0);
    EXPECT_EQ(x.radius, y.radius);
    EXPECT_EQ(x.angle, y.angle);
    EXPECT_EQ(a.regions[i].rms, b.regions[i].rms);
  }
}

TEST(SparseShared, QualityFloorOnRealParts) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data at " << test::dataDir();
  // Measured 0.99 / 0.99 / 1.0 (bench/sparse_quality); floors leave room
  // for harmless changes, not for regressions.
  const std::pair<const char*, double> parts[] = {{"real/occt__bug29241", 0.97},
                                                  {"real/so_arm100__Motor_holder_SO101_Base", 0.96},
                                                  {"genuine/featuretype", 0.97}};
  for (const auto& [name, floor] : parts) {
    const Part p = load(name);
    const SparseResult r = segmentSparse(p.mesh, p.adj, p.dense);
    EXPECT_GE(analyticMiou(p, r.region_of_face), floor) << name;
  }
}
