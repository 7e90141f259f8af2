// Scores of a segmentation against ground truth, as ../shared/data/README.md
// defines them (and ../shared/tools/score.py computes them).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg {

struct Scores {
  double seg_miou = 0, recall80 = 0, precision80 = 0, type_acc = 0, rand_index = 0;
  size_t n_gt = 0, n_pred = 0;
  double seg_miou_area = 0, unassigned_area = 0, total_area = 0;
  size_t triangles = 0;
  // Per GT segment type (the type of its first triangle): the number of
  // segments and the sum of their best IoUs, so that callers can pool over
  // models (pooled best IoU = sum of sums / sum of counts).
  struct TypeTotals {
    size_t segments = 0;
    double best_iou_sum = 0;
  };
  std::map<std::string, TypeTotals> by_type;
};

// gt_ids >= 0; pred ids < 0 are unassigned. Types compared as strings.
// areas: per-triangle areas. Throws cadseg::Error on mismatched sizes.
Scores score(const std::vector<int64_t>& gt_ids, const std::vector<std::string>& gt_types,
             const std::vector<int64_t>& pred_ids, const std::vector<std::string>& pred_types,
             const std::vector<double>& areas);

// Triangle areas exactly as score.py computes them: from the corners as read
// (unwelded, float32 for STL), 0.5 |(b - a) x (c - a)| with a three-way hypot.
std::vector<double> scorerAreas(const Mesh& mesh);

}  // namespace cadseg
