// Beyond the paper (§4, recover_curved): curved surfaces the randomized
// Hough transform missed (noisy normals on an irregular tessellation
// scatter the triple planes beyond 1°): chains of patches left as planes,
// adjacent under the §4.3 angle and area rules, with their Gauss plane
// fitted by least squares, checked like a §4.3 group.
#include <algorithm>
#include <cmath>

#include "mesh/union_find.h"
#include "sparse/run.h"

namespace cadseg::sparse_detail {

// A group from patches with their least-squares Gauss plane; registered
// when the check keeps it.
bool SparseRun::tryGroup(const std::vector<uint32_t>& members, uint32_t num_planes) {
  std::vector<Vec3> nrm;
  for (uint32_t q : members) nrm.push_back(P_.normal[q]);
  GaussPlane fake;
  if (!fitGaussPlane(nrm, fake.n, fake.rho, prm_.gauss_plane_min_spread)) return false;
  fake.points = members;
  current_ = &fake;
  CurvedGroup g{members, num_planes, SurfaceType::Cylinder, {}};
  const bool kept = checkGroup(g) && g.patches.size() >= prm_.recover_min_patches;
  current_ = nullptr;
  if (!kept) return false;
  for (uint32_t q : g.patches) curved_[q] = 1;
  ++res_.recovered;
  groups_.push_back(std::move(g));
  return true;
}

// Several surfaces in one chain: grow from seeds of a few patches, largest
// patches first. After a failed seed set, its dense-seeded patches (the
// bulk of a blend's chain) seed no more; failed attempts per chain are
// capped at max(recover_max_failed, chain size / recover_failed_share).
// Both bound the fits.
void SparseRun::recoverChain(std::vector<uint32_t>& chain, uint32_t num_planes) {
  std::vector<uint32_t>&rem = rem_, &seen = seen_;
  uint32_t &rem_stamp = rem_stamp_, &seed_stamp = seed_stamp_;
  std::vector<uint32_t> order = chain;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return P_.area[a] > P_.area[b]; });
  ++rem_stamp;
  for (uint32_t q : chain) rem[q] = rem_stamp;
  size_t failed = 0;
  const size_t max_failed = std::max<size_t>(prm_.recover_max_failed, chain.size() / prm_.recover_failed_share);
  for (uint32_t seed : order) {
    if (curved_[seed] || rem[seed] != rem_stamp) continue;
    std::vector<uint32_t> set{seed};
    ++seed_stamp;
    seen[seed] = seed_stamp;
    for (size_t i = 0; i < set.size() && set.size() < prm_.recover_seed_patches; ++i)
      for (uint32_t b : P_.nbrs[set[i]]) {
        if (rem[b] != rem_stamp || curved_[b] || seen[b] == seed_stamp) continue;
        seen[b] = seed_stamp;
        set.push_back(b);
        if (set.size() >= prm_.recover_seed_patches) break;
      }
    if (set.size() < prm_.recover_min_patches) continue;
    std::sort(set.begin(), set.end());
    if (!tryGroup(set, num_planes)) {
      for (uint32_t q : set)
        if (q >= P_.num_sparse || q == seed) rem[q] = 0;
      if (++failed > max_failed) break;
    }
  }
}

void SparseRun::recoverCurved(uint32_t num_planes) {
  const double cos_angle = std::cos(prm_.alpha_angle_deg * M_PI / 180.0);
  UnionFind dsu(P_.size());
  for (uint32_t a = 0; a < P_.size(); ++a) {
    if (curved_[a]) continue;
    for (uint32_t b : P_.nbrs[a]) {
      if (b <= a || curved_[b]) continue;
      const double ratio = std::max(P_.area[a], P_.area[b]) / std::max(std::min(P_.area[a], P_.area[b]), 1e-300);
      if (dot(P_.normal[a], P_.normal[b]) > cos_angle && dot(P_.normal[a], P_.normal[b]) < prm_.alpha_p &&
          ratio < prm_.alpha_area)
        dsu.unite(a, b);
    }
  }
  check_axis_ = false;
  rem_.assign(P_.size(), 0);
  seen_.assign(P_.size(), 0);
  std::vector<std::vector<uint32_t>> comp(P_.size());
  for (uint32_t q = 0; q < P_.size(); ++q)
    if (!curved_[q]) comp[dsu.find(q)].push_back(q);
  for (uint32_t r = 0; r < P_.size(); ++r) {
    if (comp[r].size() < prm_.recover_min_patches) continue;
    std::erase_if(comp[r], [&](uint32_t q) { return curved_[q] != 0; });
    if (comp[r].size() < prm_.recover_min_patches) continue;
    if (tryGroup(comp[r], num_planes)) continue;
    recoverChain(comp[r], num_planes);
  }
}

}  // namespace cadseg::sparse_detail
