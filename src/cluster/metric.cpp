// Paper §3: the metric m = s_a * t_l (triangle area times longest/shortest
// edge ratio) per face of the scaled mesh, its log, and the faces sorted by
// it (split_rules.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "cadseg/face_metrics.h"
#include "cadseg/split.h"
#include "cluster/split_rules.h"

namespace cadseg {

namespace detail {

// The metric from the face table: area (faceArea's) times longest over
// shortest edge, the edges picked on squared lengths (sqrt is monotone:
// the same two lengths).
void logMetricFromMetrics(const FaceMetrics& fm, std::vector<double>& log_m, std::vector<uint32_t>* degenerate) {
  const size_t nf = fm.size();
  log_m.resize(nf);
  if (degenerate) degenerate->clear();
  for (size_t f = 0; f < nf; ++f) {
    const auto q = fm.edge2(f);
    const double qmin = std::min({q[0], q[1], q[2]}), qmax = std::max({q[0], q[1], q[2]});
    const double ar = fm.area[f];
    double lm = kDegenerateLogM;
    if (qmin > 0 && ar > 0) {
      lm = std::log(ar) + std::log(std::sqrt(qmax) / std::sqrt(qmin));
      if (!std::isfinite(lm)) lm = kDegenerateLogM;  // non-finite input coordinates
    }
    if (lm == kDegenerateLogM && degenerate) degenerate->push_back(static_cast<uint32_t>(f));
    log_m[f] = lm;
  }
}

void logMetricAndArea(const Mesh& scaled, std::vector<double>& log_m, std::vector<double>* area,
                      std::vector<uint32_t>* degenerate) {
  FaceMetrics fm = faceMetrics(scaled);
  logMetricFromMetrics(fm, log_m, degenerate);
  if (area) *area = std::move(fm.area);
}

// Stable LSD radix sort of (key, face) on 11-bit digits of the 64-bit
// order-preserving image of the double; digits equal on all faces are
// skipped. Faces enter in id order, so equal values stay in id order.
std::vector<uint32_t> sortByLogM(const std::vector<double>& log_m, const std::vector<uint8_t>* left_out) {
  struct KV {
    uint64_t key;
    uint32_t face;
  };
  std::vector<KV> a, b;
  a.reserve(log_m.size());
  for (size_t f = 0; f < log_m.size(); ++f) {
    if (left_out && (*left_out)[f]) continue;
    const double x = log_m[f] + 0.0;  // -0 as +0, as the comparison sees them
    uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    u = (u >> 63) ? ~u : (u | (uint64_t{1} << 63));
    a.push_back({u, static_cast<uint32_t>(f)});
  }
  const size_t n = a.size();
  constexpr int kBits = 11, kPasses = 6;
  constexpr size_t kBuckets = size_t{1} << kBits;
  std::vector<uint32_t> hist(kPasses * kBuckets, 0);
  for (const KV& e : a)
    for (int p = 0; p < kPasses; ++p) ++hist[p * kBuckets + ((e.key >> (p * kBits)) & (kBuckets - 1))];
  b.resize(n);
  for (int p = 0; p < kPasses; ++p) {
    uint32_t* h = &hist[p * kBuckets];
    const uint32_t first = static_cast<uint32_t>(n ? (a[0].key >> (p * kBits)) & (kBuckets - 1) : 0);
    if (h[first] == n) continue;  // one digit value: order unchanged
    uint32_t sum = 0;
    for (size_t k = 0; k < kBuckets; ++k) {
      const uint32_t c = h[k];
      h[k] = sum;
      sum += c;
    }
    for (const KV& e : a) b[h[(e.key >> (p * kBits)) & (kBuckets - 1)]++] = e;
    a.swap(b);
  }
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = a[i].face;
  return order;
}

}  // namespace detail

std::vector<double> logMetric(const Mesh& scaled, std::vector<uint32_t>* degenerate) {
  std::vector<double> out;
  detail::logMetricAndArea(scaled, out, nullptr, degenerate);
  return out;
}

}  // namespace cadseg
