// §3 timing: metric + sort + the paper's clustering (and the robust rule) on
// a 1M-triangle mesh with distinct m values: a finely tessellated torus
// ring (regular dense triangles) beside long strips (sparse), each vertex
// jittered so no two faces share m. BM_SplitSparseDenseWhole/RULE/ALL:
// RULE 1 paper, 0 robust; ALL 1 clusters every face (tiny_area 0; with the
// default 1e-5 the torus faces are tiny and only the 200k strip faces are
// clustered).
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

// What splitSparseDense does for the paper's rule: the metric, the sort by
// (log m, face id) and the clustering, on all 1M faces.
void BM_MetricSortPaper(benchmark::State& st) {
  const Mesh& m = mesh();
  for (auto _ : st) {
    std::vector<double> lm = logMetric(m);
    const std::vector<uint32_t> order = detail::sortByLogM(lm);
    std::vector<double> sorted(lm.size());
    for (size_t i = 0; i < sorted.size(); ++i) sorted[i] = lm[order[i]];
    benchmark::DoNotOptimize(paperDividingIndex(sorted));
  }
  st.counters["faces"] = static_cast<double>(m.numFaces());
}

void BM_MetricOnly(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(logMetric(mesh()).data());
}

void BM_SortOnly(benchmark::State& st) {
  const std::vector<double> lm = logMetric(mesh());
  for (auto _ : st) benchmark::DoNotOptimize(detail::sortByLogM(lm).data());
}

// The same comparison sort as the library used before the radix sort.
void BM_StdSortOnly(benchmark::State& st) {
  const std::vector<double> lm = logMetric(mesh());
  for (auto _ : st) {
    std::vector<uint32_t> order(lm.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return lm[a] != lm[b] ? lm[a] < lm[b] : a < b; });
    benchmark::DoNotOptimize(order.data());
  }
}

void BM_PaperClusteringOnly(benchmark::State& st) {
  std::vector<double> lm = logMetric(mesh());
  std::sort(lm.begin(), lm.end());
  for (auto _ : st) benchmark::DoNotOptimize(paperDividingIndex(lm));
}

// The exact heap alone (what paperDividingIndex falls back to when equal
// values make the O(n) merging hand over).
void BM_PaperHeapOnly(benchmark::State& st) {
  std::vector<double> lm = logMetric(mesh());
  std::sort(lm.begin(), lm.end());
  for (auto _ : st) benchmark::DoNotOptimize(detail::paperDividingIndexHeap(lm));
}

// Many equal values (log m rounded to 1e-3, as a regular tessellation's
// repeated triangles give): paperDividingIndex takes the heap.
void BM_PaperClusteringTies(benchmark::State& st) {
  std::vector<double> lm = logMetric(mesh());
  for (double& x : lm) x = std::round(x * 1000) / 1000;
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
  if (st.range(1)) p.tiny_area = 0;  // all 1M faces in the clustering
  for (auto _ : st) benchmark::DoNotOptimize(splitSparseDense(m, adj, p).dense_count);
}

// The robust rule's neighbourhood tests alone, every face a candidate (the
// worst case of the doubly-curved test: the line puts every face sparse).
void BM_FlatFaces(benchmark::State& st) {
  const Mesh& m = mesh();
  const Adjacency adj = buildAdjacency(m);
  const std::vector<Vec3> n = faceNormals(m);
  for (auto _ : st) benchmark::DoNotOptimize(detail::flatFaces(n, adj, SplitParams{}).size());
}

void BM_DoublyCurvedAllCandidates(benchmark::State& st) {
  const Mesh& m = mesh();
  const Adjacency adj = buildAdjacency(m);
  const std::vector<uint8_t> all(m.numFaces(), 1);
  const std::vector<Vec3> n = faceNormals(m);
  for (auto _ : st) benchmark::DoNotOptimize(detail::doublyCurvedFaces(n, adj, SplitParams{}, all).size());
}

}  // namespace

BENCHMARK(BM_FlatFaces)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DoublyCurvedAllCandidates)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MetricSortPaper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MetricOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SortOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StdSortOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperClusteringOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperHeapOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperClusteringTies)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RobustRuleOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SplitSparseDenseWhole)->Args({1, 0})->Args({0, 0})->Args({1, 1})->Args({0, 1})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
