// Read + weld + adjacency of a 1M-triangle binary STL (foundation issue).
// The mesh: a torus tessellated 708 x 708 x 2 ~ 1.0M triangles, written to a
// temporary file once.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"

using namespace cadseg;

namespace {

Mesh torus(int nu, int nv, double R, double r) {
  Mesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      m.positions.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return uint32_t((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

const std::string& stlPath() {
  static const std::string p = [] {
    const std::string path = (std::filesystem::temp_directory_path() / "cadseg_bench_1m.stl").string();
    writeStlBinary(path, torus(708, 708, 40.0, 11.0));
    return path;
  }();
  return p;
}

void BM_ReadStl1M(benchmark::State& st) {
  const std::string& p = stlPath();
  for (auto _ : st) {
    ReadResult r = readMesh(p);
    benchmark::DoNotOptimize(r.mesh.triangles.data());
    st.counters["triangles"] = double(r.mesh.numFaces());
  }
}
BENCHMARK(BM_ReadStl1M)->Unit(benchmark::kMillisecond);

void BM_Weld1M(benchmark::State& st) {
  const ReadResult r = readMesh(stlPath());
  for (auto _ : st) {
    WeldResult w = weld(r.mesh);
    benchmark::DoNotOptimize(w.mesh.positions.data());
    st.counters["vertices"] = double(w.mesh.numVertices());
  }
}
BENCHMARK(BM_Weld1M)->Unit(benchmark::kMillisecond);

void BM_Adjacency1M(benchmark::State& st) {
  const Mesh m = weld(readMesh(stlPath()).mesh).mesh;
  for (auto _ : st) {
    Adjacency a = buildAdjacency(m);
    benchmark::DoNotOptimize(a.pair.data());
  }
}
BENCHMARK(BM_Adjacency1M)->Unit(benchmark::kMillisecond);

void BM_ReadWeldAdjacency1M(benchmark::State& st) {
  const std::string& p = stlPath();
  for (auto _ : st) {
    const Mesh m = weld(readMesh(p).mesh).mesh;
    Adjacency a = buildAdjacency(m);
    benchmark::DoNotOptimize(a.pair.data());
  }
}
BENCHMARK(BM_ReadWeldAdjacency1M)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
