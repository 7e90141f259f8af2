// Paper §5.2 support: k-d trees for the mean shift.
//
// PointIndex<D>: the one wrapper of nanoflann 1.4.3 (old API, squared
// radii) in cadseg; radius queries take a plain radius and return indices
// in ascending order (deterministic, independent of the tree's layout).
//
// WindowSumTree: a k-d tree over (P, c) points that stores, per node, the
// count and the sum of its points, so the sum over the flat kernel's window
// {|P − y_P| <= h_g, |c − y_c| <= h_c} takes whole subtrees that lie inside
// the window at once. The result is the paper's kernel exactly (every point
// inside both windows counts once), at a cost that grows with the window's
// boundary, not its content — nanoflann cannot aggregate, hence this tree.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "cadseg/vec.h"

namespace cadseg::dense {

template <int D>
class PointIndex {
 public:
  explicit PointIndex(std::vector<std::array<double, D>> pts);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;
  // Indices of the points with Euclidean distance <= radius from q, ascending.
  void radius(const std::array<double, D>& q, double radius, std::vector<uint32_t>& out) const;
  size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template class PointIndex<3>;
extern template class PointIndex<4>;

class WindowSumTree {
 public:
  // P: positions, c: values (same length). A node splits its longest axis,
  // c measured as c · c_scale lengths: pass h_g / h_c, the window's shape
  // (positive; anything else counts as 1), so that nodes come out
  // window-shaped and a window's boundary cuts few of them (the 1M Hotend
  // mesh's mean shift 8.5 -> 2.3 s against the spread ratio it replaced).
  WindowSumTree(const std::vector<Vec3>& P, const std::vector<double>& c, double c_scale, int leaf_size = 8);
  struct Sum {
    double count = 0;
    Vec3 p{};
    double c = 0;
  };
  // Sum over points with |P − yp| <= hg and |c − yc| <= hc.
  Sum window(const Vec3& yp, double yc, double hg, double hc) const;

 private:
  struct Node {
    double lo[4], hi[4];
    double sp[3], sc;
    uint32_t count;
    uint32_t first;  // leaf: first point in order_; inner: right child (left = self + 1)
    bool leaf;
  };
  uint32_t build(uint32_t begin, uint32_t end, int leaf_size, double cscale);
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;
  std::vector<std::array<double, 4>> pts_;  // in order_ order after build
};

}  // namespace cadseg::dense
