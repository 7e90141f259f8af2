// libFuzzer target: the OFF reader, then welding, adjacency and mesh facts
// on whatever it accepts. Any exception other than cadseg::Error is a bug.
#include <cstdint>
#include <string_view>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cadseg::ReadOptions opt;
  opt.format = cadseg::MeshFormat::Off;
  opt.max_triangles = 200000;  // keep single inputs fast
  try {
    const cadseg::ReadResult r =
        cadseg::readMeshFromMemory(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.off", opt);
    const cadseg::Mesh m = cadseg::weld(r.mesh).mesh;
    const cadseg::Adjacency a = cadseg::buildAdjacency(m);
    (void)cadseg::meshInfo(m, a);
  } catch (const cadseg::Error&) {
  }
  return 0;
}
