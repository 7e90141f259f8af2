// Beyond the paper: per-stage and whole-pipeline timing at scale (issue 14).
// Inputs: the built-in 1,000-hole plate fixture (synth scalePlateParams, runs
// anywhere) and every *.stl in $CADSEG_BENCH_MESHES (bench/make-meshes.sh
// writes them; skipped with a message when unset). Stages, each on the
// previous stage's real output: read, weld, face metrics, adjacency, split
// (§3), sparse (§4: patches, Hough, merge; counters give their counts),
// dense (§5: curvature and mean shift, counters give each one's ms),
// pipeline (segment(): counters give every stage's and every typing pass's
// ms), output (the PLY the CLI writes).
//   CADSEG_BENCH_MESHES=DIR build/bench/bench_pipeline --benchmark_filter=pipeline
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"
#include "cadseg/weld.h"

using namespace cadseg;
namespace fs = std::filesystem;

namespace {

// One input and its stage outputs, each built on first use and kept, so a
// stage's benchmark times that stage alone on real input.
struct Input {
  std::string name, path;  // path empty: built-in fixture
  std::unique_ptr<Mesh> raw, welded, scaled;
  std::unique_ptr<FaceMetrics> fm;
  std::unique_ptr<Adjacency> adj;
  std::unique_ptr<SplitResult> split;
  std::unique_ptr<std::vector<uint8_t>> rest;  // faces §4 leaves to §5

  const Mesh& rawMesh() {
    if (!raw) raw = std::make_unique<Mesh>(path.empty() ? plateWithHoles(scalePlateParams()).mesh : readMesh(path).mesh);
    return *raw;
  }
  const Mesh& weldedMesh() {
    if (!welded) welded = std::make_unique<Mesh>(weld(rawMesh()).mesh);
    return *welded;
  }
  const Mesh& s() {
    if (!scaled) scaled = std::make_unique<Mesh>(normalized(weldedMesh()));
    return *scaled;
  }
  const FaceMetrics& metrics() {
    if (!fm) fm = std::make_unique<FaceMetrics>(faceMetrics(s()));
    return *fm;
  }
  const Adjacency& adjacency() {
    if (!adj) adj = std::make_unique<Adjacency>(buildAdjacency(s()));
    return *adj;
  }
  // As the pipeline does with default parameters (pipeline.cpp).
  const SplitResult& splitResult() {
    if (!split) split = std::make_unique<SplitResult>(splitSparseDense(s(), adjacency(), metrics()));
    return *split;
  }
  std::vector<uint8_t> toDense() {
    std::vector<uint8_t> d = splitResult().dense;
    for (uint32_t f : splitResult().doubly_curved) d[f] = 0;
    return d;
  }
  const std::vector<uint8_t>& restMask() {
    if (!rest) {
      const SparseResult sp = segmentSparse(s(), adjacency(), metrics(), toDense());
      rest = std::make_unique<std::vector<uint8_t>>(s().numFaces());
      for (size_t f = 0; f < rest->size(); ++f) (*rest)[f] = sp.region_of_face[f] < 0;
    }
    return *rest;
  }
};

std::vector<std::unique_ptr<Input>> inputs() {
  std::vector<std::unique_ptr<Input>> in;
  in.push_back(std::make_unique<Input>());
  in.back()->name = "fixture_plate1000";
  const char* dir = std::getenv("CADSEG_BENCH_MESHES");
  if (!dir || !*dir) {
    std::cerr << "bench_pipeline: CADSEG_BENCH_MESHES unset: only the built-in fixture is measured "
                 "(set it to the folder bench/make-meshes.sh wrote)\n";
    return in;
  }
  std::vector<fs::path> stls;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".stl") stls.push_back(e.path());
  std::sort(stls.begin(), stls.end());
  if (stls.empty()) std::cerr << "bench_pipeline: no .stl in CADSEG_BENCH_MESHES=" << dir << "\n";
  for (const fs::path& p : stls) {
    in.push_back(std::make_unique<Input>());
    in.back()->name = p.stem().string();
    in.back()->path = p.string();
  }
  return in;
}

void faces(benchmark::State& st, Input& in) {
  st.counters["faces"] = double(in.s().numFaces());
  st.SetItemsProcessed(int64_t(st.iterations()) * int64_t(in.s().numFaces()));
}

