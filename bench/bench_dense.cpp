// Paper §5 speed: curvature (§5.1) and mean shift (§5.2) on one dense
// region of 200,000 faces (a finely meshed torus, R = 3, r = 1, scaled to a
// unit box). Reports faces/s as items_per_second.
//   build/bench/bench_dense [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "cadseg/adjacency.h"
#include "cadseg/dense.h"
#include "cadseg/face_metrics.h"

using namespace cadseg;

namespace {

Mesh makeTorus(int nu, int nv) {
  Mesh m;
  const double R = 3, r = 1;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      m.positions.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return normalized(m);
}

struct Fixture {
  Mesh mesh = makeTorus(1000, 100);  // 200,000 faces
  Adjacency adj = buildAdjacency(mesh);
  FaceMetrics fm = faceMetrics(mesh);  // built once, as the pipeline does
  std::vector<uint32_t> faces;
  std::vector<int32_t> group;
  std::vector<double> H;
  std::vector<Vec3> P;
  double l_m = 0;
  Fixture() {
    for (uint32_t f = 0; f < mesh.numFaces(); ++f) faces.push_back(f);
    group.assign(mesh.numFaces(), 0);
    H = meanCurvature(mesh, adj, fm, faces, group);
    P = faceCentroids(mesh);
    l_m = bounds(mesh).longestEdge();
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_Curvature(benchmark::State& state) {
  const Fixture& fx = fixture();
  CurvatureParams cp;
  cp.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(meanCurvature(fx.mesh, fx.adj, fx.fm, fx.faces, fx.group, cp));
  state.SetItemsProcessed(state.iterations() * fx.faces.size());
}

void BM_MeanShift(benchmark::State& state) {
  const Fixture& fx = fixture();
  MeanShiftParams mp;
  mp.threads = static_cast<int>(state.range(0));
  size_t clusters = 0;
  for (auto _ : state) {
    const auto r = meanShift(fx.P, fx.H, mp.beta_g * fx.l_m, mp.beta_c / fx.l_m, mp);
    clusters = r.num_clusters;
    benchmark::DoNotOptimize(r);
  }
  state.counters["clusters"] = static_cast<double>(clusters);
  state.SetItemsProcessed(state.iterations() * fx.faces.size());
}

void BM_SegmentDense(benchmark::State& state) {
  const Fixture& fx = fixture();
  const std::vector<uint8_t> dense(fx.mesh.numFaces(), 1);
  for (auto _ : state) benchmark::DoNotOptimize(segmentDense(fx.mesh, fx.adj, fx.fm, dense));
  state.SetItemsProcessed(state.iterations() * fx.faces.size());
}

}  // namespace

BENCHMARK(BM_Curvature)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeanShift)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SegmentDense)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
