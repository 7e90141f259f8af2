// Paper §5.1 (beyond it): H sampled on a grid of faces where the sphere
// holds many triangles, and interpolated where the samples agree; see
// cadseg/dense.h (CurvatureParams::sample_min_ball_faces) for the contract.
#include "dense/curvature_sample.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cadseg::dense {

SamplePlan samplePlan(const FaceMetrics& fm, const std::vector<int32_t>& group, const std::vector<double>& radius,
                      const std::vector<size_t>& members, const CurvatureParams& params) {
  SamplePlan plan;
  if (params.sample_min_ball_faces == 0) return plan;
  const size_t ng = radius.size();
  std::vector<double> area(ng, 0.0);
  for (size_t f = 0; f < group.size(); ++f)
    if (group[f] >= 0) area[group[f]] += fm.area[f];
  plan.cell.assign(ng, 0.0);
  bool any = false;
  for (size_t g = 0; g < ng; ++g) {
    if (members[g] < params.sample_min_group_faces || !(area[g] > 0)) continue;
    const double r = radius[g], mean_area = area[g] / double(members[g]);
    if (std::numbers::pi * r * r / mean_area > double(params.sample_min_ball_faces) && std::isfinite(r))
      plan.cell[g] = params.sample_spacing * r, any = true;
  }
  if (!any) return plan;
  std::vector<std::pair<CellKey, uint32_t>> cells;
  for (uint32_t f = 0; f < group.size(); ++f)
    if (plan.sampled(fm, group, f)) cells.emplace_back(plan.key(fm.centroid(f), group[f]), f);
  std::sort(cells.begin(), cells.end());
  for (size_t a = 0; a < cells.size();) {
    const CellKey& k = cells[a].first;
    const double c = plan.cell[k.g];
    const Vec3 centre{(double(k.x) + 0.5) * c, (double(k.y) + 0.5) * c, (double(k.z) + 0.5) * c};
    uint32_t best = cells[a].second;
    double best_d = norm2(fm.centroid(best) - centre);
    size_t b = a + 1;
    for (; b < cells.size() && cells[b].first == k; ++b) {
      const double d = norm2(fm.centroid(cells[b].second) - centre);
      if (d < best_d) best_d = d, best = cells[b].second;  // ascending ids within a cell: ties keep the lower
    }
    plan.reps.emplace_back(k, best);
    a = b;
  }
  plan.H.assign(plan.reps.size(), NAN);
  return plan;
}

double interpolatedH(const FaceMetrics& fm, const std::vector<int32_t>& group, const SamplePlan& plan, uint32_t f,
                     double r, const CurvatureParams& params) {
  const int32_t g = group[f];
  const double c = plan.cell[g], reach2 = 4 * c * c;
  const Vec3 P = fm.centroid(f);
  const Vec3& n = fm.normal[f];
  const CellKey at = plan.key(P, g);
  double sw = 0, sh = 0, lo = INFINITY, hi = -INFINITY;
  int count = 0;
  for (int64_t dx = -2; dx <= 2; ++dx)
    for (int64_t dy = -2; dy <= 2; ++dy)
      for (int64_t dz = -2; dz <= 2; ++dz) {
        const size_t e = plan.find({g, at.x + dx, at.y + dy, at.z + dz});
        if (e == SIZE_MAX) continue;
        const uint32_t j = plan.reps[e].second;
        const double d2 = norm2(fm.centroid(j) - P);
        if (d2 >= reach2 || dot(fm.normal[j], n) < 0.5) continue;
        const double h = plan.H[e], w = (1 - d2 / reach2) * (1 - d2 / reach2);
        sw += w, sh += w * h, ++count;
        lo = std::min(lo, h), hi = std::max(hi, h);
      }
  if (count < 3 || !(sw > 0) || (hi - lo) * r > params.sample_tolerance) return NAN;
  return sh / sw;
}

}  // namespace cadseg::dense
