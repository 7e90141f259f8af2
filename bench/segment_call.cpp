// The library call from C++, timed for bench/python_overhead.py (issue 18:
// cadseg.segment on numpy arrays against segment() called from C++).
//   build/bench/segment_call MESH REPS [THREADS]
// Reads and welds MESH once, then prints the wall seconds of each of REPS
// calls of segment(mesh, params) (params.threads = THREADS, default 0), one
// per line; nothing else on stdout.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/weld.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: segment_call MESH REPS [THREADS]\n");
    return 2;
  }
  try {
    const cadseg::Mesh mesh = cadseg::weld(cadseg::readMesh(argv[1]).mesh).mesh;
    cadseg::PipelineParams params;
    params.threads = argc > 3 ? std::atoi(argv[3]) : 0;
    const int reps = std::atoi(argv[2]);
    for (int i = 0; i < reps; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const cadseg::Segmentation seg = cadseg::segment(mesh, params);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%.6f %zu\n", s, seg.regions.size());
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "segment_call: %s\n", e.what());
    return 2;
  }
  return 0;
}
