// libFuzzer target: the whole method (cadseg::segment, paper §3 -> §4 -> §5
// and typing, default parameters) on small meshes decoded from the input, by
// the path `cadseg segment` takes (read, weld, segment). Only cadseg::Error
// may escape the pipeline; anything else, a crash or a hang is a finding.
//
// The first byte picks the decoder (all keep meshes at most ~200 triangles so
// one input runs in milliseconds):
//   0: the rest is a binary STL (at most 200 triangles);
//   1: a triangle soup: vertices on a coarse grid (so duplicates, collinear
//      and degenerate triangles are common), then index triples — repeated
//      indices, duplicate and flipped faces, non-manifold fans;
//   2: a parametric grid (plane, cylinder, cone, sphere, torus or height
//      field, u x v cells) whose vertices the bytes perturb, plus appended
//      triangles from the rest (duplicates, flipped copies, bridges) — closer
//      to CAD meshes, so the sparse and dense stages see real work.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/weld.h"

namespace {

constexpr size_t kMaxTriangles = 200;

struct Bytes {
  const uint8_t* p;
  size_t n;
  size_t i = 0;
  bool empty() const { return i >= n; }
  uint8_t next() { return i < n ? p[i++] : 0; }
};

cadseg::Mesh soup(Bytes& b) {
  cadseg::Mesh m;
  const size_t nv = 3 + b.next() % 62;
  for (size_t v = 0; v < nv; ++v) {
    const double x = (int(b.next()) - 128) / 16.0, y = (int(b.next()) - 128) / 16.0, z = (int(b.next()) - 128) / 16.0;
    m.positions.push_back({x, y, z});
  }
  while (!b.empty() && m.triangles.size() < kMaxTriangles)
    m.triangles.push_back({uint32_t(b.next() % nv), uint32_t(b.next() % nv), uint32_t(b.next() % nv)});
  return m;
}

cadseg::Mesh grid(Bytes& b) {
  cadseg::Mesh m;
  const int kind = b.next() % 6;
  const int nu = 2 + b.next() % 10, nv = 1 + b.next() % 6;  // at most 12 x 7 cells, 168 triangles
  const double scale = std::ldexp(1.0, int(b.next() % 16) - 6);  // 1/64 .. 512: units vary
  const double pert = (b.next() % 4 == 0) ? 1e-3 : 0.0;
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double u = double(i) / nu, v = double(j) / nv;
      const double a = 2 * pi * u * 0.75;  // open surfaces: no seam to weld
      double x, y, z;
      switch (kind) {
        case 0: x = u; y = v; z = 0; break;
        case 1: x = std::cos(a); y = std::sin(a); z = v; break;
        case 2: x = (1 + v) * std::cos(a); y = (1 + v) * std::sin(a); z = v; break;
        case 3: {
          const double t = pi * (0.1 + 0.8 * v);
          x = std::sin(t) * std::cos(a); y = std::sin(t) * std::sin(a); z = std::cos(t);
          break;
        }
        case 4: {
          const double t = 2 * pi * v * 0.75;
          x = (2 + 0.5 * std::cos(t)) * std::cos(a); y = (2 + 0.5 * std::cos(t)) * std::sin(a); z = 0.5 * std::sin(t);
          break;
        }
        default: x = u; y = v; z = (int(b.next()) - 128) / 512.0; break;
      }
      const double d = pert * (int(b.next()) - 128);
      m.positions.push_back({scale * (x + d), scale * (y + d), scale * (z + d)});
    }
  const auto id = [&](int i, int j) { return uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  // Damage from the remaining bytes.
  const uint32_t n = uint32_t(m.positions.size());
  while (!b.empty() && m.triangles.size() < kMaxTriangles) {
    const uint8_t op = b.next();
    const size_t t = b.next() % m.triangles.size();
    cadseg::Tri tri = m.triangles[t];
    switch (op % 4) {
      case 0: m.triangles.push_back(tri); break;                                 // duplicate
      case 1: std::swap(tri[1], tri[2]); m.triangles[t] = tri; break;            // flip in place
      case 2: m.triangles.push_back({tri[0], tri[1], uint32_t(b.next() % n)}); break;  // fan / bridge
      default: m.triangles[t] = {tri[0], tri[0], tri[1]}; break;                 // degenerate
    }
  }
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  Bytes b{data + 1, size - 1};
  try {
    cadseg::Mesh raw;
    switch (data[0] % 3) {
      case 0: {
        cadseg::ReadOptions opt;
        opt.format = cadseg::MeshFormat::StlBinary;
        opt.max_triangles = kMaxTriangles;
        raw = cadseg::readMeshFromMemory(std::string_view(reinterpret_cast<const char*>(b.p), b.n), "fuzz.stl", opt)
                  .mesh;
        break;
      }
      case 1: raw = soup(b); break;
      default: raw = grid(b); break;
    }
    const cadseg::Mesh m = cadseg::weld(raw).mesh;
    cadseg::PipelineParams params;
    params.threads = 1;  // libFuzzer runs one input at a time; keep it reproducible
    const cadseg::Segmentation seg = cadseg::segment(m, params);
    // The documented postconditions: one label per face, ids in range.
    if (seg.region_of_face.size() != m.numFaces() || seg.dense.size() != m.numFaces()) __builtin_trap();
    for (int32_t r : seg.region_of_face)
      if (r >= int32_t(seg.regions.size())) __builtin_trap();
  } catch (const cadseg::Error&) {
  }
  return 0;
}
