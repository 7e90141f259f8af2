// Canonical face, corner and vertex order (beyond the paper; issue 15,
// results independent of input order). See include/cadseg/canonical.h.
#include "cadseg/canonical.h"

#include <algorithm>
#include <array>
#include <cstring>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace cadseg {

namespace {

// A double's bits as an unsigned key whose order is the numbers' order
// (negative numbers flipped): a total order, NaN included, so the sort is
// well defined on any input.
uint64_t orderedBits(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return (u >> 63) ? ~u : (u | (uint64_t(1) << 63));
}

std::array<uint64_t, 3> pointKey(const Vec3& p) { return {orderedBits(p.x), orderedBits(p.y), orderedBits(p.z)}; }

// Spreads the low 21 bits of v to every third bit.
uint64_t spread3(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

uint64_t quantize(double t) {
  if (!(t > 0)) return 0;  // NaN too
  if (t >= 1) return 0x1fffff;
  return uint64_t(t * double(0x200000));
}

}  // namespace

CanonicalMesh canonicalOrder(const Mesh& mesh) {
  const size_t nf = mesh.numFaces();
  const std::vector<Vec3>& P = mesh.positions;
  const Bounds b = bounds(mesh);
  const Vec3 ext = b.extent();
  const double l = std::max({ext.x, ext.y, ext.z});
  const double inv = l > 0 ? 1.0 / l : 0.0;
  // Per face: its corners rotated so that the corner sequence is smallest
  // (lexicographic on the three points), and its Morton code.
  std::vector<Tri> rot(nf);
  std::vector<uint64_t> morton(nf);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t f = r.begin(); f < r.end(); ++f) {
      const Tri& t = mesh.triangles[f];
      const std::array<std::array<uint64_t, 3>, 3> k{pointKey(P[t[0]]), pointKey(P[t[1]]), pointKey(P[t[2]])};
      int best = 0;
      for (int c = 1; c < 3; ++c) {
        const std::array<std::array<uint64_t, 3>, 3> a{k[c], k[(c + 1) % 3], k[(c + 2) % 3]},
            m{k[best], k[(best + 1) % 3], k[(best + 2) % 3]};
        if (a < m) best = c;
      }
      rot[f] = {t[best], t[(best + 1) % 3], t[(best + 2) % 3]};
      const Vec3 c = (P[t[0]] + P[t[1]] + P[t[2]]) / 3.0;
      morton[f] = spread3(quantize((c.x - b.min.x) * inv)) << 2 | spread3(quantize((c.y - b.min.y) * inv)) << 1 |
                  spread3(quantize((c.z - b.min.z) * inv));
    }
  });
  std::vector<uint32_t> order(nf);
  for (size_t f = 0; f < nf; ++f) order[f] = uint32_t(f);
  // A strict total order (the input index last), so the parallel sort's
  // result does not depend on how it splits the work.
  tbb::parallel_sort(order.begin(), order.end(), [&](uint32_t x, uint32_t y) {
    if (morton[x] != morton[y]) return morton[x] < morton[y];
    for (int c = 0; c < 3; ++c) {
      const auto kx = pointKey(P[rot[x][c]]), ky = pointKey(P[rot[y][c]]);
      if (kx != ky) return kx < ky;
    }
    return x < y;
  });
  morton = {};
  CanonicalMesh out;
  out.input_face = std::move(order);
  // Vertices numbered by first use in the canonical faces.
  std::vector<uint32_t> id(P.size(), UINT32_MAX);
  out.mesh.triangles.resize(nf);
  out.mesh.positions.reserve(P.size());
  for (size_t c = 0; c < nf; ++c) {
    const Tri& t = rot[out.input_face[c]];
    for (int k = 0; k < 3; ++k) {
      uint32_t& v = id[t[k]];
      if (v == UINT32_MAX) {
        v = uint32_t(out.mesh.positions.size());
        out.mesh.positions.push_back(P[t[k]]);
      }
      out.mesh.triangles[c][k] = v;
    }
  }
  return out;
}

}  // namespace cadseg
