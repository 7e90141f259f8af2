// Private: union-find over 0..n-1 ids. unite() keeps the smaller root, so
// the partition and its roots do not depend on the order of unions
// (deterministic labels for §4 patch merging, §5 mode grouping, STEP
// segment merging).
#pragma once
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace cadseg {

struct UnionFind {
  std::vector<uint32_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (a < b) p[b] = a; else p[a] = b;
  }
  // Root child joins root, which stays the root (the caller picks it).
  void link(uint32_t child, uint32_t root) { p[child] = root; }
};

}  // namespace cadseg
