// Internal (paper §4.2): the randomized Hough transform's accumulator on
// the Gauss sphere, a hash grid over (n, ρ) with cells twice the merge
// tolerances (hough.cpp describes the transform). Not public API.
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cadseg/vec.h"

namespace cadseg::sparse_detail {

struct Acc {
  Vec3 n;       // running mean of unit normals (not renormalised: the paper's formula)
  Vec3 u;       // normalized(n), kept with n (looked up on every sample)
  double rho = 0;
  uint32_t k = 0;
  uint64_t key = 0;
  bool dead = false;  // discarded (see the header)
};

// Hash map from a packed cell key to the entries in that cell: open
// addressing (linear probing, power-of-two size), entry lists reused across
// clear(). Only lookups and appends are needed; the order of entries within
// a cell does not matter (find() takes the earliest-created match).
class CellMap {
 public:
  CellMap() { rehash(1024); }
  void clear() {
    for (uint32_t slot : used_slots_) vals_[slot] = kEmpty;
    used_slots_.clear();
    std::fill(bits_.begin(), bits_.end(), 0);
    for (uint32_t i = 0; i < num_lists_; ++i) lists_[i].clear();
    num_lists_ = 0;
  }
  const std::vector<uint32_t>* find(uint64_t key) const {
    const size_t h = bit(key);
    if (!(bits_[h >> 6] >> (h & 63) & 1)) return nullptr;  // most probes: an empty cell
    for (size_t i = slot(key);; i = (i + 1) & mask_) {
      const uint32_t v = vals_[i];
      if (v == kEmpty) return nullptr;
      if (keys_[i] == key) return &lists_[v];
    }
  }
  // The list of `key`, created empty when absent.
  std::vector<uint32_t>& at(uint64_t key) {
    for (size_t i = slot(key);; i = (i + 1) & mask_) {
      const uint32_t v = vals_[i];
      if (v == kEmpty) {
        if (2 * (used_slots_.size() + 1) > keys_.size()) {
          rehash(2 * keys_.size());
          return at(key);
        }
        keys_[i] = key;
        vals_[i] = num_lists_;
        const size_t h = bit(key);
        bits_[h >> 6] |= uint64_t(1) << (h & 63);
        used_slots_.push_back(uint32_t(i));
        if (num_lists_ == lists_.size()) lists_.emplace_back();
        return lists_[num_lists_++];
      }
      if (keys_[i] == key) return lists_[v];
    }
  }

