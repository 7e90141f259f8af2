// Measures paper §4 (sparse segmentation) on ../shared/data folders: for
// every GT segment of type plane, cylinder or cone, its best IoU (by area)
// with any predicted region; averaged per model and pooled per folder.
//
// The dense mask comes from the ground truth (sphere, torus and freeform
// faces dense), so that §4 is measured on its own; each connected group of
// dense faces that §4 does not claim is one freeform region.
//
// Usage: sparse_quality [--paper] [--verbose] [--seed N] [FOLDER...]
//   (default folders: real synth genuine under CADSEG_SHARED_DIR/data)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/io.h"
#include "cadseg/sparse.h"
#include "cadseg/weld.h"

using namespace cadseg;
namespace fs = std::filesystem;

namespace {

struct Gt {
  std::vector<int64_t> id;
  std::vector<std::string> type;
};

Gt readGt(const std::string& path) {
  Gt g;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    int64_t id;
    std::string t;
    ss >> id >> t;
    g.id.push_back(id);
    g.type.push_back(t);
  }
  return g;
}

bool analytic(const std::string& t) { return t == "plane" || t == "cylinder" || t == "cone"; }

}  // namespace

int main(int argc, char** argv) {
  bool paper = false, verbose = false;
  uint64_t seed = 1;
  std::vector<std::string> folders;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--paper")) paper = true;
    else if (!std::strcmp(argv[i], "--verbose")) verbose = true;
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) seed = std::stoull(argv[++i]);
    else folders.push_back(argv[i]);
  }
  if (folders.empty())
    for (const char* f : {"real", "synth", "genuine"}) folders.push_back(std::string(CADSEG_SHARED_DIR) + "/data/" + f);
  SparseParams prm;
  prm.seed = seed;
  if (paper) {
    prm.local_rings = 0;
    prm.type_by_fit = prm.verify_curved = prm.merge_coplanar = prm.grow_regions = prm.release_unclaimed =
        prm.refine_plane = false;
  }
  for (const std::string& folder : folders) {
    std::vector<fs::path> stls;
    if (!fs::is_directory(folder)) continue;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".stl" && fs::exists(fs::path(e.path()).replace_extension(".gt.txt")))
        stls.push_back(e.path());
    std::sort(stls.begin(), stls.end());
    double pooled = 0, total_ms = 0;
    size_t pooled_n = 0;
    std::map<std::string, std::pair<double, size_t>> by_type;
    for (const fs::path& stl : stls) {
      const std::string name = stl.stem().string();
      const Gt gt = readGt(fs::path(stl).replace_extension(".gt.txt").string());
      const Mesh mesh = normalized(weld(readMesh(stl.string()).mesh).mesh);
      const size_t F = mesh.numFaces();
      if (gt.id.size() != F) {
        std::printf("%s: gt has %zu lines for %zu triangles, skipped\n", name.c_str(), gt.id.size(), F);
        continue;
      }
      const Adjacency adj = buildAdjacency(mesh);
      std::vector<uint8_t> dense(F);
      for (size_t f = 0; f < F; ++f) dense[f] = !analytic(gt.type[f]);
      const auto t0 = std::chrono::steady_clock::now();
      const SparseResult r = segmentSparse(mesh, adj, dense, prm);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      total_ms += ms;
      // Prediction: regions, then one freeform region per connected group
      // of faces in none.
      std::vector<int32_t> pred = r.region_of_face;
      std::vector<std::string> ptype(r.regions.size());
      for (size_t i = 0; i < r.regions.size(); ++i) ptype[i] = toString(r.regions[i].type);
      {
        std::vector<int32_t> key(F), label;
        for (size_t f = 0; f < F; ++f) key[f] = pred[f] < 0 ? 0 : -1;
        const uint32_t n = labelComponents(mesh, adj, key, label);
        const int32_t base = int32_t(r.regions.size());
        for (size_t f = 0; f < F; ++f)
          if (pred[f] < 0 && label[f] >= 0) pred[f] = base + label[f];
        for (uint32_t i = 0; i < n; ++i) ptype.push_back("freeform");
      }
      const std::vector<double> area = faceAreas(mesh);
      std::map<int64_t, double> ga;
      std::map<int32_t, double> pa;
      std::map<std::pair<int64_t, int32_t>, double> inter;
      std::map<int64_t, std::string> gtype;
      for (size_t f = 0; f < F; ++f) {
        ga[gt.id[f]] += area[f];
        pa[pred[f]] += area[f];
        inter[{gt.id[f], pred[f]}] += area[f];
        gtype[gt.id[f]] = gt.type[f];
      }
      std::map<int64_t, std::pair<double, int32_t>> best;
      for (auto& [k, a] : inter) {
        if (k.second < 0) continue;
        const double iou = a / (ga[k.first] + pa[k.second] - a);
        if (iou > best[k.first].first) best[k.first] = {iou, k.second};
      }
      double s = 0;
      size_t n = 0;
      std::vector<std::tuple<double, int64_t>> weak;
      for (auto& [g, a] : ga) {
        if (!analytic(gtype[g])) continue;
        s += best[g].first;
        ++n;
        by_type[gtype[g]].first += best[g].first;
        by_type[gtype[g]].second += 1;
        if (best[g].first < 0.9) weak.push_back({best[g].first, g});
      }
      pooled += s;
      pooled_n += n;
      size_t nc = 0, nk = 0, np = 0;
      for (const Region& g : r.regions)
        nc += g.type == SurfaceType::Cylinder, nk += g.type == SurfaceType::Cone, np += g.type == SurfaceType::Plane;
      std::printf("%-55s F=%6zu segs=%4zu iou=%.4f  regions p/c/k=%zu/%zu/%zu patches=%zu circles=%zu capped=%zu  %.1f ms\n",
                  name.c_str(), F, n, n ? s / n : 1.0, np, nc, nk, r.initial_patches, r.hough_planes, r.hough_capped, ms);
      if (verbose) {
        std::sort(weak.begin(), weak.end());
        for (size_t i = 0; i < weak.size() && i < 8; ++i) {
          const auto [iou, g] = weak[i];
          const int32_t pr = best[g].second;
          std::printf("    weak gt %lld %s area %.3g%% iou %.3f best region %d (%s)\n", (long long)g, gtype[g].c_str(),
                      100 * ga[g] / std::max(1e-300, [&] { double t = 0; for (auto& [k, v] : ga) t += v; return t; }()),
                      iou, pr, pr >= 0 && size_t(pr) < ptype.size() ? ptype[pr].c_str() : "-");
          // Where the segment's faces went, and what the best region holds.
          std::map<int32_t, int> to;
          std::map<int64_t, int> from;
          size_t nf = 0, nd = 0;
          for (size_t f = 0; f < F; ++f) {
            if (gt.id[f] == g) ++to[pred[f]], ++nf, nd += dense[f] ? 0 : 1;
            if (pred[f] == pr) ++from[gt.id[f]];
          }
          std::string a = "      faces " + std::to_string(nf) + " -> ";
          for (auto& [k, v] : to) a += std::to_string(k) + ":" + std::to_string(v) + "(" + (k >= 0 ? ptype[k] : "-") + ") ";
          a += "| region holds ";
          for (auto& [k, v] : from) a += std::to_string(k) + ":" + std::to_string(v) + "(" + gtype[k] + ") ";
          std::printf("%s\n", a.substr(0, 400).c_str());
        }
      }
    }
    std::printf("== %s: %zu models, pooled best IoU over %zu plane/cylinder/cone segments = %.4f; total %.0f ms\n",
                folder.c_str(), stls.size(), pooled_n, pooled_n ? pooled / pooled_n : 1.0, total_ms);
    for (auto& [t, v] : by_type) std::printf("   %s: %zu segments, mean best IoU %.4f\n", t.c_str(), v.second, v.first / v.second);
  }
  return 0;
}
