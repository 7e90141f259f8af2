// Paper §4.2: planes on the Gauss sphere by the randomized Hough transform.
//
// Gauss points are the patches' unit normals. A sample is three distinct
// active points; the plane through them, (n, ρ) with ρ = n·p, is merged into
// an accumulator point when their normals are within merge_angle_deg and
// |Δρ| < merge_rho, as the paper's running weighted mean
// ((k n1 + n2)/(k+1), (k ρ1 + ρ2)/(k+1)). (n, ρ) and (−n, −ρ) are the same
// plane: samples are canonicalised to ρ >= 0 and, near ρ = 0, matched
// against both orientations. A plane is accepted as soon as more than
// accept_votes samples merged into one point.
//
// Look-up is by hashing: the accumulator is a hash grid over (n, ρ) with
// cells twice the merge tolerances, so a sample meets at most 16 cells.
//
// Sampling (cadseg, beyond the paper): uniform triples make the votes for
// k separate circles spread k ways, so finding them all costs O(k^2 * 1000)
// samples. Instead sampling runs in bursts: a seed patch is drawn uniformly
// among the active ones, and local_burst triples are drawn among the seed
// and the active patches within local_rings rings of it on the mesh (patch
// adjacency; patches with more than local_max_degree neighbours, i.e. big
// planes, are included but not expanded through; at most local_max_patches).
// The accumulator and the paper's acceptance test (more than accept_votes
// merged samples) are unchanged. A neighbourhood of fewer than min_points
// active patches gives single uniform samples instead (as with
// local_rings = 0, the paper's sampling). A plane accepted by votes that
// holds fewer than min_points active Gauss points (a few co-circular points
// sampled over and over) is discarded and its seed is not used for bursts
// again until the next plane; this cannot loop, since seeds run out.
//
#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <unordered_map>

#include "fit/covariance.h"
#include "sparse/internal.h"

