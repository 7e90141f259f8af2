// §3 timing: metric + sort + the paper's clustering (and the robust rule) on
// a 1M-triangle mesh with distinct m values: a finely tessellated torus
// ring (regular dense triangles) beside long strips (sparse), each vertex
// jittered so no two faces share m.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "cadseg/adjacency.h"
#include "cadseg/split.h"
#include "cluster/split_rules.h"

using namespace cadseg;

namespace {

Mesh millionTriangles() {
  Mesh m;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jit(-1e-4, 1e-4);
  const int nu = 1000, nv = 400;  // torus grid: 800k triangles
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      const double r = 0.4 + 0.05 * std::cos(v);
      m.positions.push_back({0.5 + r * std::cos(u) + jit(rng), 0.5 + r * std::sin(u) + jit(rng),
                             0.05 * std::sin(v) + jit(rng)});
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const uint32_t a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                     d = i * nv + (j + 1) % nv;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  // Strips: 200k long thin triangles.
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  const int ns = 100000;
  for (int k = 0; k <= ns; ++k) {
    const double y = static_cast<double>(k) / ns;
    m.positions.push_back({0.0, y, 1.0 + jit(rng)});
    m.positions.push_back({1.0, y + jit(rng), 1.0});
  }
  for (int k = 0; k < ns; ++k) {
    const uint32_t a = base + 2 * k, b = a + 1, c = a + 3, d = a + 2;
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  }
  return normalized(m);
}

const Mesh& mesh() {
  static const Mesh m = millionTriangles();
  return m;
}

void BM_MetricSortPaper(benchmark::State& st) {
  const Mesh& m = mesh();
  for (auto _ : st) {
    std::vector<double> lm = logMetric(m);
    std::vector<uint32_t> order(lm.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return lm[a] != lm[b] ? lm[a] < lm[b] : a < b; });
    std::vector<double> sorted(lm.size());
    for (size_t i = 0; i < sorted.size(); ++i) sorted[i] = lm[order[i]];
    benchmark::DoNotOptimize(paperDividingIndex(sorted));
  }
  st.counters["faces"] = static_cast<double>(m.numFaces());
}

void BM_PaperClusteringOnly(benchmark::State& st) {
  std::vector<double> lm = logMetric(mesh());
  std::sort(lm.begin(), lm.end());
  for (auto _ : st) benchmark::DoNotOptimize(paperDividingIndex(lm));
}

void BM_RobustRuleOnly(benchmark::State& st) {
  std::vector<double> lm = logMetric(mesh());
  std::sort(lm.begin(), lm.end());
  for (auto _ : st) benchmark::DoNotOptimize(detail::robustDividingIndex(lm, {}));
}

void BM_SplitSparseDenseWhole(benchmark::State& st) {
  const Mesh& m = mesh();
  const Adjacency adj = buildAdjacency(m);
  SplitParams p;
  p.rule = st.range(0) ? SplitRule::Paper : SplitRule::Robust;
  for (auto _ : st) benchmark::DoNotOptimize(splitSparseDense(m, adj, p).dense_count);
}

}  // namespace

BENCHMARK(BM_MetricSortPaper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperClusteringOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RobustRuleOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SplitSparseDenseWhole)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
