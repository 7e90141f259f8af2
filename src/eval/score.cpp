// Beyond the paper: scores of a segmentation against the B-rep ground truth, exactly as
// ../shared/tools/score.py computes them (../shared/data/README.md): the
// same per-key accumulation order (plain sums in triangle order where the
// script uses them) and exact summation where the script uses math.fsum,
// so the results agree to rounding.
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>

#include "cadseg/error.h"
#include "cadseg/eval.h"

namespace cadseg {

namespace {

// Exact summation as Python's math.fsum (Shewchuk's partials); the final
// sum of the non-overlapping partials is rounded once more at the top, as
// fsum does, which is correct to the last bit but for rare half-way cases.
class ExactSum {
 public:
  void add(double x) {
    size_t i = 0;
    for (double y : partials_) {
      if (std::fabs(x) < std::fabs(y)) std::swap(x, y);
      const double hi = x + y;
      const double lo = y - (hi - x);
      if (lo != 0.0) partials_[i++] = lo;
      x = hi;
    }
    partials_.resize(i);
    partials_.push_back(x);
  }
  double value() const {
    if (partials_.empty()) return 0.0;
    size_t n = partials_.size();
    double hi = partials_[--n];
    double lo = 0.0;
    while (n > 0) {
      const double x = hi, y = partials_[--n];
      hi = x + y;
      const double yr = hi - x;
      lo = y - yr;
      if (lo != 0.0) break;
    }
    // Half-way correction as in CPython's math_fsum.
    if (n > 0 && ((lo < 0.0 && partials_[n - 1] < 0.0) || (lo > 0.0 && partials_[n - 1] > 0.0))) {
      const double y = lo * 2.0;
      const double x = hi + y;
      const double yr = x - hi;
      if (y == yr) hi = x;
    }
    return hi;
  }

