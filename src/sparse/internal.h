// Internals shared by the §4 sparse-region files (not public API).
#pragma once
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"
#include "cadseg/sparse.h"

namespace cadseg::sparse_detail {

// Lists of ids in one array (compressed rows): list i is
// ids[start[i], start[i + 1]). A vector per patch took 79 MB on a 810k-face
// mesh (395k patches: headers, allocator overhead, spare capacity); these
// lists take 12 MB.
struct IdLists {
  std::vector<uint32_t> start{0};
  std::vector<uint32_t> ids;
  size_t size() const { return start.size() - 1; }
  std::span<const uint32_t> operator[](size_t i) const {
    return {ids.data() + start[i], ids.data() + start[i + 1]};
  }
  void push_back(std::span<const uint32_t> list) {
    ids.insert(ids.end(), list.begin(), list.end());
    start.push_back(uint32_t(ids.size()));
  }
  void push_back(std::initializer_list<uint32_t> list) {
    push_back(std::span<const uint32_t>(list.begin(), list.size()));
  }
};

// §4.1 planar patches.
struct Patches {
  std::vector<int32_t> patch_of_face;  // -1: dense face in no patch
  IdLists faces;                       // per patch, ascending face ids
  std::vector<Vec3> normal;            // unit, area-weighted mean of the faces' normals
  std::vector<double> area;
  IdLists nbrs;                        // adjacent patches, ascending, unique
  size_t size() const { return faces.size(); }
  // Patches [0, num_sparse) grew from sparse seeds (the paper's units, the
  // Gauss points); the rest from dense seeds (dense_patches).
  size_t num_sparse = 0;
};

Patches buildPatches(const Mesh& mesh, const Adjacency& adj, const std::vector<uint8_t>& dense,
                     const std::vector<Vec3>& fnormal, const std::vector<double>& farea, const SparseParams& p);

// facet_step.cpp: the mesh's facet step above α_angle (degrees; 0: none):
// the median turn of runs of equal turns between patches, none finer at a
// smaller radius (SparseParams::facet_step_factor). fm: the faces' table.
double estimateFacetStep(const Patches& P, const FaceMetrics& fm, const SparseParams& prm);

// §4.2 one accepted plane (n, rho) on the Gauss sphere and the Gauss points
// (patch ids) within on_plane_dist of it, recognised earlier ones included.
struct GaussPlane {
  Vec3 n;
  double rho = 0;
  uint32_t votes = 0;
  bool capped = false;                   // accepted at the sample cap, not by votes
  uint32_t samples = 0;                  // samples drawn for it
  std::vector<uint32_t> points;          // ascending patch ids
};

// Called on each accepted plane (its index in the result) before the next
// one is sought; returns the Gauss points to take out of the sampling, or
// nullopt for all of plane.points (the paper).
using PlaneSink = std::function<std::optional<std::vector<uint32_t>>(const GaussPlane& plane, uint32_t index)>;
// Least-squares plane n·p = rho through unit normals; false when they do
// not spread in two directions (the covariance's middle eigenvalue at most
// min_spread times their count: SparseParams::gauss_plane_min_spread).
bool fitGaussPlane(const std::vector<Vec3>& pts, Vec3& n, double& rho, double min_spread);

std::vector<GaussPlane> houghPlanes(const Patches& patches, const SparseParams& p, const PlaneSink& sink = {});

// §4.3 output: groups of patches that form one curved surface, in the
// order found; patches in no group are planes.
struct CurvedGroup {
  std::vector<uint32_t> patches;  // ascending
  uint32_t plane = 0;             // index of the Gauss plane it came from
  SurfaceType type = SurfaceType::Cylinder;
  Primitive fit;
};

// Distance of x to the axis of a cylinder's or cone's primitive.
inline double axisDistance(const Primitive& prim, const Vec3& x) {
  const Vec3 v = x - prim.point;
  return norm(v - prim.axis * dot(v, prim.axis));
}

// accept(group): types and fits a group, may drop patches from it (they
// stay candidates for later circles); false: the group is no curved surface
// and all its patches stay candidates. Without a callback every group is
// kept (the paper) and typed by |ρ| against great_circle_rho.
using GroupCheck = std::function<bool(CurvedGroup&)>;
// One circle: candidates are plane.points with curved[q] == 0; the patches
// of the groups returned get curved[q] = 1.
std::vector<CurvedGroup> mergeCircle(const Patches& patches, const GaussPlane& plane, uint32_t plane_index,
                                     std::vector<uint8_t>& curved, const SparseParams& p, const GroupCheck& accept);

// Portable deterministic random numbers: std::mt19937_64 words mapped to a
// range by multiply-shift (no std distributions, whose output varies).
inline uint64_t mulhi64(uint64_t a, uint64_t b) {
  return uint64_t((static_cast<unsigned __int128>(a) * b) >> 64);
}

}  // namespace cadseg::sparse_detail
