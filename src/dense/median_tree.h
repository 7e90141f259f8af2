// Paper §5 support: the size of the binary trees §5 builds by median splits
// (the curvature BVH, the mean shift's window-sum tree), so that each can
// reserve its nodes once instead of outgrowing a guess.
#pragma once
#include <cstddef>
#include <initializer_list>

namespace cadseg::dense {

// Nodes of the tree over n items when every node of more than leaf_size
// items splits at its median (begin + count / 2); a tree that stops early
// (coinciding keys) has fewer. Sizes at one depth take at most two values,
// m and m + 1, so this walks the depths with their counts: O(log n).
inline size_t medianTreeNodes(size_t n, size_t leaf_size) {
  size_t total = 0;
  size_t lo = n, nlo = 1, nhi = 0;  // nlo nodes of lo items, nhi of lo + 1
  while (nlo + nhi > 0) {
    total += nlo + nhi;
    size_t next_lo = 0, c_lo = 0, c_hi = 0;
    bool have = false;
    auto add = [&](size_t size, size_t count) {
      if (count == 0 || size <= leaf_size) return;
      for (size_t part : {size / 2, size - size / 2}) {
        if (!have) { next_lo = part; have = true; }
        if (part < next_lo) { c_hi += c_lo; c_lo = 0; next_lo = part; }
        if (part == next_lo) c_lo += count;
        else c_hi += count;  // part == next_lo + 1
      }
    };
    add(lo, nlo);
    add(lo + 1, nhi);
    lo = next_lo, nlo = c_lo, nhi = c_hi;
  }
  return total;
}

}  // namespace cadseg::dense
