// Vertex welding (foundation of paper §3's adjacency): exact position match
// through an open-addressing hash, or a tolerance weld through a grid.
#include "cadseg/weld.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "cadseg/error.h"

namespace cadseg {

namespace {

uint64_t bitsOf(double d) {
  if (d == 0) d = 0;  // -0 and +0 are the same position
  uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}

uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}

uint64_t hashPos(const Vec3& p) {
  return mix(bitsOf(p.x) * 0x9E3779B97F4A7C15ULL ^ mix(bitsOf(p.y) + 0x632BE59BD9B4E019ULL) ^
             (bitsOf(p.z) * 0xC2B2AE3D27D4EB4FULL));
}

bool samePos(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

WeldResult weldExact(const Mesh& in) {
  const size_t n = in.positions.size();
  WeldResult r;
  r.vertex_map.assign(n, kNoVertex);
  // Slots hold (hash, welded id): positions are only compared on a full
  // hash match. The table starts at n/2 slots (a triangle soup has about n/6
  // distinct vertices) and doubles at half load.
  struct Slot {
    uint64_t hash;
    uint32_t id;
  };
  size_t cap = std::bit_ceil(std::max<size_t>(64, n / 2));
  std::vector<Slot> table(cap, Slot{0, kNoVertex});
  // Consecutive triangles of CAD exports share vertices: a small
  // direct-mapped cache of recent vertices answers most look-ups in L2.
  constexpr size_t kCache = 1 << 14;
  std::vector<Slot> recent(kCache, Slot{0, kNoVertex});
  auto insert = [&](uint64_t hv, uint32_t id) {
    size_t h = hv & (cap - 1);
    while (table[h].id != kNoVertex) h = (h + 1) & (cap - 1);
    table[h] = {hv, id};
  };
  r.mesh.positions.reserve(std::min<size_t>(n, 1 << 20));
  std::vector<uint64_t> hashes;  // of welded vertices, for rehashing
  // Number welded vertices by first use in triangle order, so the welded
  // mesh does not depend on how the file listed unused vertices.
  for (const Tri& t : in.triangles) {
    for (uint32_t v : t) {
      if (r.vertex_map[v] != kNoVertex) continue;
      const Vec3& p = in.positions[v];
      const uint64_t hv = hashPos(p);
      Slot& c = recent[hv & (kCache - 1)];
      if (c.id != kNoVertex && c.hash == hv && samePos(r.mesh.positions[c.id], p)) {
        r.vertex_map[v] = c.id;
        continue;
      }
      size_t h = hv & (cap - 1);
      uint32_t found = kNoVertex;
      for (; table[h].id != kNoVertex; h = (h + 1) & (cap - 1))
        if (table[h].hash == hv && samePos(r.mesh.positions[table[h].id], p)) {
          found = table[h].id;
          break;
        }
      if (found == kNoVertex) {
        found = static_cast<uint32_t>(r.mesh.positions.size());
        r.mesh.positions.push_back(p);
        hashes.push_back(hv);
        table[h] = {hv, found};
        if (2 * hashes.size() > cap) {
          cap *= 2;
          table.assign(cap, Slot{0, kNoVertex});
          for (uint32_t i = 0; i < hashes.size(); ++i) insert(hashes[i], i);
        }
      }
      r.vertex_map[v] = found;
      c = {hv, found};
    }
  }
  // The reserve above guessed high (a closed mesh has about n/6 vertices):
  // the welded mesh lives through the whole run, so it keeps only its size.
  r.mesh.positions.shrink_to_fit();
  return r;
}

WeldResult weldTolerance(const Mesh& in, double tol) {
  WeldResult r;
  r.vertex_map.assign(in.positions.size(), kNoVertex);
  const double cell = tol;
  auto key = [&](int64_t i, int64_t j, int64_t k) {
    return mix(uint64_t(i) * 73856093ULL ^ uint64_t(j) * 19349663ULL ^ uint64_t(k) * 83492791ULL);
  };
  std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
  const double t2 = tol * tol;
  for (const Tri& t : in.triangles) {
    for (uint32_t v : t) {
      if (r.vertex_map[v] != kNoVertex) continue;
      const Vec3& p = in.positions[v];
      const int64_t ci = int64_t(std::floor(p.x / cell)), cj = int64_t(std::floor(p.y / cell)),
                    ck = int64_t(std::floor(p.z / cell));
      // The closest earlier representative within tol (lowest id on ties).
      uint32_t best = kNoVertex;
      double bestd = t2;
      for (int64_t di = -1; di <= 1; ++di)
        for (int64_t dj = -1; dj <= 1; ++dj)
          for (int64_t dk = -1; dk <= 1; ++dk) {
            auto it = grid.find(key(ci + di, cj + dj, ck + dk));
            if (it == grid.end()) continue;
            for (uint32_t w : it->second) {
              const double d = norm2(r.mesh.positions[w] - p);
              if (d <= bestd && (d < bestd || w < best)) { bestd = d; best = w; }
            }
          }
      if (best == kNoVertex) {
        best = static_cast<uint32_t>(r.mesh.positions.size());
        r.mesh.positions.push_back(p);
        grid[key(ci, cj, ck)].push_back(best);
      }
      r.vertex_map[v] = best;
    }
  }
  return r;
}

}  // namespace

WeldResult weld(const Mesh& in, const WeldParams& params) {
  if (!(params.tolerance >= 0) || !std::isfinite(params.tolerance))
    throw Error("weld tolerance must be a finite number >= 0 (got " + std::to_string(params.tolerance) + ")");
  for (const Tri& t : in.triangles)
    for (uint32_t v : t)
      if (v >= in.positions.size()) throw Error("mesh triangle refers to vertex " + std::to_string(v) + " of " +
                                                std::to_string(in.positions.size()));
  WeldResult r;
  const double l = bounds(in).longestEdge();
  if (params.tolerance > 0 && l > 0) r = weldTolerance(in, params.tolerance * l);
  else r = weldExact(in);
  r.mesh.triangles.resize(in.triangles.size());
  for (size_t f = 0; f < in.triangles.size(); ++f)
    for (int c = 0; c < 3; ++c) r.mesh.triangles[f][c] = r.vertex_map[in.triangles[f][c]];
  return r;
}

}  // namespace cadseg
