// The one test mesh builder: analytic meshes assembled in a test, vertices
// welded by position, optional ground-truth segment per face. (The library's
// own fixtures with exact ground truth are in include/cadseg/synth.h.)
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"

namespace cadseg::test {

// The same triangles in another order: faces shuffled, each face's corners
// rotated and the vertices renumbered, all by seed. input_face[g] = the
// face of mesh that face g of the result is.
inline Mesh reordered(const Mesh& mesh, uint64_t seed, std::vector<uint32_t>* input_face) {
  uint64_t x = seed * 0x9e3779b97f4a7c15ULL + 1;
  auto next = [&] {  // splitmix64
    uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const size_t nf = mesh.numFaces(), nv = mesh.numVertices();
  std::vector<uint32_t> order(nf), vid(nv);
  for (size_t i = 0; i < nf; ++i) order[i] = uint32_t(i);
  for (size_t i = 0; i < nv; ++i) vid[i] = uint32_t(i);
  for (size_t i = nf; i > 1; --i) std::swap(order[i - 1], order[next() % i]);
  for (size_t i = nv; i > 1; --i) std::swap(vid[i - 1], vid[next() % i]);
  Mesh out;
  out.positions.resize(nv);
  for (size_t v = 0; v < nv; ++v) out.positions[vid[v]] = mesh.positions[v];
  for (uint32_t f : order) {
    const Tri& t = mesh.triangles[f];
    const int r = int(next() % 3);
    out.triangles.push_back({vid[t[r]], vid[t[(r + 1) % 3]], vid[t[(r + 2) % 3]]});
  }
  if (input_face) *input_face = order;
  return out;
}

struct MeshBuilder {
  Mesh mesh;
  std::vector<int> gt;               // per face: GT segment (-1 when the test gives none)
  std::vector<SurfaceType> gt_type;  // per segment
  // Welded on a 1e-9 grid of the mesh unit: one vertex per rounded position.
  std::map<std::tuple<long long, long long, long long>, uint32_t> index;

  uint32_t vertex(const Vec3& p) {
    const auto key = std::make_tuple(std::llround(p.x * 1e9), std::llround(p.y * 1e9), std::llround(p.z * 1e9));
    const auto [it, fresh] = index.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
    if (fresh) mesh.positions.push_back(p);
    return it->second;
  }
  // A new GT segment of type t; returns its id.
  int segment(SurfaceType t) {
    gt_type.push_back(t);
    return static_cast<int>(gt_type.size()) - 1;
  }
  // Triangle a b c (counter-clockwise seen from outside) on GT segment seg.
  void tri(const Vec3& a, const Vec3& b, const Vec3& c, int seg = -1) {
    mesh.triangles.push_back({vertex(a), vertex(b), vertex(c)});
    gt.push_back(seg);
  }
  // Quad a b c d counter-clockwise from outside: triangles (a, b, c), (a, c, d).
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int seg = -1) {
    tri(a, b, c, seg);
    tri(a, c, d, seg);
  }
};

// A triangle soup: three fresh vertices per triangle, as STL gives.
inline Mesh soup(const std::vector<std::array<Vec3, 3>>& tris) {
  Mesh m;
  for (const auto& t : tris) {
    const uint32_t b = static_cast<uint32_t>(m.positions.size());
    for (const Vec3& p : t) m.positions.push_back(p);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

// The soup of an indexed mesh (same triangles, unwelded).
inline Mesh soup(const Mesh& m) {
  std::vector<std::array<Vec3, 3>> tris(m.numFaces());
  for (size_t f = 0; f < m.numFaces(); ++f) tris[f] = {m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)};
  return soup(tris);
}

// Two triangles forming a unit square in z = 0.
inline Mesh unitSquare() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Closed, outward unit cube (12 triangles).
inline Mesh unitCube() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return m;
}

}  // namespace cadseg::test