 private:
  static constexpr uint32_t kEmpty = 0xffffffffu;
  size_t slot(uint64_t key) const { return size_t((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  // A filter of which keys are present: 2^17 bits (16 KiB, cache-resident).
  static size_t bit(uint64_t key) { return size_t((key * 0xC2B2AE3D27D4EB4Full) >> (64 - 17)); }
  void rehash(size_t cap) {
    std::vector<uint64_t> ok = std::move(keys_);
    std::vector<uint32_t> ov = std::move(vals_);
    keys_.assign(cap, 0);
    vals_.assign(cap, kEmpty);
    mask_ = cap - 1;
    shift_ = 64 - uint32_t(std::countr_zero(cap));
    used_slots_.clear();
    for (size_t j = 0; j < ov.size(); ++j) {
      if (ov[j] == kEmpty) continue;
      size_t i = slot(ok[j]);
      while (vals_[i] != kEmpty) i = (i + 1) & mask_;
      keys_[i] = ok[j];
      vals_[i] = ov[j];
      used_slots_.push_back(uint32_t(i));
    }
  }
  std::vector<uint64_t> keys_;
  std::vector<uint32_t> vals_;
  std::vector<uint32_t> used_slots_;
  std::vector<uint64_t> bits_ = std::vector<uint64_t>((size_t(1) << 17) / 64, 0);
  std::vector<std::vector<uint32_t>> lists_;
  uint32_t num_lists_ = 0;
  size_t mask_ = 0;
  uint32_t shift_ = 64;
};

class Accumulator {
 public:
  Accumulator(double angle_deg, double merge_rho)
      : cos_tol_(std::cos(angle_deg * M_PI / 180.0)),
        chord_(2.0 * std::sin(angle_deg * M_PI / 360.0)),
        rho_tol_(merge_rho),
        cn_(2.0 * chord_),
        cr_(2.0 * merge_rho) {}

  void clear() {
    acc_.clear();
    grid_.clear();
  }
  const std::vector<Acc>& entries() const { return acc_; }
  void kill(uint32_t e) { acc_[e].dead = true; }

  // Adds a canonical sample; returns the entry's index.
  uint32_t add(const Vec3& n, double rho) {
    int32_t hit = find(n, rho);
    bool flipped = false;
    if (hit < 0 && rho < rho_tol_) {
      hit = find(-n, -rho);
      flipped = hit >= 0;
    }
    if (hit < 0) {
      Acc a;
      a.n = n;
      a.u = normalized(n);
      a.rho = rho;
      a.k = 1;
      a.key = key(n, rho);
      acc_.push_back(a);
      grid_.at(a.key).push_back(uint32_t(acc_.size() - 1));
      return uint32_t(acc_.size() - 1);
    }
    Acc& a = acc_[hit];
    const Vec3 n2 = flipped ? -n : n;
    const double r2 = flipped ? -rho : rho;
    const double k = double(a.k);
    a.n = (a.n * k + n2) / (k + 1);
    a.rho = (a.rho * k + r2) / (k + 1);
    a.k += 1;
    a.u = normalized(a.n);
    const uint64_t nk = key(a.u, a.rho);
    if (nk != a.key) {
      auto& v = grid_.at(a.key);
      v.erase(std::find(v.begin(), v.end(), uint32_t(hit)));
      auto& w = grid_.at(nk);  // kept in increasing entry order (see find)
      w.insert(std::lower_bound(w.begin(), w.end(), uint32_t(hit)), uint32_t(hit));
      a.key = nk;
    }
    return uint32_t(hit);
  }

 private:
  static int32_t cell(double x, double c) { return int32_t(std::floor(x / c)); }
  static uint64_t pack(int32_t a, int32_t b, int32_t c, int32_t d) {
    auto u = [](int32_t v) { return uint64_t(uint16_t(int16_t(v))); };
    return u(a) | (u(b) << 16) | (u(c) << 32) | (u(d) << 48);
  }
  uint64_t key(const Vec3& n, double rho) const {
    return pack(cell(n.x, cn_), cell(n.y, cn_), cell(n.z, cn_), cell(rho, cr_));
  }
  // Earliest-created entry matching (n, rho) within the tolerances, or -1.
  int32_t find(const Vec3& n, double rho) const {
    int32_t lo[4], hi[4];
    const double v[4] = {n.x, n.y, n.z, rho};
    for (int d = 0; d < 4; ++d) {
      const double t = d < 3 ? chord_ : rho_tol_, c = d < 3 ? cn_ : cr_;
      lo[d] = cell(v[d] - t, c);
      hi[d] = cell(v[d] + t, c);
    }
    int32_t best = -1;
    for (int32_t a = lo[0]; a <= hi[0]; ++a)
      for (int32_t b = lo[1]; b <= hi[1]; ++b)
        for (int32_t c = lo[2]; c <= hi[2]; ++c)
          for (int32_t d = lo[3]; d <= hi[3]; ++d) {
            const std::vector<uint32_t>* cell_entries = grid_.find(pack(a, b, c, d));
            if (!cell_entries) continue;
            // Entries in a cell are in increasing order: the first match
            // is the cell's earliest, and later ones cannot beat `best`.
            for (uint32_t e : *cell_entries) {
              if (best >= 0 && int32_t(e) >= best) break;
              const Acc& x = acc_[e];
              if (x.dead) continue;
              if (std::fabs(x.rho - rho) >= rho_tol_) continue;
              if (dot(x.u, n) <= cos_tol_) continue;
              best = int32_t(e);
              break;
            }
          }
    return best;
  }

  double cos_tol_, chord_, rho_tol_, cn_, cr_;
  std::vector<Acc> acc_;
  CellMap grid_;
};

}  // namespace cadseg::sparse_detail
