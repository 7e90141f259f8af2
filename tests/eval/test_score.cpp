// score() and `cadseg eval` against ../shared/tools/score.py: hand-made
// cases with known answers, and every shared model with its ground truth
// and synthetic predictions compared to the script to 1e-9.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <sstream>
#include <unistd.h>
#include <string>

#include "cadseg/error.h"
#include "cadseg/eval.h"
#include "cadseg/io.h"

namespace fs = std::filesystem;
using namespace cadseg;

TEST(Score, HandMadeCases) {
  // Two GT segments of area 1 and 3; prediction merges them.
  const std::vector<int64_t> gt{0, 1, 1, 1};
  const std::vector<std::string> gtt{"plane", "cylinder", "cylinder", "cylinder"};
  const std::vector<double> area{1, 1, 1, 1};
  Scores s = score(gt, gtt, gt, gtt, area);
  EXPECT_DOUBLE_EQ(s.seg_miou, 1.0);
  EXPECT_DOUBLE_EQ(s.rand_index, 1.0);
  EXPECT_DOUBLE_EQ(s.type_acc, 1.0);
  EXPECT_EQ(s.n_gt, 2u);
  EXPECT_EQ(s.n_pred, 2u);
  s = score(gt, gtt, {5, 5, 5, 5}, {"plane", "plane", "plane", "plane"}, area);
  EXPECT_DOUBLE_EQ(s.seg_miou, (0.25 + 0.75) / 2);
  EXPECT_DOUBLE_EQ(s.recall80, 0.0);
  EXPECT_DOUBLE_EQ(s.type_acc, 0.25);
  // P(agree) = 1 - Pg - Pp + 2 Pgp = 1 - (1/16 + 9/16) - 1 + 2 (1/16 + 9/16)
  EXPECT_DOUBLE_EQ(s.rand_index, 1.0 - 10.0 / 16 - 1.0 + 2 * 10.0 / 16);
  // Per GT type: one plane segment (best IoU 0.25), one cylinder (0.75).
  ASSERT_EQ(s.by_type.size(), 2u);
  EXPECT_EQ(s.by_type.at("plane").segments, 1u);
  EXPECT_DOUBLE_EQ(s.by_type.at("plane").best_iou_sum, 0.25);
  EXPECT_EQ(s.by_type.at("cylinder").segments, 1u);
  EXPECT_DOUBLE_EQ(s.by_type.at("cylinder").best_iou_sum, 0.75);
  // All unassigned: one region that matches nothing.
  s = score(gt, gtt, {-1, -1, -1, -1}, gtt, area);
  EXPECT_DOUBLE_EQ(s.seg_miou, 0.0);
  EXPECT_EQ(s.n_pred, 1u);
  EXPECT_DOUBLE_EQ(s.unassigned_area, 1.0);
  EXPECT_DOUBLE_EQ(s.precision80, 0.0);
  // A zero-area GT segment is scored by counts.
  s = score({0, 1}, {"plane", "plane"}, {0, 1}, {"plane", "plane"}, {1.0, 0.0});
  EXPECT_DOUBLE_EQ(s.seg_miou, 1.0);
  EXPECT_THROW(score({0}, {"plane"}, {0, 1}, {"plane", "plane"}, {1.0}), Error);
  EXPECT_THROW(score({-1}, {"plane"}, {0}, {"plane"}, {1.0}), Error);
  EXPECT_THROW(score({0}, {"plane"}, {0}, {"plane"}, {0.0}), Error);
}

