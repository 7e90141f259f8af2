// Paper §4 acceptance on the synth fixtures (cadseg/synth.h): every
// plane/cylinder/cone segment recovered exactly (best IoU 1 per segment, the
// way score.py's seg_miou counts), cone half-angles, scale and determinism.
#include <gtest/gtest.h>

#include "test_util.h"

#include <ctime>
#include <cmath>
#include <map>

#include "cadseg/adjacency.h"
#include "cadseg/sparse.h"
#include "cadseg/synth.h"

using namespace cadseg;

namespace {

struct SparseRun {
  SparseResult r;
  double seconds = 0;
};

// Dense mask from the ground truth (sphere/torus/freeform dense): §4 alone.
SparseRun runFixture(const Fixture& fx, const SparseParams& p = {}) {
  const Mesh m = normalized(fx.mesh);
  const Adjacency adj = buildAdjacency(m);
  std::vector<uint8_t> dense(m.numFaces());
  for (size_t f = 0; f < dense.size(); ++f)
    dense[f] = !(fx.type[f] == SurfaceType::Plane || fx.type[f] == SurfaceType::Cylinder ||
                 fx.type[f] == SurfaceType::Cone);
  SparseRun out;
  // Thread CPU time: the build machine is shared, wall time is not ours.
  auto cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  };
  const double t0 = cpu();
  out.r = segmentSparse(m, adj, dense, p);
  out.seconds = cpu() - t0;
  return out;
}

// Mean over analytic GT segments of the best IoU (by area) with a region.
double analyticMiou(const Fixture& fx, const std::vector<int32_t>& pred) {
  std::map<int32_t, double> ga;
  std::map<int32_t, double> pa;
  std::map<std::pair<int32_t, int32_t>, double> inter;
  for (size_t f = 0; f < pred.size(); ++f) {
    const double a = faceArea(fx.mesh, f);
    ga[fx.segment[f]] += a;
    pa[pred[f]] += a;
    inter[{fx.segment[f], pred[f]}] += a;
  }
  std::map<int32_t, double> best;
  for (auto& [k, a] : inter)
    if (k.second >= 0) best[k.first] = std::max(best[k.first], a / (ga[k.first] + pa[k.second] - a));
  double s = 0;
  size_t n = 0;
  for (auto& [g, a] : ga) {
    const SurfaceType t = fx.segment_prim[g].type;
    if (t != SurfaceType::Plane && t != SurfaceType::Cylinder && t != SurfaceType::Cone) continue;
    s += best[g];
    ++n;
  }
  return n ? s / double(n) : 1.0;
}

size_t count(const SparseResult& r, SurfaceType t) {
  size_t n = 0;
  for (const Region& g : r.regions) n += g.type == t;
  return n;
}

}  // namespace

TEST(SparseSynth, PrismAndCylinder) {
  {
    const Fixture fx = prism(8);
    const SparseRun x = runFixture(fx);
    EXPECT_EQ(count(x.r, SurfaceType::Plane), 10u);
    EXPECT_EQ(x.r.regions.size(), 10u);
    EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
  }
  {
    const Fixture fx = cylinder(20, 40, 256);
    const SparseRun x = runFixture(fx);
    EXPECT_EQ(count(x.r, SurfaceType::Cylinder), 1u);
    EXPECT_EQ(x.r.regions.size(), 3u);
    EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
  }
}

TEST(SparseSynth, ConeFrustumAndSteppedShaft) {
  const Fixture fx = coneFrustum();
  const SparseRun x = runFixture(fx);
  ASSERT_EQ(count(x.r, SurfaceType::Cone), 1u);
  EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
  for (const Region& g : x.r.regions)
    if (g.type == SurfaceType::Cone) {
      EXPECT_NEAR(g.fit.angle, std::atan2(20.0 - 8.0, 15.0), 0.5 * M_PI / 180);
    }
  const Fixture sh = steppedShaft();
  const SparseRun y = runFixture(sh);
  EXPECT_EQ(count(y.r, SurfaceType::Cylinder), 2u);
  EXPECT_DOUBLE_EQ(analyticMiou(sh, y.r.region_of_face), 1.0);
}

TEST(SparseSynth, PlateWithCountersinksCounterboresBosses) {
  PlateParams p;
  p.holes_x = 5, p.holes_y = 4;
  p.countersinks = 5, p.counterbores = 4, p.bosses = 3;
  const Fixture fx = plateWithHoles(p);
  const SparseRun x = runFixture(fx);
  EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
  EXPECT_EQ(count(x.r, SurfaceType::Cone), 5u);
  for (const Region& g : x.r.regions)
    if (g.type == SurfaceType::Cone) {
      EXPECT_NEAR(g.fit.angle * 180 / M_PI, 45.0, 0.5);
    }
  EXPECT_TRUE(x.r.unassigned_sparse.empty());
}

TEST(SparseSynth, TwinHolesAreTwoCylinders) {
  const Fixture fx = twinHoles();
  const SparseRun x = runFixture(fx);
  EXPECT_EQ(count(x.r, SurfaceType::Cylinder), 2u);
  EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
}

TEST(SparseSynth, RotatedPlateIsStillExact) {
  PlateParams p;
  p.countersinks = 4;
  const Fixture fx = transformed(plateWithHoles(p), normalized(Vec3{1, 2, 3}), 0.7, {5, -3, 2});
  const SparseRun x = runFixture(fx);
  EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
}

TEST(SparseSynth, ScalePlateThousandHoles) {
  const Fixture fx = plateWithHoles(scalePlateParams());
  const SparseRun x = runFixture(fx);
  EXPECT_EQ(count(x.r, SurfaceType::Cylinder), 1000u);
  EXPECT_EQ(count(x.r, SurfaceType::Cone), 200u);
  EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
  // The time bar holds for optimised builds; sanitizers slow code 2-10x.
  if (!test::sanitized()) { EXPECT_LT(x.seconds, 1.0); }
}

TEST(SparseSynth, ThreeHundredAxes) {
  const Fixture fx = radialHoles(300);
  const SparseRun x = runFixture(fx);
  EXPECT_EQ(count(x.r, SurfaceType::Cylinder), 300u);
  EXPECT_DOUBLE_EQ(analyticMiou(fx, x.r.region_of_face), 1.0);
  // The time bar holds for optimised builds; sanitizers slow code 2-10x.
  if (!test::sanitized()) { EXPECT_LT(x.seconds, 1.0); }
}

TEST(SparseSynth, DeterministicAndSeedIndependent) {
  PlateParams p;
  p.countersinks = 3, p.bosses = 2;
  const Fixture fx = plateWithHoles(p);
  const SparseRun a = runFixture(fx), b = runFixture(fx);
  EXPECT_EQ(a.r.region_of_face, b.r.region_of_face);
  ASSERT_EQ(a.r.regions.size(), b.r.regions.size());
  for (size_t i = 0; i < a.r.regions.size(); ++i) {
    EXPECT_EQ(a.r.regions[i].fit.axis, b.r.regions[i].fit.axis);
    EXPECT_EQ(a.r.regions[i].rms, b.r.regions[i].rms);
  }
  for (uint64_t seed : {2ull, 99ull, 123456789ull}) {
    SparseParams q;
    q.seed = seed;
    EXPECT_EQ(runFixture(fx, q).r.region_of_face, a.r.region_of_face) << seed;
    EXPECT_EQ(runFixture(radialHoles(60), q).r.region_of_face, runFixture(radialHoles(60)).r.region_of_face) << seed;
  }
}
