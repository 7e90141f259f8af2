// Beyond the paper (§4.3, α_angle): the mesh's own facet step. Exporters
// cut an arc into equal strips no wider than their angular deflection, so a
// coarse export turns by more than the paper's α_angle = 20° between the
// strips of one small fillet or hole, and §4.3 would keep them apart as
// planes. A turn that repeats along a run of patches is such a step.
#include <algorithm>
#include <cmath>

#include "cadseg/face_metrics.h"
#include "sparse/internal.h"

namespace cadseg::sparse_detail {

namespace {

double angleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

double estimateFacetStep(const Patches& P, const FaceMetrics& fm, const SparseParams& prm) {
  const double alpha = prm.alpha_angle_deg, hi = prm.alpha_angle_max_deg;
  // Runs below α_angle too: they tell the exporter's step at their radius.
  auto inRange = [&](double t) { return t > 1.0 && t <= hi; };
  auto equal = [](double x, double y) { return std::fabs(x - y) <= 0.02 * std::max(x, y); };
  // Per patch b, the triples (a, b, c) with equal turns on through b: for
  // each side x of one, the turn and the normal of the circle a, b, c lie on
  // (three Gauss points always lie on some circle; four of an arc's strips
  // on one).
  struct Side {
    uint32_t x;
    double turn;
    Vec3 k;
  };
  std::vector<std::vector<Side>> sides(P.size());
  for (uint32_t b = 0; b < P.size(); ++b) {
    const auto& nb = P.nbrs[b];
    for (size_t i = 0; i < nb.size(); ++i) {
      const double ta = angleDeg(P.normal[nb[i]], P.normal[b]);
      if (!inRange(ta)) continue;
      for (size_t j = i + 1; j < nb.size(); ++j) {
        const Vec3 &na = P.normal[nb[i]], &nbv = P.normal[b], &nc = P.normal[nb[j]];
        const double tc = angleDeg(nbv, nc);
        if (!equal(ta, tc) || angleDeg(na, nc) < 1.5 * std::max(ta, tc)) continue;  // on, not back
        const Vec3 k = normalized(cross(na - nbv, nbv - nc));
        sides[b].push_back({nb[i], ta, k});
        sides[b].push_back({nb[j], tc, k});
      }
    }
  }
  // A turn b|c counts when b and c each centre a triple across it, both on
  // one circle (within 2°): a run of four strips of one arc. The three faces
  // at a chamfered box corner turn equally too, but on no common circle.
  // Its radius: the chord between the patches' centroids across the circle's
  // normal (the arc's axis) over 2 sin(turn / 2).
  const double cos_k = std::cos(2.0 * M_PI / 180.0);
  auto centroid = [&](uint32_t q) {
    Vec3 c{};
    double a = 0;
    for (uint32_t f : P.faces[q]) c += fm.centroid(f) * fm.area[f], a += fm.area[f];
    return a > 0 ? c / a : c;
  };
  struct Run {
    double turn, radius;
  };
  std::vector<Run> runs;
  for (uint32_t b = 0; b < P.size(); ++b)
    for (const Side& sb : sides[b]) {
      if (sb.x <= b) continue;
      for (const Side& sc : sides[sb.x])
        if (sc.x == b && std::fabs(dot(sb.k, sc.k)) >= cos_k) {
          const Vec3 d = centroid(sb.x) - centroid(b);
          const double chord = norm(d - sb.k * dot(d, sb.k));
          runs.push_back({sb.turn, chord / (2 * std::sin(sb.turn * M_PI / 360.0))});
          break;
        }
    }
  // An exporter's step never grows with the radius (the angular deflection
  // binds on small arcs, the chordal one on large ones), and an arc cut into
  // n >= 4 equal steps of at most A has steps above 0.8 A: a turn above
  // α_angle with a run of a step below 0.8 times it at no larger radius is a
  // designed polygon's edge, not a step.
  std::vector<Run> small = runs;
  std::sort(small.begin(), small.end(), [](const Run& x, const Run& y) { return x.radius < y.radius; });
  std::vector<double> finest(small.size());  // finest[i]: the least turn of runs 0..i
  for (size_t i = 0; i < small.size(); ++i) finest[i] = std::min(small[i].turn, i ? finest[i - 1] : small[i].turn);
  std::vector<double> turns;
  for (const Run& r : runs) {
    if (r.turn <= alpha) continue;
    const auto it = std::upper_bound(small.begin(), small.end(), r.radius * 1.05,
                                     [](double v, const Run& x) { return v < x.radius; });
    const size_t n = size_t(it - small.begin());
    if (n > 0 && finest[n - 1] < 0.8 * r.turn) continue;
    turns.push_back(r.turn);
  }
  if (turns.empty()) return 0;
  std::nth_element(turns.begin(), turns.begin() + turns.size() / 2, turns.end());
  return turns[turns.size() / 2];
}

}  // namespace cadseg::sparse_detail
