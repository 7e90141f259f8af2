// Paper §3: sparse / dense split of the faces by clustering log m,
// m = s_a * t_l (area x longest/shortest edge ratio) on the scaled mesh.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"

namespace cadseg {

enum class SplitRule {
  Paper,   // §3 exactly: agglomerative clustering of the sorted list to two clusters
  Robust,  // cadseg default: flat-neighbourhood faces sparse, Otsu on the others' sorted log m, then
           // doubly curved faces above the line dense (src/cluster/robust_rule.cpp)
};

struct SplitParams {
  SplitRule rule = SplitRule::Robust;
  // Paper §3 pre-processing: faces with area below this (scaled mesh, where
  // the bounding box's longest edge is 1) stay out of the clustering and
  // then take the side of their neighbours.
  double tiny_area = 1e-5;
  // Side of the faces left out (tiny or degenerate). false (default): their
  // own log m against the dividing value (degenerate faces: their
  // neighbours' side). true: the side of their
  // neighbours, by shared edge length, in waves from the clustered faces.
  // Measured on the shared data (bench/split_quality.cpp), neighbours put
  // whole small blends on the sparse side: a blend made of tiny faces is
  // bordered by sparse plane and cylinder faces, so it floods from them.
  bool tiny_by_neighbours = false;
  // cadseg, with the robust rule only: a face whose neighbourhood is flat is
  // sparse, and Otsu draws the line among the other faces. Neighbourhood:
  // the faces within flat_rings edge rings reached across edges whose
  // dihedral angle is below flat_smooth_deg (at least one); flat: all their
  // normals within flat_deg degrees of the face's (0 = off: Otsu on all).
  // A plane meshed with small triangles (around small holes, a disc's fan)
  // has a small m but stays a plane; a blend's faces turn. Measured with
  // bench/split_quality: flat_deg 0.1 to 1 give the same shares.
  double flat_deg = 0.5;
  uint32_t flat_rings = 2;
  double flat_smooth_deg = 40.0;
  // cadseg, robust rule: a face the line put on the sparse side, not flat,
  // is dense when its neighbourhood on the sparse side is doubly curved:
  // the unit normals of the faces within doubly_curved_rings rings (reached
  // across edges below doubly_curved_smooth_deg, through sparse-side faces
  // only, so a cylinder strip ending at a dense fillet keeps its own circle)
  // have a covariance whose smallest eigenvalue is above
  // doubly_curved_ratio times the middle one, and their RMS distance from
  // the plane of their best Gauss circle is above doubly_curved_min_deg
  // (degrees; finely meshed cylinders' tessellation noise stays below). A
  // developable surface's normals (plane, cylinder, cone, extrusion) lie on
  // one circle; a sphere's, torus's or doubly curved freeform's do not. The
  // ratio grows with the square of the normals' spread, so the test needs
  // about 30 degrees of it around the face: it finds blends meshed with
  // large triangles, whose m is the planes' and strips', and leaves finely
  // meshed ones to m, which puts them dense already. It sees
  // neighbourhoods, not surfaces: the faces of a cylinder within the rings
  // of a coarse blend tangent to it go dense with the blend. 0 = off.
  // A plane facet is never tested: a face with at least
  // doubly_curved_plane_faces faces (itself included) connected to it across
  // edges, all with normals within doubly_curved_plane_deg of its own, lies
  // on a plane; a plane ringed by fillets of different axes would otherwise
  // look doubly curved (its neighbours' normals lie on several great
  // circles). A curved surface's quad is two coplanar triangles, so the
  // count starts above two; 0 = off. The angle sits above float32 rounding
  // of the positions (about 1e-3 degrees) and below any tessellated blend's
  // step. Measured with bench/split_quality (GT sparse area sparse / GT
  // blend area dense, means), without the test -> with it (plane facets
  // exempt): real 0.944/0.825 -> 0.912/0.903, synth 0.963/0.965 ->
  // 0.942/0.988, genuine 0.904/1.000 unchanged (without the exemption:
  // real 0.901, synth 0.921 sparse; 3 faces or 0.5 degrees cost blend area
  // on two real and one synth model). The shares trade along one curve with
  // the other settings (ratio 0.01 / 0.05, rings 2 / 4: see the issue 3
  // note). The pipeline does not send these faces to §5
  // (PipelineParams::doubly_curved_to_dense).
  double doubly_curved_ratio = 0.02;
  uint32_t doubly_curved_rings = 3;
  double doubly_curved_min_deg = 0.1;
  double doubly_curved_smooth_deg = 30.0;
  uint32_t doubly_curved_plane_faces = 4;
  double doubly_curved_plane_deg = 0.02;
  // Manual dividing line (paper Fig. 9): natural log of m in the scaled
  // mesh; faces with log m below it are dense. Replaces the rule's line
  // only: the robust rule's flat and doubly-curved tests still apply, so the
  // rule's own value given here gives the automatic split.
  std::optional<double> log_m_threshold;
  // Skip the split: every face is sparse (paper Fig. 10, Algorithm 1 alone).
  bool no_split = false;
};

struct SplitResult {
  std::vector<uint8_t> dense;      // per face: 1 dense, 0 sparse
  std::vector<double> log_m;       // per face natural log of m (finite; see degenerate)
  std::vector<uint32_t> order;     // clustered faces sorted by (log m, face id)
  double threshold_log_m = 0;      // dividing value: dense iff log m < threshold
  size_t threshold_index = 0;      // number of faces of `order` on the dense side
  std::vector<uint32_t> tiny;      // faces left out of the clustering (area < tiny_area)
  std::vector<uint32_t> degenerate;// faces with a zero-length edge or zero area
  size_t dense_count = 0;
  size_t flat_sparse = 0;          // faces the flat-neighbourhood test made sparse
  std::vector<uint32_t> doubly_curved;  // faces the doubly-curved test made dense, ascending
};

// mesh must be in the scaled frame (normalized()); fm its face table
// (faceMetrics(scaled), the pipeline builds it once). Deterministic.
SplitResult splitSparseDense(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& fm,
                             const SplitParams& params = {});
// The same, building the face table (the CLI's split verb, tests).
SplitResult splitSparseDense(const Mesh& scaled, const Adjacency& adj, const SplitParams& params = {});

// The metric alone: m per face and its log (degenerate faces get
// log m = kDegenerateLogM, far below every real face, and are flagged).
inline constexpr double kDegenerateLogM = -1000.0;
std::vector<double> logMetric(const Mesh& scaled, std::vector<uint32_t>* degenerate = nullptr);

// Index k (0..values.size()) dividing the ascending `values` per the paper's
// agglomerative rule: values[0..k) form the lower cluster. O(n log n).
size_t paperDividingIndex(const std::vector<double>& sorted_log_m);

}  // namespace cadseg
