// Private (src/dense): paper §5.1's H sampled where it is far finer than
// the field (CurvatureParams::sample_min_ball_faces, cadseg/dense.h): the
// plan of which faces get H exactly, and the interpolation of the others.
#pragma once
#include <algorithm>
#include <cmath>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "cadseg/dense.h"

namespace cadseg::dense {

// Sampling of a smooth H (CurvatureParams::sample_min_ball_faces): the
// faces of a group whose spheres hold many triangles are binned in cells of
// sample_spacing · r; a cell's representative is its face nearest the
// cell's centre (ties: the lower id), chosen among all of the group's faces
// (not only those asked for), so that a face's H depends on the mesh and
// the groups alone, as without sampling.
struct CellKey {
  int32_t g;
  int64_t x, y, z;
  auto operator<=>(const CellKey&) const = default;
};

struct SamplePlan {
  std::vector<double> cell;                        // per group: cell size (0: not sampled)
  std::vector<std::pair<CellKey, uint32_t>> reps;  // (cell, face), sorted by cell
  std::vector<double> H;                           // per entry of reps: exact H (NaN: not needed)
  bool sampled(const FaceMetrics& fm, const std::vector<int32_t>& group, uint32_t f) const {
    const int32_t g = group[f];
    return g >= 0 && size_t(g) < cell.size() && cell[g] > 0 && !(fm.normal[f] == Vec3{});
  }
  CellKey key(const Vec3& p, int32_t g) const {
    const double c = cell[g];
    return {g, int64_t(std::floor(p.x / c)), int64_t(std::floor(p.y / c)), int64_t(std::floor(p.z / c))};
  }
  // Index into reps of cell k's representative, or SIZE_MAX.
  size_t find(const CellKey& k) const {
    const auto it = std::lower_bound(reps.begin(), reps.end(), k,
                                     [](const auto& e, const CellKey& key) { return e.first < key; });
    return it != reps.end() && it->first == k ? size_t(it - reps.begin()) : SIZE_MAX;
  }
};

// radius: per group, its sphere radius r (scaled units); members: per
// group, its face count; group: per face of the mesh (-1: none). The plan's
// H is NaN throughout: the caller fills the representatives it needs.
SamplePlan samplePlan(const FaceMetrics& fm, const std::vector<int32_t>& group, const std::vector<double>& radius,
                      const std::vector<size_t>& members, const CurvatureParams& params);

// H of sampled face f (sphere radius r) from the representatives within two
// cells whose normals lie within 60° of its own; NaN where they are fewer
// than three or differ by more than sample_tolerance / r (then the caller
// computes it exactly). The representatives' H must be filled.
double interpolatedH(const FaceMetrics& fm, const std::vector<int32_t>& group, const SamplePlan& plan, uint32_t f,
                     double r, const CurvatureParams& params);

}  // namespace cadseg::dense
