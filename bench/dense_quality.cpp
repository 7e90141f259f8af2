// Paper §5 measurement: how well segmentDense recovers the GT sphere, torus
// and freeform segments of ../shared/data/{real,synth,genuine}.
//
// The dense mask is the GT (faces whose GT type is sphere, torus or
// freeform), so this measures §5 alone. For each such GT segment: its best
// IoU by area against the predicted dense regions (faces outside the mask
// are unassigned). Per folder: the mean over all such segments pooled over
// the folder's models ("pooled best IoU"), and the area-weighted mean.
//
// With --split-mask the dense mask comes from the §3 split (splitSparseDense
// defaults) and the IoU is still taken on the GT sphere/torus/freeform
// segments (faces the split calls sparse count as unassigned).
//
// Usage: dense_quality [--beta-r X] [--beta-g X] [--beta-c X] [--merge X] [--crease DEG]
//                      [--split-mask] [--groups-only] [--verbose] [folder...]
//   DQ_SEGMENTS=1 lists every segment with best IoU below 0.6.
//   folders default to real synth genuine under CADSEG_SHARED_DIR/data.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/dense.h"
#include "cadseg/io.h"
#include "cadseg/split.h"
#include "cadseg/weld.h"

using namespace cadseg;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CurvatureParams cp;
  MeanShiftParams mp;
  bool verbose = false;
  bool groups_only = false;
  bool split_mask = false;  // dense mask from the §3 split instead of the GT types  // baseline: every connected dense group one region
  std::vector<std::string> folders;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::atof(argv[++i]) : 0.0; };
    if (a == "--beta-r") cp.beta_r = next();
    else if (a == "--beta-g") mp.beta_g = next();
    else if (a == "--beta-c") mp.beta_c = next();
    else if (a == "--mode-merge") mp.mode_merge = next();
    else if (a == "--verbose") verbose = true;
    else if (a == "--groups-only") groups_only = true;
    else if (a == "--split-mask") split_mask = true;
    else if (a == "--merge") mp.merge_curvature = next();
    else if (a == "--crease") mp.crease_angle_deg = next();
    else folders.push_back(a);
  }
  if (folders.empty())
    for (const char* f : {"real", "synth", "genuine"}) folders.push_back(std::string(CADSEG_SHARED_DIR) + "/data/" + f);

  double total_seconds = 0, total_curv = 0, total_ms = 0;
  size_t total_dense = 0;
  for (const auto& folder : folders) {
    if (!fs::is_directory(folder)) { std::printf("%s: missing\n", folder.c_str()); continue; }
    std::vector<fs::path> gts;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().string().ends_with(".gt.txt")) gts.push_back(e.path());
    std::sort(gts.begin(), gts.end());
    double sum_iou = 0, sum_area_iou = 0, sum_area = 0;
    std::map<std::string, std::pair<double, size_t>> by_type;
    size_t nseg = 0;
    for (const auto& gtp : gts) {
      const std::string base = gtp.string().substr(0, gtp.string().size() - 7);
      std::vector<int64_t> gid;
      std::vector<std::string> gtype;
      {
        std::ifstream in(gtp);
        std::string line;
        while (std::getline(in, line)) {
          std::istringstream ss(line);
          int64_t id;
          std::string t;
          ss >> id >> t;
          gid.push_back(id);
          gtype.push_back(t);
        }
      }
      Mesh mesh;
      try {
        mesh = weld(readMesh(base + ".stl").mesh).mesh;
      } catch (const std::exception& e) {
        std::printf("%s: %s\n", base.c_str(), e.what());
        continue;
      }
      if (mesh.numFaces() != gid.size()) { std::printf("%s: label count mismatch\n", base.c_str()); continue; }
      const Mesh scaled = normalized(mesh);
      const Adjacency adj = buildAdjacency(scaled);
      std::vector<uint8_t> dense(mesh.numFaces(), 0);
      size_t nd = 0;
      for (size_t f = 0; f < gid.size(); ++f)
        if (gtype[f] == "sphere" || gtype[f] == "torus" || gtype[f] == "freeform") { dense[f] = 1; ++nd; }
      if (nd == 0) continue;
      if (split_mask) {
        const SplitResult sp = splitSparseDense(scaled, adj);
        dense = sp.dense;
        nd = sp.dense_count;
      }
      // IoU is always measured on the GT sphere/torus/freeform segments.
      std::vector<uint8_t> gt_mask(mesh.numFaces(), 0);
      for (size_t f = 0; f < gid.size(); ++f)
        gt_mask[f] = gtype[f] == "sphere" || gtype[f] == "torus" || gtype[f] == "freeform";
      const auto t0 = std::chrono::steady_clock::now();
      DenseResult r = segmentDense(scaled, adj, faceMetrics(scaled), dense, cp, mp);
      if (groups_only) {
        std::vector<int32_t> key(dense.begin(), dense.end());
        for (auto& k : key) k = k ? 0 : -1;
        r.num_regions = labelComponents(scaled, adj, key, r.region_of_face);
      }
      total_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      total_dense += nd;
      total_curv += r.seconds_curvature;
      total_ms += r.seconds_meanshift;
      const std::vector<double> area = faceAreas(mesh);
      // Areas of GT segments, predicted regions and their intersections.
      std::map<int64_t, double> seg_area;
      std::map<int64_t, std::string> seg_type;
      for (size_t f = 0; f < gid.size(); ++f) seg_type[gid[f]] = gtype[f];
      std::map<int32_t, double> reg_area;
      std::map<std::pair<int64_t, int32_t>, double> inter;
      for (size_t f = 0; f < gid.size(); ++f) {
        reg_area[r.region_of_face[f]] += area[f];
        if (!gt_mask[f]) continue;
        seg_area[gid[f]] += area[f];
        if (r.region_of_face[f] >= 0) inter[{gid[f], r.region_of_face[f]}] += area[f];
      }
      std::map<int64_t, double> best;
      for (const auto& [k, a] : inter) {
        const double iou = a / (seg_area[k.first] + reg_area[k.second] - a);
        best[k.first] = std::max(best[k.first], iou);
      }
      if (std::getenv("DQ_SEGMENTS")) {
        std::map<int64_t, size_t> seg_tris;
        std::map<int32_t, size_t> reg_tris;
        for (size_t f = 0; f < gid.size(); ++f) {
          if (gt_mask[f]) seg_tris[gid[f]]++;
          reg_tris[r.region_of_face[f]]++;
        }
        for (const auto& [sg, a] : seg_area) {
          double b = 0; int32_t br = -1; double ba = 0;
          for (const auto& [k, ia] : inter)
            if (k.first == sg) { const double iou = ia / (a + reg_area[k.second] - ia); if (iou > b) { b = iou; br = k.second; ba = ia; } }
          if (b < 0.6)
            std::printf("    seg %4lld %-8s tris %5zu  best IoU %.3f  region %d tris %zu  covers %.2f of seg, %.2f of region\n",
                        (long long)sg, seg_type[sg].c_str(), seg_tris[sg], b, br, br >= 0 ? reg_tris[br] : 0, ba / a,
                        br >= 0 ? ba / reg_area[br] : 0.0);
        }
      }
      double m_iou = 0;
      for (const auto& [s, a] : seg_area) {
        const double b = best.count(s) ? best[s] : 0.0;
        m_iou += b;
        sum_iou += b;
        by_type[seg_type[s]].first += b;
        by_type[seg_type[s]].second += 1;
        sum_area_iou += b * a;
        sum_area += a;
        ++nseg;
      }
      if (verbose)
        std::printf("  %-55s dense %6zu segs %4zu regions %4zu groups %4zu  mean best IoU %.3f\n",
                    fs::path(base).filename().c_str(), nd, seg_area.size(), r.num_regions, r.groups,
                    m_iou / seg_area.size());
    }
    std::printf("%-10s segments %5zu  pooled best IoU %.4f  area-weighted %.4f\n", fs::path(folder).filename().c_str(), nseg,
                nseg ? sum_iou / nseg : 0.0, sum_area > 0 ? sum_area_iou / sum_area : 0.0);
    for (const auto& [t, v] : by_type) std::printf("    %-9s %5zu  pooled best IoU %.4f\n", t.c_str(), v.second, v.first / v.second);
  }
  std::printf("dense faces %zu in %.2f s (%.0f faces/s)\n", total_dense, total_seconds,
              total_seconds > 0 ? total_dense / total_seconds : 0.0);
  std::printf("  curvature %.2f s (%.0f faces/s), mean shift and the rest %.2f s (%.0f faces/s)\n", total_curv,
              total_curv > 0 ? total_dense / total_curv : 0.0, total_ms, total_ms > 0 ? total_dense / total_ms : 0.0);
  return 0;
}
