// Paper §4.3: merging the planar patches of one Gauss-sphere circle.
//
// For each accepted plane (in the order found) the candidate set X_m is its
// Gauss points minus the patches that an earlier circle already made part
// of a curved surface (points recognised earlier but left as planes are
// tested again, as the paper says). Adjacent candidates are merged
// (union-find, i.e. iteratively to a fixed point) when the angle between
// their normals is below α_angle and their area ratio (larger / smaller)
// below α_area. Patches left alone are then treated by the paper's rules:
//   1. smaller than an adjacent merged patch P_a at an angle below α_angle:
//      joins P_a;
//   2. smaller than two adjacent merged patches, both at angles below
//      α_angle: the three are merged (cadseg: with all such groups);
//   3. otherwise (larger than its neighbours): a potential true plane.
// "Angle between patches" is the angle between the adjacent planar patches'
// normals; "smaller than a merged patch" compares with the merged patch's
// total area. The rules read the groups as they stand after the pairwise
// merging (one pass, in patch order), so the result does not depend on the
// order of application. Groups of two or more patches are curved surfaces;
// every patch in none is a true plane. An optional check (cadseg's fit
// verification, sparse.cpp) can reject or trim a group before its patches
// are taken.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "mesh/union_find.h"
#include "sparse/internal.h"

namespace cadseg::sparse_detail {

std::vector<CurvedGroup> mergeCircle(const Patches& P, const GaussPlane& plane, uint32_t pi,
                                     std::vector<uint8_t>& curved, const SparseParams& prm, const GroupCheck& accept) {
  const double cos_angle = std::cos(prm.alpha_angle_deg * M_PI / 180.0);
  std::vector<CurvedGroup> groups;
  {
    std::vector<uint32_t> cand;
    std::unordered_map<uint32_t, uint32_t> local;  // patch -> index in cand
    for (uint32_t q : plane.points)
      if (!curved[q]) cand.push_back(q);
    for (uint32_t i = 0; i < cand.size(); ++i) local.emplace(cand[i], i);
    auto at = [&](uint32_t q) -> int32_t {
      auto it = local.find(q);
      return it == local.end() ? -1 : int32_t(it->second);
    };
    UnionFind dsu(cand.size());
    auto angleOk = [&](uint32_t a, uint32_t b) { return dot(P.normal[a], P.normal[b]) > cos_angle; };
    for (uint32_t i = 0; i < cand.size(); ++i) {
      const uint32_t a = cand[i];
      for (uint32_t b : P.nbrs[a]) {
        if (b <= a || at(b) < 0) continue;
        const double ra = P.area[a], rb = P.area[b];
        const double ratio = std::max(ra, rb) / std::max(std::min(ra, rb), 1e-300);
        if (angleOk(a, b) && ratio < prm.alpha_area) dsu.unite(i, uint32_t(at(b)));
      }
    }
    // Group sizes and areas after the pairwise merging.
    std::vector<uint32_t> size(cand.size(), 0);
    std::vector<double> garea(cand.size(), 0.0);
    for (uint32_t i = 0; i < cand.size(); ++i) {
      const uint32_t r = dsu.find(i);
      size[r] += 1;
      garea[r] += P.area[cand[i]];
    }
    if (prm.paper_leftover_rules) {
      std::vector<std::pair<uint32_t, uint32_t>> joins;
      for (uint32_t i = 0; i < cand.size(); ++i) {
        if (size[dsu.find(i)] != 1) continue;
        const uint32_t a = cand[i];
        for (uint32_t b : P.nbrs[a]) {
          if (at(b) < 0) continue;
          const uint32_t rb = dsu.find(uint32_t(at(b)));
          if (size[rb] < 2) continue;
          if (P.area[a] < garea[rb] && angleOk(a, b)) joins.push_back({i, rb});
        }
      }
      for (auto [i, r] : joins) dsu.unite(i, r);
    }
    // Emit groups of two or more patches, ordered by their first patch.
    std::vector<int32_t> gid(cand.size(), -1);
    std::vector<CurvedGroup> found;
    std::vector<uint32_t> cnt(cand.size(), 0);
    for (uint32_t i = 0; i < cand.size(); ++i) cnt[dsu.find(i)] += 1;
    for (uint32_t i = 0; i < cand.size(); ++i) {
      const uint32_t r = dsu.find(i);
      if (cnt[r] < 2) continue;
      if (gid[r] < 0) {
        gid[r] = int32_t(found.size());
        found.push_back({{}, pi, SurfaceType::Cylinder, {}});
      }
      found[gid[r]].patches.push_back(cand[i]);
    }
    for (auto& g : found) {
      // An earlier group of this circle may have grown into these patches.
      std::erase_if(g.patches, [&](uint32_t q) { return curved[q] != 0; });
      if (g.patches.size() < 2) continue;
      if (accept) {
        if (!accept(g) || g.patches.size() < 2) continue;
      } else {
        g.type = std::fabs(plane.rho) < prm.great_circle_rho ? SurfaceType::Cylinder : SurfaceType::Cone;
      }
      for (uint32_t q : g.patches) curved[q] = 1;
      groups.push_back(std::move(g));
    }
  }
  return groups;
}

}  // namespace cadseg::sparse_detail
