// Paper §3 acceptance on the shared data (issue 3): per folder, the mean over
// models of the share of GT plane/cylinder/cone area the default split puts
// sparse and of GT sphere/torus/freeform area it puts dense is at least 0.9,
// and the default beats the paper's rule there. bench/split_quality prints
// the same figures per model. Skipped when the data folder is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/split.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;
namespace fs = std::filesystem;

namespace {

struct Means {
  double sparse = 0, dense = 0;  // means over the models with such area
  int models = 0;
};

// Per model: sparse share of GT analytic area, dense share of GT blend area.
Means folderMeans(const std::string& folder, const SplitParams& params) {
  std::vector<fs::path> stls;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".stl" && fs::exists(fs::path(e.path()).replace_extension(".gt.txt")))
      stls.push_back(e.path());
  std::sort(stls.begin(), stls.end());
  double ss = 0, ds = 0;
  int sn = 0, dn = 0;
  for (const fs::path& p : stls) {
    const Mesh scaled = normalized(weld(readMesh(p.string()).mesh).mesh);
    const Labels gt = readLabels(fs::path(p).replace_extension(".gt.txt").string(), 2);
    EXPECT_EQ(gt.types.size(), scaled.numFaces()) << p;
    if (gt.types.size() != scaled.numFaces()) continue;
    const SplitResult r = splitSparseDense(scaled, buildAdjacency(scaled), params);
    double sp = 0, sp_ok = 0, de = 0, de_ok = 0;
    for (size_t f = 0; f < r.dense.size(); ++f) {
      const double a = faceArea(scaled, f);
      const std::string& t = gt.types[f];
      if (t == "plane" || t == "cylinder" || t == "cone") {
        sp += a;
        sp_ok += r.dense[f] ? 0 : a;
      } else {
        de += a;
        de_ok += r.dense[f] ? a : 0;
      }
    }
    if (sp > 0) { ss += sp_ok / sp; ++sn; }
    if (de > 0) { ds += de_ok / de; ++dn; }
  }
  Means m;
  m.models = static_cast<int>(stls.size());
  m.sparse = sn ? ss / sn : 1;
  m.dense = dn ? ds / dn : 1;
  return m;
}

}  // namespace

TEST(SplitShared, DefaultMeansAtLeastPointNineAndAbovePaper) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  SplitParams paper;
  paper.rule = SplitRule::Paper;
  SplitParams no_curved;
  no_curved.doubly_curved_ratio = 0;
  for (const char* name : {"real", "synth", "genuine"}) {
    SCOPED_TRACE(name);
    const std::string folder = test::dataDir() + "/" + name;
    const Means d = folderMeans(folder, {});
    const Means pr = folderMeans(folder, paper);
    const Means nc = folderMeans(folder, no_curved);
    ASSERT_GT(d.models, 0);
    std::printf("[ split    ] %-8s %2d models, sparse / dense: default %.3f / %.3f, paper %.3f / %.3f, "
                "without the doubly-curved test %.3f / %.3f\n",
                name, d.models, d.sparse, d.dense, pr.sparse, pr.dense, nc.sparse, nc.dense);
    EXPECT_GE(d.sparse, 0.9);
    EXPECT_GE(d.dense, 0.9);
    // Beats the paper's rule: a higher mean of the two shares.
    EXPECT_GT(d.sparse + d.dense, pr.sparse + pr.dense);
  }
}
