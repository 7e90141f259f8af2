// Paper §5.2 support: nanoflann wrapper (the only file that includes
// nanoflann) and the window-sum k-d tree of the flat-kernel mean shift.
#include "dense/kdtree.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

#include "dense/median_tree.h"

namespace cadseg::dense {

template <int D>
struct PointIndex<D>::Impl {
  struct Cloud {
    std::vector<std::array<double, D>> pts;
    size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(size_t i, size_t d) const { return pts[i][d]; }
    template <class B>
    bool kdtree_get_bbox(B&) const { return false; }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, D, uint32_t>;
  Cloud cloud;
  std::unique_ptr<Tree> tree;
};

template <int D>
PointIndex<D>::PointIndex(std::vector<std::array<double, D>> pts) : impl_(std::make_unique<Impl>()) {
  impl_->cloud.pts = std::move(pts);
  impl_->tree = std::make_unique<typename Impl::Tree>(D, impl_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  impl_->tree->buildIndex();
}

template <int D>
PointIndex<D>::~PointIndex() = default;

template <int D>
size_t PointIndex<D>::size() const { return impl_->cloud.pts.size(); }

template <int D>
void PointIndex<D>::radius(const std::array<double, D>& q, double r, std::vector<uint32_t>& out) const {
  out.clear();
  if (impl_->cloud.pts.empty() || !(r >= 0)) return;
  std::vector<std::pair<uint32_t, double>> hits;
  nanoflann::SearchParams sp;
  sp.sorted = false;
  // nanoflann 1.4.3's L2 adaptors take and return squared distances.
  impl_->tree->radiusSearch(q.data(), r * r, hits, sp);
  out.reserve(hits.size());
  for (const auto& h : hits) out.push_back(h.first);
  std::sort(out.begin(), out.end());
}

template class PointIndex<3>;
template class PointIndex<4>;

// ---------------------------------------------------------------------------

WindowSumTree::WindowSumTree(const std::vector<Vec3>& P, const std::vector<double>& c, double c_scale,
                             int leaf_size) {
  const size_t n = P.size();
  pts_.resize(n);
  for (size_t i = 0; i < n; ++i) pts_[i] = {P[i].x, P[i].y, P[i].z, c[i]};
  // Split the c axis in units comparable to space (the window's shape).
  const double cscale = (c_scale > 0 && std::isfinite(c_scale)) ? c_scale : 1.0;
  order_.resize(n);
  for (size_t i = 0; i < n; ++i) order_[i] = static_cast<uint32_t>(i);
  if (n == 0) return;
  nodes_.reserve(medianTreeNodes(n, std::max(1, leaf_size)));
  build(0, static_cast<uint32_t>(n), std::max(1, leaf_size), cscale);
  // Store the points in tree order for cache-friendly leaves.
  std::vector<std::array<double, 4>> sorted(n);
  for (size_t i = 0; i < n; ++i) sorted[i] = pts_[order_[i]];
  pts_ = std::move(sorted);
}

uint32_t WindowSumTree::build(uint32_t begin, uint32_t end, int leaf_size, double cscale) {
  const uint32_t id = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  Node nd{};
  for (int k = 0; k < 4; ++k) { nd.lo[k] = INFINITY; nd.hi[k] = -INFINITY; }
  nd.sp[0] = nd.sp[1] = nd.sp[2] = nd.sc = 0;
  for (uint32_t i = begin; i < end; ++i) {
    const auto& p = pts_[order_[i]];
    for (int k = 0; k < 4; ++k) { nd.lo[k] = std::min(nd.lo[k], p[k]); nd.hi[k] = std::max(nd.hi[k], p[k]); }
  }
  nd.count = end - begin;
  int axis = 0;
  double best = -1;
  for (int k = 0; k < 4; ++k) {
    const double ext = (nd.hi[k] - nd.lo[k]) * (k == 3 ? cscale : 1.0);
    if (ext > best) { best = ext; axis = k; }
  }
  if (nd.count <= static_cast<uint32_t>(leaf_size) || !(best > 0)) {
    nd.leaf = true;
    nd.first = begin;
    for (uint32_t i = begin; i < end; ++i) {
      const auto& p = pts_[order_[i]];
      nd.sp[0] += p[0]; nd.sp[1] += p[1]; nd.sp[2] += p[2]; nd.sc += p[3];
    }
    nodes_[id] = nd;
    return id;
  }
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](uint32_t a, uint32_t b) {
    return pts_[a][axis] < pts_[b][axis] || (pts_[a][axis] == pts_[b][axis] && a < b);
  });
  const uint32_t left = build(begin, mid, leaf_size, cscale);
  const uint32_t right = build(mid, end, leaf_size, cscale);
  nd.leaf = false;
  nd.first = right;
  for (int k = 0; k < 3; ++k) nd.sp[k] = nodes_[left].sp[k] + nodes_[right].sp[k];
  nd.sc = nodes_[left].sc + nodes_[right].sc;
  nodes_[id] = nd;
  return id;
}

WindowSumTree::Sum WindowSumTree::window(const Vec3& yp, double yc, double hg, double hc) const {
  Sum s;
  if (nodes_.empty()) return s;
  const double hg2 = hg * hg, clo = yc - hc, chi = yc + hc;
  const double y[3] = {yp.x, yp.y, yp.z};
  uint32_t stack[128];
  int sp = 0;
  stack[sp++] = 0;
  double cnt = 0, px = 0, py = 0, pz = 0, pc = 0;
  while (sp > 0) {
    const uint32_t id = stack[--sp];
    const Node& nd = nodes_[id];
    if (nd.hi[3] < clo || nd.lo[3] > chi) continue;
    double dmin = 0, dmax = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = nd.lo[k] - y[k], b = y[k] - nd.hi[k];
      const double out = std::max({a, b, 0.0});
      dmin += out * out;
      const double far = std::max(std::abs(nd.lo[k] - y[k]), std::abs(nd.hi[k] - y[k]));
      dmax += far * far;
    }
    if (dmin > hg2) continue;
    if (dmax <= hg2 && nd.lo[3] >= clo && nd.hi[3] <= chi) {
      cnt += nd.count; px += nd.sp[0]; py += nd.sp[1]; pz += nd.sp[2]; pc += nd.sc;
      continue;
    }
    if (nd.leaf) {
      for (uint32_t i = nd.first; i < nd.first + nd.count; ++i) {
        const auto& p = pts_[i];
        if (p[3] < clo || p[3] > chi) continue;
        const double dx = p[0] - y[0], dy = p[1] - y[1], dz = p[2] - y[2];
        if (dx * dx + dy * dy + dz * dz > hg2) continue;
        cnt += 1; px += p[0]; py += p[1]; pz += p[2]; pc += p[3];
      }
      continue;
    }
    stack[sp++] = nd.first;
    stack[sp++] = id + 1;
  }
  s.count = cnt;
  s.p = {px, py, pz};
  s.c = pc;
  return s;
}

}  // namespace cadseg::dense
