// Paper §5.1 support: triangle AABB tree for local curvature queries.
#include "dense/bvh.h"

#include "dense/median_tree.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cadseg::dense {

namespace {
// Rounds outwards so a float box always contains the double geometry.
float down(double v) { return std::nextafter(static_cast<float>(v), -INFINITY); }
float up(double v) { return std::nextafter(static_cast<float>(v), INFINITY); }
}  // namespace

namespace {
std::vector<uint32_t> allFaces(const Mesh& mesh) {
  std::vector<uint32_t> f(mesh.numFaces());
  for (size_t i = 0; i < f.size(); ++i) f[i] = static_cast<uint32_t>(i);
  return f;
}
}  // namespace

TriangleBvh::TriangleBvh(const Mesh& mesh, int leaf_size) : TriangleBvh(mesh, allFaces(mesh), leaf_size) {}

TriangleBvh::TriangleBvh(const Mesh& mesh, std::vector<uint32_t> faces, int leaf_size) : face_(std::move(faces)) {
  const size_t n = face_.size();
  box_.resize(6 * n);
  std::vector<float> cen(3 * n);
  for (size_t s = 0; s < n; ++s) {
    const uint32_t f = face_[s];
    const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
    for (int k = 0; k < 3; ++k) {
      const double lo = std::min({a[k], b[k], c[k]}), hi = std::max({a[k], b[k], c[k]});
      box_[6 * s + k] = down(lo);
      box_[6 * s + 3 + k] = up(hi);
      cen[3 * s + k] = static_cast<float>(0.5 * (lo + hi));
    }
  }
  std::vector<uint32_t> tri(n);
  for (size_t i = 0; i < n; ++i) tri[i] = static_cast<uint32_t>(i);
  if (n == 0) return;
  // Exactly the nodes median splits make (fewer where a node's centroids
  // coincide): no growth, whose copy was the curvature stage's peak.
  nodes_.reserve(medianTreeNodes(n, std::max(1, leaf_size)));
  range_.reserve(2 * nodes_.capacity());
  build(0, static_cast<uint32_t>(n), std::max(1, leaf_size), cen, tri);
  // Boxes and face ids into tree order, in place (cycles of the
  // permutation; one bit per slot): a leaf's triangles are then contiguous,
  // not scattered over the slots (the queries' cache misses).
  std::vector<bool> done(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (done[i]) continue;
    float box[6];
    std::copy_n(&box_[6 * i], 6, box);
    const uint32_t face = face_[i];
    size_t j = i;
    for (;;) {
      done[j] = true;
      const size_t k = tri[j];
      if (k == i) break;
      std::copy_n(&box_[6 * k], 6, &box_[6 * j]);
      face_[j] = face_[k];
      j = k;
    }
    std::copy_n(box, 6, &box_[6 * j]);
    face_[j] = face;
  }
}

uint32_t TriangleBvh::build(uint32_t begin, uint32_t end, int leaf_size, const std::vector<float>& cen,
                            std::vector<uint32_t>& tri) {
  const uint32_t id = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  range_.push_back(begin);
  range_.push_back(end);
  Node nd;
  float clo[3] = {INFINITY, INFINITY, INFINITY}, chi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int k = 0; k < 3; ++k) { nd.lo[k] = INFINITY; nd.hi[k] = -INFINITY; }
  for (uint32_t i = begin; i < end; ++i) {
    const uint32_t f = tri[i];
    for (int k = 0; k < 3; ++k) {
      nd.lo[k] = std::min(nd.lo[k], box_[6 * f + k]);
      nd.hi[k] = std::max(nd.hi[k], box_[6 * f + 3 + k]);
      clo[k] = std::min(clo[k], cen[3 * f + k]);
      chi[k] = std::max(chi[k], cen[3 * f + k]);
    }
  }
  const uint32_t cnt = end - begin;
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
  if (cnt <= static_cast<uint32_t>(leaf_size) || !(chi[axis] > clo[axis])) {
    nd.first = begin;
    nd.count = cnt;
    nodes_[id] = nd;
    return id;
  }
  const uint32_t mid = begin + cnt / 2;
  std::nth_element(tri.begin() + begin, tri.begin() + mid, tri.begin() + end, [&](uint32_t x, uint32_t y) {
    const float cx = cen[3 * x + axis], cy = cen[3 * y + axis];
    return cx < cy || (cx == cy && x < y);
  });
  build(begin, mid, leaf_size, cen, tri);  // lands at id + 1
  nd.first = build(mid, end, leaf_size, cen, tri);
  nd.count = 0;
  nodes_[id] = nd;
  return id;
}