namespace {

std::string runCapture(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t k;
  while ((k = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
  pclose(p);
  return out;
}

void writePred(const fs::path& path, const std::vector<int64_t>& ids, const std::vector<std::string>& types) {
  std::ofstream f(path);
  for (size_t i = 0; i < ids.size(); ++i) f << ids[i] << ' ' << types[i] << '\n';
}

}  // namespace

// One python3 process scores every (model, prediction) listed in a
// manifest, reading each STL once (hundreds of separate runs would take a
// minute); ours: score() in-process on the same files, and the CLI for the
// ground truth itself.
TEST(Score, AgreesWithScorePyOnSharedData) {
  const fs::path data = fs::path(CADSEG_SHARED_DIR) / "data";
  const fs::path tools = fs::path(CADSEG_SHARED_DIR) / "tools";
  if (!fs::exists(tools / "score.py") || !fs::is_directory(data)) GTEST_SKIP() << "shared data or score.py absent";
  if (std::system("python3 -c 1 >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3 absent";
  const fs::path tmp = fs::temp_directory_path() / ("cadseg_eval_test_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  std::mt19937_64 rng(7);
  const char* keys[] = {"seg_miou", "recall80", "precision80", "type_acc", "rand_index", "n_gt", "n_pred",
                        "seg_miou_area", "unassigned_area", "total_area", "triangles"};
  struct Job { fs::path stl, gt, pred; Scores ours; };
  std::vector<Job> jobs;
  std::ofstream manifest(tmp / "manifest.txt");
  for (const char* folder : {"real", "synth", "genuine"}) {
    if (!fs::is_directory(data / folder)) continue;
    std::vector<fs::path> stls;
    for (const auto& e : fs::directory_iterator(data / folder))
      if (e.path().extension() == ".stl") stls.push_back(e.path());
    std::sort(stls.begin(), stls.end());
    for (const fs::path& stl : stls) {
      const fs::path gt = fs::path(stl).replace_extension(".gt.txt");
      if (!fs::exists(gt)) continue;
      const Labels lab = readLabels(gt.string(), 2);
      const std::vector<double> areas = scorerAreas(readMesh(stl.string()).mesh);
      const size_t n = lab.ids.size();
      // Predictions: the GT itself; shuffled ids with some -1; one constant
      // region; random fragments with some wrong types.
      std::vector<std::pair<std::vector<int64_t>, std::vector<std::string>>> preds;
      preds.push_back({lab.ids, lab.types});
      {
        int64_t mx = 0;
        for (auto v : lab.ids) mx = std::max(mx, v);
        std::vector<int64_t> perm(static_cast<size_t>(mx) + 1);
        std::iota(perm.begin(), perm.end(), int64_t{100});
        std::shuffle(perm.begin(), perm.end(), rng);
        std::vector<int64_t> ids(n);
        for (size_t i = 0; i < n; ++i) ids[i] = rng() % 5 == 0 ? -1 : perm[static_cast<size_t>(lab.ids[i])];
        preds.push_back({ids, lab.types});
      }
      preds.push_back({std::vector<int64_t>(n, 3), std::vector<std::string>(n, "plane")});
      {
        std::vector<int64_t> ids(n);
        std::vector<std::string> ty(n);
        const char* names[] = {"plane", "cylinder", "torus", "freeform"};
        for (size_t i = 0; i < n; ++i) {
          ids[i] = lab.ids[i] / 2 + static_cast<int64_t>(rng() % 2) * 1000;
          ty[i] = rng() % 3 ? lab.types[i] : names[rng() % 4];
        }
        preds.push_back({ids, ty});
      }
      manifest << stl.string() << '\t' << gt.string();
      for (size_t k = 0; k < preds.size(); ++k) {
        const fs::path pred = tmp / (stl.stem().string() + "." + std::to_string(k) + ".pred.txt");
        writePred(pred, preds[k].first, preds[k].second);
        const Labels pl = readLabels(pred.string(), 1);
        jobs.push_back({stl, gt, pred, score(lab.ids, lab.types, pl.ids, pl.types, areas)});
        manifest << '\t' << pred.string();
      }
      manifest << '\n';
    }
  }
  manifest.close();
  const std::string driver =
      "import json, sys\n"
      "sys.path.insert(0, sys.argv[1])\n"
      "import score as S\n"
      "for line in open(sys.argv[2]):\n"
      "    stl, gt, *preds = line.rstrip('\\n').split('\\t')\n"
      "    areas = S.read_stl_areas(stl)\n"
      "    g, gt_t = S.read_labels(gt, 2, 'ground-truth')\n"
      "    for p in preds:\n"
      "        pi, pt = S.read_labels(p, 1, 'prediction')\n"
      "        r = S.score(g, gt_t, pi, pt, areas)\n"
      "        print(json.dumps({k: r[k] for k in S.KEYS}))\n";
  {
    std::ofstream(tmp / "driver.py") << driver;
  }
  const std::string out = runCapture("python3 '" + (tmp / "driver.py").string() + "' '" + tools.string() + "' '" +
                                     (tmp / "manifest.txt").string() + "'");
  std::istringstream lines(out);
  std::string line;
  size_t i = 0;
  for (; std::getline(lines, line) && i < jobs.size(); ++i) {
    const auto jp = nlohmann::json::parse(line);
    const Scores& s = jobs[i].ours;
    const double ours[] = {s.seg_miou, s.recall80, s.precision80, s.type_acc, s.rand_index,
                           double(s.n_gt), double(s.n_pred), s.seg_miou_area, s.unassigned_area,
                           s.total_area, double(s.triangles)};
    for (size_t k = 0; k < 11; ++k)
      EXPECT_NEAR(ours[k], jp[keys[k]].get<double>(), 1e-9) << jobs[i].pred << " " << keys[k];
  }
  EXPECT_EQ(i, jobs.size()) << "score.py printed fewer results than expected";
  // The CLI end to end, on the ground truth of a few models against score.py.
  for (size_t j = 0; j < jobs.size(); j += 4 * 25) {
    const std::string args =
        " '" + jobs[j].gt.string() + "' '" + jobs[j].pred.string() + "' '" + jobs[j].stl.string() + "' --json";
    const std::string py = runCapture("python3 '" + (tools / "score.py").string() + "'" + args);
    const std::string cli = runCapture(std::string("'") + CADSEG_BINARY + "' eval" + args);
    ASSERT_FALSE(cli.empty()) << jobs[j].stl;
    const auto jp = nlohmann::ordered_json::parse(py), jc = nlohmann::ordered_json::parse(cli);
    ASSERT_EQ(jc.size(), jp.size());
    auto ic = jc.begin();
    for (auto ip = jp.begin(); ip != jp.end(); ++ip, ++ic) {
      EXPECT_EQ(ic.key(), ip.key());  // same keys in the same order
      EXPECT_NEAR(ic.value().get<double>(), ip.value().get<double>(), 1e-9) << jobs[j].stl << " " << ip.key();
    }
  }
  // --by-type: per GT type, the segment counts add up to n_gt.
  if (!jobs.empty()) {
    const std::string args = " '" + jobs[0].gt.string() + "' '" + jobs[0].pred.string() + "' '" +
                             jobs[0].stl.string() + "' --json --by-type";
    const auto jc = nlohmann::json::parse(runCapture(std::string("'") + CADSEG_BINARY + "' eval" + args));
    ASSERT_TRUE(jc.contains("by_type"));
    size_t segs = 0;
    for (const auto& [t, v] : jc["by_type"].items()) segs += v["segments"].get<size_t>();
    EXPECT_EQ(segs, jc["n_gt"].get<size_t>());
  }
  fs::remove_all(tmp);
  EXPECT_GT(jobs.size(), 0u);
}