namespace cadseg::sparse_detail {
namespace {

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

// Patches within `rings` rings of patch s (s excluded), at most max_count,
// in BFS order; patches with more than max_degree neighbours are not expanded.
std::vector<uint32_t> neighbourhood(const Patches& P, uint32_t s, uint32_t rings, uint32_t max_count,
                                    uint32_t max_degree, std::vector<uint32_t>& mark, uint32_t stamp) {
  std::vector<uint32_t> out, frontier{s}, next;
  mark[s] = stamp;
  for (uint32_t r = 0; r < rings && !frontier.empty() && out.size() < max_count; ++r) {
    next.clear();
    for (uint32_t a : frontier) {
      if (a != s && P.nbrs[a].size() > max_degree) continue;  // (dense-seeded patches never enter)
      for (uint32_t b : P.nbrs[a]) {
        if (b >= P.num_sparse || mark[b] == stamp) continue;
        mark[b] = stamp;
        out.push_back(b);
        next.push_back(b);
        if (out.size() >= max_count) break;
      }
      if (out.size() >= max_count) break;
    }
    frontier.swap(next);
  }
  return out;
}

}  // namespace

// Least-squares plane n·p = rho through points (unit normals).
bool fitGaussPlane(const std::vector<Vec3>& pts, Vec3& n, double& rho) {
  const fit::Covariance cv = fit::covariance(pts, true);
  const fit::Eigen3 es = fit::eigenSorted(cv);
  // Needs a spread in two directions (not a cluster or an arc too short).
  if (!(es.value[1] > 1e-6 * pts.size())) return false;
  n = normalized(es.vector[0]);
  rho = dot(n, cv.mean);
  return norm2(n) > 0 && std::isfinite(rho);
}

std::vector<GaussPlane> houghPlanes(const Patches& P, const SparseParams& prm, const PlaneSink& sink) {
  // Gauss points: the sparse-seeded patches only.
  const uint32_t N = uint32_t(P.num_sparse);
  std::vector<GaussPlane> planes;
  std::vector<uint32_t> act(N), pos(N);
  for (uint32_t i = 0; i < N; ++i) act[i] = i, pos[i] = i;
  auto deactivate = [&](uint32_t i) {
    const uint32_t at = pos[i];
    if (at == kNone) return;
    const uint32_t last = act.back();
    act[at] = last;
    pos[last] = at;
    act.pop_back();
    pos[i] = kNone;
  };
  std::mt19937_64 rng(prm.seed);
  auto below = [&](uint64_t n) { return mulhi64(rng(), n); };  // uniform-ish in [0, n)

  std::vector<std::vector<uint32_t>> nb_cache(prm.local_rings > 0 ? N : 0);
  std::vector<uint8_t> nb_done(N, 0);
  std::vector<uint32_t> mark(N, 0);
  uint32_t stamp = 0;
  std::vector<uint32_t> local;
  Accumulator acc(prm.merge_angle_deg, prm.merge_rho);
  const uint32_t min_pts = std::max<uint32_t>(prm.min_points, 3);
  std::vector<uint32_t> exhausted_list;

  // One sample from the point list `from` (size >= 3): three distinct
  // entries; returns the accumulator entry or -1 for a degenerate triple.
  auto sampleFrom = [&](const std::vector<uint32_t>& from) -> int32_t {
    const uint64_t n = from.size();
    const uint64_t a = below(n);
    uint64_t b = below(n - 1);
    if (b >= a) ++b;
    uint64_t c = below(n - 2);
    const uint64_t lo = std::min(a, b), hi = std::max(a, b);
    if (c >= lo) ++c;
    if (c >= hi) ++c;
    const Vec3 &p1 = P.normal[from[a]], &p2 = P.normal[from[b]], &p3 = P.normal[from[c]];
    const Vec3 cr = cross(p2 - p1, p3 - p1);
    const double cn = norm(cr);
    if (!(cn > 1e-12)) return -1;  // coincident or collinear Gauss points
    Vec3 n3 = cr / cn;
    double rho = dot(n3, p1);
    if (rho < 0) n3 = -n3, rho = -rho;
    return int32_t(acc.add(n3, rho));
  };
  auto onPlane = [&](const Vec3& n, double rho, std::vector<uint32_t>& pts) {
    uint32_t fresh = 0;
    pts.clear();
    for (uint32_t q = 0; q < N; ++q)
      if (std::fabs(dot(P.normal[q], n) - rho) < prm.on_plane_dist) {
        pts.push_back(q);
        if (pos[q] != kNone) ++fresh;
      }
    return fresh;
  };

  // Seeds for bursts: active patches whose neighbourhood holds at least
  // min_points active patches. Too small a neighbourhood stays too small
  // (points only leave), so such a seed is dropped for good; a seed whose
  // burst produced a discarded plane is dropped until the next plane.
  std::vector<uint32_t> seeds, spos(N, kNone);
  auto addSeed = [&](uint32_t q) {
    if (spos[q] != kNone) return;
    spos[q] = uint32_t(seeds.size());
    seeds.push_back(q);
  };
  auto dropSeed = [&](uint32_t q) {
    const uint32_t at = spos[q];
    if (at == kNone) return;
    const uint32_t last = seeds.back();
    seeds[at] = last;
    spos[last] = at;
    seeds.pop_back();
    spos[q] = kNone;
  };
  std::vector<uint8_t> dropped_for_good(N, 0);
  if (prm.local_rings > 0)
    for (uint32_t q = 0; q < N; ++q) addSeed(q);

  std::vector<uint32_t> pts;
  // Votes each accumulator entry gained in the current burst (zeroed
  // through the touched list).
  std::vector<uint32_t> gained, gained_touched;
  while (act.size() >= min_pts) {
    acc.clear();
    for (uint32_t q : exhausted_list)
      if (pos[q] != kNone && !dropped_for_good[q]) addSeed(q);
    exhausted_list.clear();
    int32_t accepted = -1;
    uint32_t fresh = 0;
    uint32_t s = 0;
    uint32_t cap = prm.max_samples_per_plane;
    while (s < cap && accepted < 0) {
      bool burst = false;
      uint32_t seed = kNone;
      while (!seeds.empty()) {
        seed = seeds[below(seeds.size())];
        if (!nb_done[seed]) {
          nb_cache[seed] =
              neighbourhood(P, seed, prm.local_rings, prm.local_max_patches, prm.local_max_degree, mark, ++stamp);
          nb_done[seed] = 1;
        }
        local.assign(1, seed);
        for (uint32_t b : nb_cache[seed])
          if (pos[b] != kNone) local.push_back(b);
        if (local.size() >= min_pts) {
          burst = true;
          break;
        }
        dropSeed(seed);
        dropped_for_good[seed] = 1;
      }
      // No seed left: what remains is scattered (planes, small pieces), and
      // uniform triples get a reduced cap.
      if (!burst && prm.local_rings > 0) cap = std::min(cap, std::max(s, prm.seedless_samples));
      const uint32_t count = burst ? std::max<uint32_t>(prm.local_burst, 1) : 1;
      // A burst whose leading accumulator point gained clearly more than a
      // random triple would (3x the mean per distinct triple, and at least
      // 5% of the burst) is repeated from the same neighbourhood, up to
      // local_focus times: the surface there is a circle worth finishing.
      const double triples = double(local.size()) * double(local.size() - 1) * double(local.size() - 2) / 6.0;
      const double focus_votes = std::max(0.05 * count, 3.0 * count / std::max(1.0, triples));
      for (uint32_t rep = 0; rep <= (burst ? prm.local_focus : 0) && accepted < 0 && s < cap; ++rep) {
        for (uint32_t e : gained_touched) gained[e] = 0;
        gained_touched.clear();
        uint32_t top = 0;
        bool stop = false;
        for (uint32_t b = 0; b < count && s < cap; ++b) {
          ++s;
          const int32_t e = sampleFrom(burst ? local : act);
          if (e < 0) continue;
          if (burst) {
            if (size_t(e) >= gained.size()) gained.resize(std::max<size_t>(2 * gained.size(), size_t(e) + 1), 0);
            if (gained[e] == 0) gained_touched.push_back(uint32_t(e));
            top = std::max(top, ++gained[e]);
          }
          if (acc.entries()[e].k <= prm.accept_votes) continue;
          const Acc& x = acc.entries()[e];
          fresh = onPlane(normalized(x.n), x.rho, pts);
          if (fresh >= min_pts) {
            accepted = e;
            break;
          }
          // A handful of co-circular points voted over and over: discard.
          acc.kill(uint32_t(e));
          if (burst) dropSeed(seed), exhausted_list.push_back(seed);
          stop = true;
          break;
        }
        if (stop || top < focus_votes) break;
      }
    }
    bool capped = false;
    if (accepted < 0) {
      // The cap: the point with the most votes, then the paper's stop rule.
      capped = true;
      uint32_t best_k = 0;
      for (size_t e = 0; e < acc.entries().size(); ++e)
        if (!acc.entries()[e].dead && acc.entries()[e].k > best_k) best_k = acc.entries()[e].k, accepted = int32_t(e);
      if (accepted < 0) break;  // nothing but degenerate samples
      const Acc& x = acc.entries()[accepted];
      fresh = onPlane(normalized(x.n), x.rho, pts);
    }
    if (fresh < min_pts) break;  // paper: the new plane holds fewer than six points
    GaussPlane g;
    g.n = normalized(acc.entries()[accepted].n);
    g.rho = acc.entries()[accepted].rho;
    if (prm.refine_plane) {
      // cadseg: least-squares plane through the active points near the
      // accepted one (twice, the second time in a band of a quarter width),
      // so that a circle accepted a little tilted still takes all its points.
      for (double band : {prm.on_plane_dist, 0.25 * prm.on_plane_dist}) {
        std::vector<Vec3> in;
        for (uint32_t q : pts)
          if (pos[q] != kNone && std::fabs(dot(P.normal[q], g.n) - g.rho) < band) in.push_back(P.normal[q]);
        Vec3 n2;
        double r2;
        if (in.size() < min_pts || !fitGaussPlane(in, n2, r2)) break;
        if (dot(n2, g.n) < 0) n2 = -n2, r2 = -r2;
        g.n = n2, g.rho = r2;
        onPlane(g.n, g.rho, pts);
      }
      if (g.rho < 0) g.n = -g.n, g.rho = -g.rho;
      fresh = onPlane(g.n, g.rho, pts);
      if (fresh < min_pts) break;
    }
    g.votes = acc.entries()[accepted].k;
    g.capped = capped;
    g.samples = s;
    g.points = pts;
    std::optional<std::vector<uint32_t>> out;
    if (sink) out = sink(g, uint32_t(planes.size()));
    for (uint32_t q : out ? *out : g.points)
      if (q < N) deactivate(q), dropSeed(q);
    planes.push_back(std::move(g));
  }
  return planes;
}

}  // namespace cadseg::sparse_detail
