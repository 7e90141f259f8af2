// Internal: the state of one §4 run (src/sparse/sparse.cpp drives it;
// recover.cpp and regions.cpp hold its later steps). Not public API.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "cadseg/face_metrics.h"
#include "cadseg/fit.h"
#include "sparse/internal.h"

namespace cadseg::sparse_detail {

// A curved group's type and fit (Freeform: none).
struct Typed {
  SurfaceType type = SurfaceType::Freeform;
  FitResult fit;
};

class SparseRun {
 public:
  SparseRun(const Mesh& mesh, const Adjacency& adj, const FaceMetrics& fm, const std::vector<uint8_t>& dense,
            const SparseParams& prm);
  SparseResult run();

 private:
  // Per-vertex stamps of regionPoints: the run's own, or one per thread in
  // the parallel region fits.
  struct VertexMarks {
    std::vector<uint32_t> mark;
    uint32_t stamp = 0;
  };
  // Unique vertices of faces (ascending face order of first use) and, for
  // each, the normal of the first face using it.
  void regionPoints(std::span<const uint32_t> faces, std::vector<Vec3>& pts, std::vector<Vec3>& nrm,
                    VertexMarks& vm) const;
  void regionPoints(std::span<const uint32_t> faces, std::vector<Vec3>& pts, std::vector<Vec3>& nrm) {
    regionPoints(faces, pts, nrm, marks_);
  }
  std::vector<uint32_t> facesOf(const std::vector<uint32_t>& patches) const;
  Typed typeCurved(const std::vector<uint32_t>& faces, const GaussPlane& g);
  // typeCurved's RMS tolerance for points pts: max(fit_abs_tol,
  // type_tol_scale * fit_rel_tol * their box diagonal).
  double typeTolerance(const std::vector<Vec3>& pts) const;
  // Widens [lo, hi] to the projections of patch q's vertices on prim's axis.
  void spanAlong(uint32_t q, const Primitive& prim, double& lo, double& hi) const;
  double relativeDeviation(std::span<const uint32_t> faces, const Primitive& prim) const;
  bool growGroup(std::vector<uint32_t>& members, const Primitive& prim);
  bool checkGroup(CurvedGroup& g);
  std::optional<std::vector<uint32_t>> onPlane(const GaussPlane& gp, uint32_t index);
  // recover.cpp
  void recoverCurved(uint32_t num_planes);
  bool testGroup(const std::vector<uint32_t>& members, uint32_t num_planes, CurvedGroup& out);
  void registerGroup(CurvedGroup&& g);
  bool tryGroup(const std::vector<uint32_t>& members, uint32_t num_planes);
  double localRadius(const CurvedGroup& g) const;
  bool tryBlend(const std::vector<uint32_t>& members, uint32_t num_planes, CurvedGroup& out);
  double axialSpanInRadii(const CurvedGroup& g) const;
  void recoverChain(std::vector<uint32_t>& chain, uint32_t num_planes);
  // regions.cpp
  struct Cand {
    SurfaceType type;
    std::vector<uint32_t> faces;
  };
  std::vector<uint8_t> planePatches() const;
  void addPlaneRegions(const std::vector<uint8_t>& is_plane_patch, std::vector<Cand>& cands);
  // The region's fit; independent of every other region (buildRegions runs
  // them in parallel, each thread with its own marks).
  std::optional<FitResult> fitRegion(SurfaceType type, const std::vector<uint32_t>& faces, const Vec3& hint,
                                     VertexMarks& vm) const;
  void growRegions(const std::vector<Primitive>& prims, std::vector<Cand>& cands);
  void buildRegions();

  const Mesh& mesh_;
  const Adjacency& adj_;
  const FaceMetrics& fm_;
  const std::vector<uint8_t>& dense_;
  SparseParams prm_;  // the caller's, α_angle raised to the mesh's facet step
  const Patches P_;
  VertexMarks marks_;  // scratch, per vertex
  const GaussPlane* current_ = nullptr;  // the circle whose groups are checked
  bool check_axis_ = true;  // off for recovered chains (their Gauss plane is only a hint)
  std::vector<uint8_t> curved_;    // per patch: in a curved group
  std::vector<uint32_t> in_group_;  // per patch: stamp of growGroup
  uint32_t group_stamp_ = 0;
  std::vector<CurvedGroup> groups_;
  std::vector<uint32_t> rem_, seen_;  // recoverChain's stamps, per patch
  uint32_t rem_stamp_ = 0, seed_stamp_ = 0;
  // recoverChain's parts of a chain that failed taken whole: per patch, its
  // failure (index + 1, 0 none); each with the number of groups found
  // then (+ 1), the part's box extent, its patch count and how many of them
  // failed seeds have taken out since.
  struct WholeFailure {
    uint32_t epoch;
    Vec3 extent;
    uint32_t size, removed;
  };
  std::vector<uint32_t> whole_failed_;
  std::vector<WholeFailure> whole_failures_;
  SparseResult res_;
};

}  // namespace cadseg::sparse_detail
