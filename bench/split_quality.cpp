// Measures the §3 split rules against the ground truth of the shared data:
// per model, the share of GT plane/cylinder/cone area labelled sparse and of
// GT sphere/torus/freeform area labelled dense, for the paper's rule and the
// default (robust) rule, and the means per folder.
//
// Columns: the paper's rule, the default (robust) rule, and the robust rule
// without its doubly-curved test (SplitParams::doubly_curved_ratio 0). Last,
// for the default rule, the dense share of the GT blend area whose segment
// is doubly curved as a whole (its faces' normals off one Gauss circle: the
// doubly-curved test's thresholds applied to the whole segment), and the
// share of GT blend area that is not: a B-spline face that is in fact an
// extrusion or a cylinder is `freeform` in the ground truth but developable,
// and the split rightly puts its large faces sparse.
//
// usage: split_quality [--flat-deg X] [--flat-rings N] [--flat-smooth-deg X]
//                      [--doubly-curved X] [--doubly-curved-rings N]
//                      [--doubly-curved-min-deg X] [--doubly-curved-smooth-deg X]
//                      [--plane-faces N] [--plane-deg X] [FOLDER...]
//        (folders default to real synth genuine under CADSEG_SHARED_DIR/data;
//        the options set the robust rule's flat and doubly-curved tests)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/mesh.h"
#include "cadseg/split.h"
#include "cadseg/weld.h"
#include "cluster/split_rules.h"

namespace fs = std::filesystem;
using namespace cadseg;