void TriangleBvh::query(const Vec3& lo, const Vec3& hi, std::vector<uint32_t>& out) const {
  if (nodes_.empty()) return;
  const float ql[3] = {down(lo.x), down(lo.y), down(lo.z)};
  const float qh[3] = {up(hi.x), up(hi.y), up(hi.z)};
  uint32_t stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& nd = nodes_[stack[--sp]];
    if (nd.lo[0] > qh[0] || nd.hi[0] < ql[0] || nd.lo[1] > qh[1] || nd.hi[1] < ql[1] || nd.lo[2] > qh[2] ||
        nd.hi[2] < ql[2])
      continue;
    if (nd.count > 0) {
      for (uint32_t i = nd.first; i < nd.first + nd.count; ++i) {
        const float* b = &box_[6 * i];
        if (b[0] > qh[0] || b[3] < ql[0] || b[1] > qh[1] || b[4] < ql[1] || b[2] > qh[2] || b[5] < ql[2]) continue;
        out.push_back(face_[i]);
      }
      continue;
    }
    const uint32_t self = static_cast<uint32_t>(&nd - nodes_.data());
    // Depth is about log2(F / leaf) < 64 for any mesh we accept; two slots per level.
    stack[sp++] = nd.first;
    stack[sp++] = self + 1;
  }
}

namespace {
inline bool boxMeetsBall(const float* lo, const float* hi, const double* c, double r2) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max({static_cast<double>(lo[k]) - c[k], c[k] - static_cast<double>(hi[k]), 0.0});
    d2 += e * e;
  }
  return d2 <= r2;
}
// The whole box within the ball: its farthest corner is.
inline bool boxInBall(const float* lo, const float* hi, const double* c, double r2) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max(c[k] - static_cast<double>(lo[k]), static_cast<double>(hi[k]) - c[k]);
    d2 += e * e;
  }
  return d2 <= r2;
}
}  // namespace

bool TriangleBvh::queryBall(const Vec3& centre, double radius, std::vector<uint32_t>& out, size_t limit) const {
  if (nodes_.empty()) return true;
  const size_t stop = out.size() + std::min(limit, SIZE_MAX - out.size());
  const double c[3] = {centre.x, centre.y, centre.z};
  // Widened a little: float boxes are rounded outwards already.
  const double r2 = radius * radius * (1 + 1e-9);
  uint32_t stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const uint32_t id = stack[--sp];
    const Node& nd = nodes_[id];
    if (!boxMeetsBall(nd.lo, nd.hi, c, r2)) continue;
    if (boxInBall(nd.lo, nd.hi, c, r2)) {
      // Every triangle below meets the ball (its box lies in this one), and
      // the subtree's triangles are contiguous in tree order: the same list
      // as visiting them, without a test each.
      out.insert(out.end(), face_.begin() + range_[2 * id], face_.begin() + range_[2 * id + 1]);
      if (out.size() > stop) return false;
      continue;
    }
    if (nd.count > 0) {
      for (uint32_t i = nd.first; i < nd.first + nd.count; ++i)
        if (boxMeetsBall(&box_[6 * i], &box_[6 * i + 3], c, r2)) out.push_back(face_[i]);
      if (out.size() > stop) return false;
      continue;
    }
    stack[sp++] = nd.first;
    stack[sp++] = id + 1;
  }
  return true;
}

}  // namespace cadseg::dense
