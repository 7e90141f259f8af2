// Paper §5: segmentation of the dense region. Per connected dense group:
// mean curvature (§5.1), mean shift on (P, H) (§5.2), then each mode's
// faces split by mesh connectivity.
#include <chrono>

#include "cadseg/dense.h"
#include "cadseg/error.h"

namespace cadseg {

DenseResult segmentDense(const Mesh& scaled, const Adjacency& adj, const std::vector<uint8_t>& dense,
                         const CurvatureParams& cparams, const MeanShiftParams& mparams) {
  const size_t F = scaled.numFaces();
  if (dense.size() != F) throw Error("segmentDense: the dense mask must have one entry per face");
  DenseResult res;
  res.region_of_face.assign(F, -1);
  res.curvature.assign(F, 0.0);

  std::vector<int32_t> key(F), group;
  std::vector<uint32_t> faces;
  for (size_t f = 0; f < F; ++f) {
    key[f] = dense[f] ? 0 : -1;
    if (dense[f]) faces.push_back(static_cast<uint32_t>(f));
  }
  if (faces.empty()) return res;
  res.groups = labelComponents(scaled, adj, key, group);

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::vector<double> H = meanCurvature(scaled, adj, faces, group, cparams);
  for (size_t i = 0; i < faces.size(); ++i) res.curvature[faces[i]] = H[i];
  const auto t1 = Clock::now();

  // Faces of each group, ascending.
  std::vector<std::vector<uint32_t>> members(res.groups);
  for (uint32_t f : faces) members[group[f]].push_back(f);
  std::vector<int32_t> cluster_key(F, -1);
  int32_t offset = 0;
  for (const auto& mem : members) {
    Bounds b;
    std::vector<Vec3> P(mem.size());
    std::vector<double> c(mem.size());
    for (size_t i = 0; i < mem.size(); ++i) {
      const uint32_t f = mem[i];
      P[i] = faceCentroid(scaled, f);
      c[i] = res.curvature[f];
      for (int k = 0; k < 3; ++k) {
        const Vec3& v = scaled.corner(f, k);
        if (b.empty) { b.min = b.max = v; b.empty = false; }
        b.min = {std::min(b.min.x, v.x), std::min(b.min.y, v.y), std::min(b.min.z, v.z)};
        b.max = {std::max(b.max.x, v.x), std::max(b.max.y, v.y), std::max(b.max.z, v.z)};
      }
    }
    const double l_m = b.longestEdge();
    int32_t k = 1;
    if (l_m > 0 && mem.size() > 1) {
      const MeanShiftResult ms = meanShift(P, c, mparams.beta_g * l_m, mparams.beta_c / l_m, mparams);
      for (size_t i = 0; i < mem.size(); ++i) cluster_key[mem[i]] = offset + ms.cluster[i];
      k = static_cast<int32_t>(ms.num_clusters);
    } else {
      for (uint32_t f : mem) cluster_key[f] = offset;
    }
    offset += k;
  }
  res.num_regions = labelComponents(scaled, adj, cluster_key, res.region_of_face);
  const auto t2 = Clock::now();
  res.seconds_curvature = std::chrono::duration<double>(t1 - t0).count();
  res.seconds_meanshift = std::chrono::duration<double>(t2 - t1).count();
  return res;
}

}  // namespace cadseg
