// `cadseg eval GT.gt.txt PRED.pred.txt MESH [--json]`: the scores of
// ../shared/data/README.md, printed as ../shared/tools/score.py prints them.
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "cadseg/eval.h"
#include "cadseg/io.h"
#include "cli.h"

namespace cadseg::cli {
namespace {

struct EvalOptions {
  std::string gt, pred, mesh;
  bool json = false;
  bool by_type = false;
  uint64_t max_triangles = 100'000'000;
} g_opt;

// Python's repr of a float (shortest round trip, always a '.' or exponent).
std::string pyFloat(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

int run() {
  ReadOptions ro;
  ro.max_triangles = g_opt.max_triangles;
  const ReadResult mesh = readMesh(g_opt.mesh, ro);
  for (const auto& w : mesh.warnings) warn(w);
  const Labels gt = readLabels(g_opt.gt, 2);
  const Labels pred = readLabels(g_opt.pred, 1);
  const Scores s = score(gt.ids, gt.types, pred.ids, pred.types, scorerAreas(mesh.mesh));
  struct Item { const char* key; bool is_int; double d; size_t i; };
  const Item items[] = {
      {"seg_miou", false, s.seg_miou, 0},       {"recall80", false, s.recall80, 0},
      {"precision80", false, s.precision80, 0}, {"type_acc", false, s.type_acc, 0},
      {"rand_index", false, s.rand_index, 0},   {"n_gt", true, 0, s.n_gt},
      {"n_pred", true, 0, s.n_pred},            {"seg_miou_area", false, s.seg_miou_area, 0},
      {"unassigned_area", false, s.unassigned_area, 0}, {"total_area", false, s.total_area, 0},
      {"triangles", true, 0, s.triangles}};
  if (g_opt.json) {
    std::string out = "{";
    for (const Item& it : items) {
      if (out.size() > 1) out += ", ";
      out += fmt::format("\"{}\": {}", it.key, it.is_int ? std::to_string(it.i) : pyFloat(it.d));
    }
    std::string bt;
    for (const auto& [type, tt] : s.by_type) {
      if (!bt.empty()) bt += ", ";
      bt += fmt::format("\"{}\": {{\"segments\": {}, \"best_iou_sum\": {}, \"mean_best_iou\": {}}}", type,
                        tt.segments, pyFloat(tt.best_iou_sum), pyFloat(tt.best_iou_sum / double(tt.segments)));
    }
    if (g_opt.by_type) out += ", \"by_type\": {" + bt + "}";
    std::cout << out << "}\n";
  } else {
    for (const Item& it : items)
      std::cout << fmt::format("{:<14} {}\n", it.key, it.is_int ? std::to_string(it.i) : fmt::format("{:.6f}", it.d));
    for (const auto& [type, tt] : s.by_type)
      if (g_opt.by_type)
        std::cout << fmt::format("miou_{:<9} {:.6f} ({} segments)\n", type, tt.best_iou_sum / double(tt.segments),
                               tt.segments);
  }
  return 0;
}

CLI::App* setup(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Score a segmentation against ground truth: seg_miou, recall80, precision80, type_acc, rand_index, "
      "counts (as ../shared/data/README.md defines them; the same output as tools/score.py); --by-type adds "
      "the mean best IoU of the GT segments of each surface type");
  cmd->add_option("GT", g_opt.gt, "Ground truth NAME.gt.txt (`<segment_id> <type> <brep_face>` per triangle)")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("PRED", g_opt.pred, "Prediction NAME.pred.txt (`<region_id> <type>` per triangle; -1 unassigned)")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("MESH", g_opt.mesh, "The mesh the labels belong to (triangle areas; same triangle order)")
      ->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", g_opt.json, "Print one JSON object instead of `key value` lines");
  cmd->add_flag("--by-type", g_opt.by_type,
                "Also print, per GT surface type, the mean best IoU of its segments (miou_TYPE lines; JSON: "
                "\"by_type\": {TYPE: {segments, best_iou_sum, mean_best_iou}}, the sums for pooling over models)");
  cmd->add_option("--max-triangles", g_opt.max_triangles, "Refuse meshes with more triangles than this")
      ->capture_default_str();
  return cmd;
}

const CommandRegistrar reg{{"eval", 60, setup, run}};

}  // namespace
}  // namespace cadseg::cli