void bmRead(benchmark::State& st, Input* in) {
  for (auto _ : st) benchmark::DoNotOptimize(readMesh(in->path).mesh.triangles.data());
  faces(st, *in);
}
void bmWeld(benchmark::State& st, Input* in) {
  const Mesh& m = in->rawMesh();
  for (auto _ : st) benchmark::DoNotOptimize(weld(m).mesh.positions.data());
  faces(st, *in);
}
void bmMetrics(benchmark::State& st, Input* in) {
  const Mesh& m = in->s();
  for (auto _ : st) benchmark::DoNotOptimize(faceMetrics(m).normal.data());
  faces(st, *in);
}
void bmAdjacency(benchmark::State& st, Input* in) {
  const Mesh& m = in->s();
  for (auto _ : st) benchmark::DoNotOptimize(buildAdjacency(m).edge_he.data());
  faces(st, *in);
}
void bmSplit(benchmark::State& st, Input* in) {
  const Mesh& m = in->s();
  const Adjacency& adj = in->adjacency();
  const FaceMetrics& fm = in->metrics();
  size_t nd = 0;
  for (auto _ : st) {
    const SplitResult r = splitSparseDense(m, adj, fm);
    nd = size_t(std::count(r.dense.begin(), r.dense.end(), uint8_t(1)));
  }
  st.counters["dense_faces"] = double(nd);
  faces(st, *in);
}
void bmSparse(benchmark::State& st, Input* in) {
  const std::vector<uint8_t> d = in->toDense();
  SparseResult r;
  for (auto _ : st) r = segmentSparse(in->s(), in->adjacency(), in->metrics(), d);
  st.counters["patches"] = double(r.initial_patches);
  st.counters["hough_planes"] = double(r.hough_planes);
  st.counters["regions"] = double(r.regions.size());
  faces(st, *in);
}
void bmDense(benchmark::State& st, Input* in) {
  const std::vector<uint8_t>& rest = in->restMask();
  DenseResult r;
  for (auto _ : st) r = segmentDense(in->s(), in->adjacency(), in->metrics(), rest);
  st.counters["dense_faces"] = double(std::count(rest.begin(), rest.end(), uint8_t(1)));
  st.counters["curvature_ms"] = 1e3 * r.seconds_curvature;
  st.counters["meanshift_ms"] = 1e3 * r.seconds_meanshift;
  faces(st, *in);
}
// The whole of segment() on the welded mesh, as `cadseg segment` calls it.
void bmPipeline(benchmark::State& st, Input* in) {
  const Mesh& m = in->weldedMesh();
  Segmentation seg;
  for (auto _ : st) seg = segment(m);
  const PipelineStats& s = seg.stats;
  st.counters["split_ms"] = 1e3 * s.T_c;
  st.counters["sparse_ms"] = 1e3 * s.T_s;
  st.counters["curvature_ms"] = 1e3 * s.T_u;
  st.counters["meanshift_ms"] = 1e3 * s.T_m;
  st.counters["typing_ms"] = 1e3 * s.T_typing;
  for (const TypingPassTime& t : s.typing_passes) st.counters["typing." + t.name + "_ms"] = 1e3 * t.seconds;
  st.counters["regions"] = double(seg.regions.size());
  faces(st, *in);
}
void bmOutput(benchmark::State& st, Input* in) {
  const Mesh& m = in->weldedMesh();
  const Segmentation seg = segment(m);
  std::vector<uint8_t> rgb(3 * m.numFaces());
  for (size_t f = 0; f < m.numFaces(); ++f) {
    const auto c = regionColor(seg.region_of_face[f]);
    std::copy(c.begin(), c.end(), rgb.begin() + 3 * f);
  }
  const std::string path = (fs::temp_directory_path() / ("cadseg_bench_" + in->name + ".ply")).string();
  for (auto _ : st) writePly(path, m, rgb);
  std::remove(path.c_str());
  faces(st, *in);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static std::vector<std::unique_ptr<Input>> in = inputs();
  const std::vector<std::pair<std::string, void (*)(benchmark::State&, Input*)>> stages = {
      {"read", bmRead},   {"weld", bmWeld},   {"metrics", bmMetrics},   {"adjacency", bmAdjacency},
      {"split", bmSplit}, {"sparse", bmSparse}, {"dense", bmDense}, {"pipeline", bmPipeline},
      {"output", bmOutput}};
  for (auto& i : in)
    for (const auto& [stage, fn] : stages) {
      if (stage == "read" && i->path.empty()) continue;
      benchmark::RegisterBenchmark((stage + "/" + i->name).c_str(), fn, i.get())
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()
          ->UseRealTime();
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
