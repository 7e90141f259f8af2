// Paper §5: segmentation of the dense region. Per connected dense group:
// mean curvature (§5.1), mean shift on (P, H) (§5.2), then each mode's
// faces split by mesh connectivity; the merge and neck split are beyond
// the paper (src/dense/merge.cpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "cadseg/dense.h"
#include "cadseg/error.h"
#include "cadseg/progress.h"
#include "dense/merge.h"

namespace cadseg {

namespace {

// Connected components of the dense faces across edges whose dihedral
// deviation is below the crease angle (numbered by first face, like
// labelComponents). Returns the number of groups.
size_t creaseGroups(const Adjacency& adj, const std::vector<Vec3>& normal, const std::vector<uint8_t>& dense,
                    double crease_angle_deg, std::vector<int32_t>& group) {
  const double cos_max = std::cos(crease_angle_deg * std::numbers::pi / 180.0);
  auto smooth = [&](uint32_t f, uint32_t g) {
    // Zero-area faces (zero normal) connect to everything.
    const bool degenerate = normal[f] == Vec3{} || normal[g] == Vec3{};
    return degenerate || !(dot(normal[f], normal[g]) < cos_max);
  };
  return labelComponentsIf(dense.size(), adj, [&](uint32_t f) { return dense[f] != 0; }, smooth, group);
}

// Mean shift per group (§5.2) on (centroid, H): cluster_key per face
// (-1 outside the dense set), tol per group for the merge (merge_curvature · h_c).
void clusterGroups(const Mesh& scaled, const FaceMetrics& fm, const std::vector<uint32_t>& faces,
                   const std::vector<int32_t>& group, size_t groups, const std::vector<double>& curvature,
                   const MeanShiftParams& mparams, std::vector<int32_t>& cluster_key, std::vector<double>& tol) {
  // Faces of each group, ascending.
  std::vector<std::vector<uint32_t>> members(groups);
  for (uint32_t f : faces) members[group[f]].push_back(f);
  cluster_key.assign(scaled.numFaces(), -1);
  tol.assign(groups, 0.0);
  int32_t offset = 0;
  for (size_t gi = 0; gi < members.size(); ++gi) {
    if (mparams.monitor) mparams.monitor->at("meanshift", double(gi) / double(members.size()));
    const auto& mem = members[gi];
    std::vector<Vec3> P(mem.size());
    std::vector<double> c(mem.size());
    for (size_t i = 0; i < mem.size(); ++i) {
      P[i] = fm.centroid(mem[i]);
      c[i] = curvature[mem[i]];
    }
    const double l_m = bounds(scaled, mem).longestEdge();
    const double h_c = l_m > 0 ? mparams.beta_c / l_m : 0.0;
    tol[gi] = mparams.merge_curvature * h_c;
    int32_t k = 1;
    if (l_m > 0 && mem.size() > 1) {
      const MeanShiftResult ms = meanShift(P, c, mparams.beta_g * l_m, h_c, mparams);
      for (size_t i = 0; i < mem.size(); ++i) cluster_key[mem[i]] = offset + ms.cluster[i];
      k = static_cast<int32_t>(ms.num_clusters);
    } else {
      for (uint32_t f : mem) cluster_key[f] = offset;
    }
    offset += k;
  }
}

}  // namespace

DenseResult segmentDense(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& fm,
                         const std::vector<uint8_t>& dense, const CurvatureParams& cparams,
                         const MeanShiftParams& mparams) {
  const size_t F = scaled.numFaces();
  if (dense.size() != F) throw Error("segmentDense: the dense mask must have one entry per face");
  if (fm.size() != F) throw Error("segmentDense: the face metrics must be those of the mesh (faceMetrics(scaled))");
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
  if (mparams.crease_angle_deg >= 180.0)
    res.groups = labelComponents(scaled, adj, key, group);
  else
    res.groups = creaseGroups(adj, fm.normal, dense, mparams.crease_angle_deg, group);
  std::vector<int32_t>().swap(key);  // before §5.1's peak

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::vector<double> H = meanCurvature(scaled, adj, fm, faces, group, cparams);
  for (size_t i = 0; i < faces.size(); ++i) res.curvature[faces[i]] = H[i];
  const auto t1 = Clock::now();

  std::vector<int32_t> cluster_key;
  std::vector<double> tol;
  clusterGroups(scaled, fm, faces, group, res.groups, res.curvature, mparams, cluster_key, tol);
  res.num_regions = labelComponents(scaled, adj, cluster_key, res.region_of_face);
  if (mparams.merge_curvature > 0 && res.num_regions > 1)
    res.num_regions = dense::mergeSimilarRegions(scaled, adj, res.curvature, fm.area, group, tol,
                                                 res.region_of_face);
  if (mparams.neck_erosion > 0 && res.num_regions > 0)
    res.num_regions = dense::splitNecks(scaled, adj, mparams.neck_erosion, mparams.neck_min_core, res.region_of_face);
  const auto t2 = Clock::now();
  res.seconds_curvature = std::chrono::duration<double>(t1 - t0).count();
  res.seconds_meanshift = std::chrono::duration<double>(t2 - t1).count();
  return res;
}

DenseResult segmentDense(const Mesh& scaled, const Adjacency& adj, const std::vector<uint8_t>& dense,
                         const CurvatureParams& cparams, const MeanShiftParams& mparams) {
  return segmentDense(scaled, adj, faceMetrics(scaled), dense, cparams, mparams);
}

}  // namespace cadseg