 private:
  std::vector<double> partials_;
};

struct PairHash {
  size_t operator()(const std::pair<int64_t, int64_t>& p) const {
    return std::hash<int64_t>()(p.first) * 0x9E3779B97F4A7C15ull ^ std::hash<int64_t>()(p.second);
  }
};

}  // namespace

std::vector<double> scorerAreas(const Mesh& m) {
  std::vector<double> a(m.numFaces());
  for (size_t f = 0; f < a.size(); ++f) {
    const Vec3 &p = m.corner(f, 0), &q = m.corner(f, 1), &r = m.corner(f, 2);
    const Vec3 u = q - p, v = r - p;
    // Python's hypot is correctly rounded in practice; long double gets the
    // same double nearly always (std::hypot may differ in the last bit).
    const long double x = u.y * v.z - u.z * v.y, y = u.z * v.x - u.x * v.z, z = u.x * v.y - u.y * v.x;
    a[f] = 0.5 * static_cast<double>(std::sqrt(x * x + y * y + z * z));
  }
  return a;
}

Scores score(const std::vector<int64_t>& gt_ids, const std::vector<std::string>& gt_types,
             const std::vector<int64_t>& pr_ids, const std::vector<std::string>& pr_types,
             const std::vector<double>& areas) {
  const size_t n = areas.size();
  if (gt_ids.size() != n || pr_ids.size() != n)
    throw Error("line counts differ: gt " + std::to_string(gt_ids.size()) + ", pred " +
                std::to_string(pr_ids.size()) + ", stl " + std::to_string(n) + " triangles");
  if (gt_types.size() != n || pr_types.size() != n)
    throw Error("score: the type lists must have one entry per triangle");
  for (int64_t g : gt_ids)
    if (g < 0) throw Error("negative segment id in ground truth");
  ExactSum total_sum;
  for (double a : areas) total_sum.add(a);
  const double total = total_sum.value();
  if (!(total > 0)) throw Error("mesh has zero total area");

  std::unordered_map<int64_t, double> seg_area, reg_area, un_inter;
  std::unordered_map<int64_t, size_t> seg_count;
  std::unordered_map<std::pair<int64_t, int64_t>, double, PairHash> inter;
  double type_ok = 0, unassigned = 0;
  bool any_negative = false;
  for (size_t i = 0; i < n; ++i) {
    const int64_t g = gt_ids[i], p = pr_ids[i];
    const double a = areas[i];
    seg_area[g] += a;
    seg_count[g] += 1;
    if (gt_types[i] == pr_types[i]) type_ok += a;
    if (p < 0) {
      any_negative = true;
      unassigned += a;
      un_inter[g] += a;
      continue;
    }
    reg_area[p] += a;
    inter[{g, p}] += a;
  }

  // Zero-area GT segments are scored by triangle counts (score.py's fallback).
  bool any_zero = false;
  for (const auto& [g, a] : seg_area)
    if (a <= 0.0) any_zero = true;
  std::unordered_map<std::pair<int64_t, int64_t>, size_t, PairHash> cnt_inter;
  std::unordered_map<int64_t, size_t> cnt_reg;
  if (any_zero) {
    for (size_t i = 0; i < n; ++i) {
      const int64_t g = gt_ids[i], p = pr_ids[i];
      if (p < 0) continue;
      cnt_reg[p] += 1;
      if (seg_area[g] <= 0.0) cnt_inter[{g, p}] += 1;
    }
  }

  std::unordered_map<int64_t, double> best_gt, best_pr;
  for (const auto& [g, a] : seg_area) best_gt[g] = 0.0;
  for (const auto& [p, a] : reg_area) best_pr[p] = 0.0;
  for (const auto& [k, a] : inter) {
    const auto [g, p] = k;
    const double sa = seg_area[g];
    double iou;
    if (sa > 0.0) {
      const double u = sa + reg_area[p] - a;
      iou = u > 0 ? a / u : 0.0;
    } else {
      auto it = cnt_inter.find(k);
      const double c = it == cnt_inter.end() ? 0.0 : static_cast<double>(it->second);
      const double u = static_cast<double>(seg_count[g]) + static_cast<double>(cnt_reg[p]) - c;
      iou = u > 0 ? c / u : 0.0;
    }
    if (iou > best_gt[g]) best_gt[g] = iou;
    if (iou > best_pr[p]) best_pr[p] = iou;
  }

  Scores s;
  s.triangles = n;
  s.total_area = total;
  s.n_gt = seg_area.size();
  s.n_pred = reg_area.size() + ((unassigned > 0 || any_negative) ? 1 : 0);
  ExactSum miou, miou_area;
  size_t rec = 0, prec = 0;
  std::unordered_map<int64_t, size_t> first_of;
  for (size_t i = 0; i < n; ++i) first_of.try_emplace(gt_ids[i], i);
  for (const auto& [g, v] : best_gt) {
    Scores::TypeTotals& tt = s.by_type[gt_types[first_of[g]]];
    ++tt.segments;
    tt.best_iou_sum += v;
    miou.add(v);
    miou_area.add(v * seg_area[g]);
    if (v >= 0.8) ++rec;
  }
  for (const auto& [p, v] : best_pr)
    if (v >= 0.8) ++prec;
  s.seg_miou = s.n_gt ? miou.value() / static_cast<double>(s.n_gt) : 0.0;
  s.seg_miou_area = miou_area.value() / total;
  s.recall80 = s.n_gt ? static_cast<double>(rec) / static_cast<double>(s.n_gt) : 0.0;
  s.precision80 = s.n_pred ? static_cast<double>(prec) / static_cast<double>(s.n_pred) : 0.0;

  auto sq = [&](double a) {
    const double q = a / total;
    return q * q;
  };
  ExactSum pg, pp, pgp1, pgp2;
  for (const auto& [g, a] : seg_area) pg.add(sq(a));
  for (const auto& [p, a] : reg_area) pp.add(sq(a));
  for (const auto& [k, a] : inter) pgp1.add(sq(a));
  for (const auto& [g, a] : un_inter) pgp2.add(sq(a));
  const double ppv = pp.value() + sq(unassigned);
  const double pgpv = pgp1.value() + pgp2.value();
  s.rand_index = 1.0 - pg.value() - ppv + 2.0 * pgpv;
  s.type_acc = type_ok / total;
  s.unassigned_area = unassigned / total;
  return s;
}

}  // namespace cadseg