namespace {

// GT types meant sparse (the analytic developables); the others are blends.
bool meantSparse(const std::string& t) { return t == "plane" || t == "cylinder" || t == "cone"; }

struct Shares {
  double sparse_ok = NAN, dense_ok = NAN;  // NAN: the model has no such area
};

Shares measure(const Mesh& scaled, const std::vector<std::string>& types, const std::vector<uint8_t>& dense) {
  double sp = 0, sp_ok = 0, de = 0, de_ok = 0;
  for (size_t f = 0; f < dense.size(); ++f) {
    const double a = faceArea(scaled, f);
    if (meantSparse(types[f])) {
      sp += a;
      if (!dense[f]) sp_ok += a;
    } else {
      de += a;
      if (dense[f]) de_ok += a;
    }
  }
  Shares s;
  if (sp > 0) s.sparse_ok = sp_ok / sp;
  if (de > 0) s.dense_ok = de_ok / de;
  return s;
}

std::string fmt(double v) {
  if (std::isnan(v)) return "    -";
  char b[16];
  std::snprintf(b, sizeof b, "%5.3f", v);
  return b;
}

// Per face: whether it lies in a GT blend segment (not plane, cylinder or
// cone) whose normals are off one Gauss circle, by the doubly-curved test's
// criterion over the whole segment (default thresholds).
std::vector<uint8_t> doublyCurvedGtBlends(const Mesh& scaled, const Labels& gt) {
  const std::vector<Vec3> n = faceNormals(scaled);
  std::map<int64_t, std::vector<uint32_t>> segs;
  for (uint32_t f = 0; f < n.size(); ++f) {
    if (!meantSparse(gt.types[f]) && norm2(n[f]) > 0) segs[gt.ids[f]].push_back(f);
  }
  std::vector<uint8_t> out(n.size(), 0);
  for (const auto& [id, faces] : segs)
    if (detail::offOneGaussCircle(n, faces, SplitParams{}))
      for (uint32_t f : faces) out[f] = 1;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> folders;
  SplitParams robust;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--flat-deg" && i + 1 < argc) robust.flat_deg = std::atof(argv[++i]);
    else if (a == "--flat-rings" && i + 1 < argc) robust.flat_rings = static_cast<uint32_t>(std::atoi(argv[++i]));
    else if (a == "--flat-smooth-deg" && i + 1 < argc) robust.flat_smooth_deg = std::atof(argv[++i]);
    else if (a == "--doubly-curved" && i + 1 < argc) robust.doubly_curved_ratio = std::atof(argv[++i]);
    else if (a == "--doubly-curved-rings" && i + 1 < argc) robust.doubly_curved_rings = static_cast<uint32_t>(std::atoi(argv[++i]));
    else if (a == "--doubly-curved-min-deg" && i + 1 < argc) robust.doubly_curved_min_deg = std::atof(argv[++i]);
    else if (a == "--plane-deg" && i + 1 < argc) robust.doubly_curved_plane_deg = std::atof(argv[++i]);
    else if (a == "--plane-faces" && i + 1 < argc) robust.doubly_curved_plane_faces = static_cast<uint32_t>(std::atoi(argv[++i]));
    else if (a == "--doubly-curved-smooth-deg" && i + 1 < argc) robust.doubly_curved_smooth_deg = std::atof(argv[++i]);
    else folders.push_back(a);
  }
  if (folders.empty())
    for (const char* f : {"real", "synth", "genuine"}) folders.push_back(std::string(CADSEG_SHARED_DIR) + "/data/" + f);
  const SplitRule rules[] = {SplitRule::Paper, SplitRule::Robust, SplitRule::Robust};
  constexpr int kRules = 3;
  for (const std::string& folder : folders) {
    if (!fs::is_directory(folder)) {
      std::fprintf(stderr, "split_quality: %s is not a folder; skipped\n", folder.c_str());
      continue;
    }
    std::vector<fs::path> stls;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".stl" && fs::exists(fs::path(e.path()).replace_extension(".gt.txt")))
        stls.push_back(e.path());
    std::sort(stls.begin(), stls.end());
    std::printf("\n%s (%zu models)\n", folder.c_str(), stls.size());
    std::printf("%-48s %8s | %-23s | %-23s | %-23s | %s\n", "model", "faces", "paper: sparse dense thr",
                "robust: sparse dense thr", "no curved: sparse dense thr", "robust: dc-blend dense, developable blend");
    double sum[kRules][2] = {};
    int cnt[kRules][2] = {};
    double dc_sum = 0, dev_sum = 0;
    int dc_cnt = 0, dev_cnt = 0;
    for (const fs::path& p : stls) {
      const Mesh mesh = weld(readMesh(p.string()).mesh).mesh;
      const Labels gt = readLabels(fs::path(p).replace_extension(".gt.txt").string(), 2);
      if (gt.ids.size() != mesh.numFaces()) {
        std::fprintf(stderr, "split_quality: %s: label count differs; skipped\n", p.c_str());
        continue;
      }
      const Mesh scaled = normalized(mesh);
      const Adjacency adj = buildAdjacency(scaled);
      std::printf("%-48s %8zu", p.stem().string().substr(0, 48).c_str(), mesh.numFaces());
      std::vector<uint8_t> robust_dense;
      for (int r = 0; r < kRules; ++r) {
        SplitParams sp = robust;
        sp.rule = rules[r];
        if (r == 2) sp.doubly_curved_ratio = 0;
        const SplitResult res = splitSparseDense(scaled, adj, sp);
        const Shares s = measure(scaled, gt.types, res.dense);
        std::printf(" | %s %s %6.2f", fmt(s.sparse_ok).c_str(), fmt(s.dense_ok).c_str(), res.threshold_log_m);
        if (!std::isnan(s.sparse_ok)) { sum[r][0] += s.sparse_ok; ++cnt[r][0]; }
        if (!std::isnan(s.dense_ok)) { sum[r][1] += s.dense_ok; ++cnt[r][1]; }
        if (r == 1) robust_dense = res.dense;
      }
      // The default rule on the doubly-curved GT blends only.
      const std::vector<uint8_t> dc = doublyCurvedGtBlends(scaled, gt);
      double dc_area = 0, dc_ok = 0, blend_area = 0;
      for (size_t f = 0; f < dc.size(); ++f) {
        if (meantSparse(gt.types[f])) continue;
        const double a = faceArea(scaled, f);
        blend_area += a;
        if (dc[f]) { dc_area += a; dc_ok += robust_dense[f] ? a : 0; }
      }
      const double dc_share = dc_area > 0 ? dc_ok / dc_area : NAN;
      const double dev_share = blend_area > 0 ? 1 - dc_area / blend_area : NAN;
      std::printf(" | %s %s\n", fmt(dc_share).c_str(), fmt(dev_share).c_str());
      if (!std::isnan(dc_share)) { dc_sum += dc_share; ++dc_cnt; }
      if (!std::isnan(dev_share)) { dev_sum += dev_share; ++dev_cnt; }
    }
    std::printf("%-48s %8s", "MEAN", "");
    for (int r = 0; r < kRules; ++r)
      std::printf(" | %s %s %6s", fmt(cnt[r][0] ? sum[r][0] / cnt[r][0] : NAN).c_str(),
                  fmt(cnt[r][1] ? sum[r][1] / cnt[r][1] : NAN).c_str(), "");
    std::printf(" | %s %s\n", fmt(dc_cnt ? dc_sum / dc_cnt : NAN).c_str(), fmt(dev_cnt ? dev_sum / dev_cnt : NAN).c_str());
  }
  return 0;
}
