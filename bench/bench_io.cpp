// Read + weld + adjacency of a 1M-triangle binary STL (foundation issue).
// Two meshes, each written to a temporary file once: a torus tessellated
// 708 x 708 x 2 ~ 1.0M regular triangles (BM_*1M), and the CAD-like plate
// plateWithHoles(largePlateParams()) ~ 1.08M triangles, fans of slender
// plane triangles and hole strips with high-valence vertices (BM_*Plate1M).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/synth.h"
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

const std::string& platePath() {
  static const std::string p = [] {
    const std::string path = (std::filesystem::temp_directory_path() / "cadseg_bench_plate_1m.stl").string();
    writeStlBinary(path, plateWithHoles(largePlateParams()).mesh);
    return path;
  }();
  return p;
}

void readStl(benchmark::State& st, const std::string& p) {
  for (auto _ : st) {
    ReadResult r = readMesh(p);
    benchmark::DoNotOptimize(r.mesh.triangles.data());
    st.counters["triangles"] = double(r.mesh.numFaces());
  }
}

void weldStl(benchmark::State& st, const std::string& p) {
  const ReadResult r = readMesh(p);
  for (auto _ : st) {
    WeldResult w = weld(r.mesh);
    benchmark::DoNotOptimize(w.mesh.positions.data());
    st.counters["vertices"] = double(w.mesh.numVertices());
  }
}

void adjacencyStl(benchmark::State& st, const std::string& p) {
  const Mesh m = weld(readMesh(p).mesh).mesh;
  for (auto _ : st) {
    Adjacency a = buildAdjacency(m);
    benchmark::DoNotOptimize(a.pair.data());
  }
}

void readWeldAdjacencyStl(benchmark::State& st, const std::string& p) {
  for (auto _ : st) {
    const Mesh m = weld(readMesh(p).mesh).mesh;
    Adjacency a = buildAdjacency(m);
    benchmark::DoNotOptimize(a.pair.data());
    st.counters["triangles"] = double(m.numFaces());
  }
}

void BM_ReadStl1M(benchmark::State& st) { readStl(st, stlPath()); }
void BM_Weld1M(benchmark::State& st) { weldStl(st, stlPath()); }
void BM_Adjacency1M(benchmark::State& st) { adjacencyStl(st, stlPath()); }
void BM_ReadWeldAdjacency1M(benchmark::State& st) { readWeldAdjacencyStl(st, stlPath()); }
void BM_ReadStlPlate1M(benchmark::State& st) { readStl(st, platePath()); }
void BM_WeldPlate1M(benchmark::State& st) { weldStl(st, platePath()); }
void BM_AdjacencyPlate1M(benchmark::State& st) { adjacencyStl(st, platePath()); }
void BM_ReadWeldAdjacencyPlate1M(benchmark::State& st) { readWeldAdjacencyStl(st, platePath()); }

BENCHMARK(BM_ReadStl1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Weld1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Adjacency1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadWeldAdjacency1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadStlPlate1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WeldPlate1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AdjacencyPlate1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadWeldAdjacencyPlate1M)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
