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
#include <cmath>
#include <random>

#include "cadseg/progress.h"
#include "fit/covariance.h"
#include "sparse/accumulator.h"
#include "sparse/internal.h"

namespace cadseg::sparse_detail {
namespace {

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
bool fitGaussPlane(const std::vector<Vec3>& pts, Vec3& n, double& rho, double min_spread) {
  const fit::Covariance cv = fit::covariance(pts, true);
  const fit::Eigen3 es = fit::eigenSorted(cv);
  // Needs a spread in two directions (not a cluster or an arc too short).
  if (!(es.value[1] > min_spread * pts.size())) return false;
  n = normalized(es.vector[0]);
  rho = dot(n, cv.mean);
  return norm2(n) > 0 && std::isfinite(rho);
}

namespace {

// One run of the transform: the active Gauss points, the burst seeds and
// the accumulator of the plane being sought.
class Hough {
 public:
  Hough(const Patches& P, const SparseParams& prm)
      : P_(P), prm_(prm), N_(uint32_t(P.num_sparse)), act_(N_), pos_(N_), rng_(prm.seed),
        nb_cache_(prm.local_rings > 0 ? N_ : 0), nb_done_(N_, 0), mark_(N_, 0),
        acc_(prm.merge_angle_deg, prm.merge_rho), min_pts_(std::max<uint32_t>(prm.min_points, 3)),
        spos_(N_, kNone), dropped_for_good_(N_, 0) {
    for (uint32_t i = 0; i < N_; ++i) act_[i] = i, pos_[i] = i;
    if (prm.local_rings > 0)
      for (uint32_t q = 0; q < N_; ++q) addSeed(q);
  }
  std::vector<GaussPlane> run(const PlaneSink& sink);

 private:
  uint64_t below(uint64_t n) { return mulhi64(rng_(), n); }  // uniform-ish in [0, n)
  void deactivate(uint32_t i) { removeFrom(act_, pos_, i); }
  void addSeed(uint32_t q) {
    if (spos_[q] != kNone) return;
    spos_[q] = uint32_t(seeds_.size());
    seeds_.push_back(q);
  }
  void dropSeed(uint32_t q) { removeFrom(seeds_, spos_, q); }
  // Swap-remove of i from list (pos: its index there, kNone when absent).
  static void removeFrom(std::vector<uint32_t>& list, std::vector<uint32_t>& pos, uint32_t i) {
    const uint32_t at = pos[i];
    if (at == kNone) return;
    const uint32_t last = list.back();
    list[at] = last;
    pos[last] = at;
    list.pop_back();
    pos[i] = kNone;
  }
  int32_t sampleFrom(const std::vector<uint32_t>& from);
  uint32_t onPlane(const Vec3& n, double rho, std::vector<uint32_t>& pts) const;
  bool nextBurst(uint32_t& seed);
  int32_t sample(uint32_t& s, uint32_t& cap, uint32_t& fresh);
  bool refine(GaussPlane& g, uint32_t& fresh);

  const Patches& P_;
  const SparseParams& prm_;
  const uint32_t N_;  // Gauss points: the sparse-seeded patches only
  std::vector<uint32_t> act_, pos_;
  std::mt19937_64 rng_;
  std::vector<std::vector<uint32_t>> nb_cache_;
  std::vector<uint8_t> nb_done_;
  std::vector<uint32_t> mark_;
  uint32_t stamp_ = 0;
  std::vector<uint32_t> local_;
  Accumulator acc_;
  const uint32_t min_pts_;
  std::vector<uint32_t> exhausted_list_;
  // Seeds for bursts: active patches whose neighbourhood holds at least
  // min_points active patches. Too small a neighbourhood stays too small
  // (points only leave), so such a seed is dropped for good; a seed whose
  // burst produced a discarded plane is dropped until the next plane.
  std::vector<uint32_t> seeds_, spos_;
  std::vector<uint8_t> dropped_for_good_;
  std::vector<uint32_t> pts_;
  // Votes each accumulator entry gained in the current burst (zeroed
  // through the touched list).
  std::vector<uint32_t> gained_, gained_touched_;
};

// One sample from the point list `from` (size >= 3): three distinct
// entries; returns the accumulator entry or -1 for a degenerate triple.
int32_t Hough::sampleFrom(const std::vector<uint32_t>& from) {
  const uint64_t n = from.size();
  const uint64_t a = below(n);
  uint64_t b = below(n - 1);
  if (b >= a) ++b;
  uint64_t c = below(n - 2);
  const uint64_t lo = std::min(a, b), hi = std::max(a, b);
  if (c >= lo) ++c;
  if (c >= hi) ++c;
  const Vec3 &p1 = P_.normal[from[a]], &p2 = P_.normal[from[b]], &p3 = P_.normal[from[c]];
  const Vec3 cr = cross(p2 - p1, p3 - p1);
  const double cn = norm(cr);
  if (!(cn > 1e-12)) return -1;  // coincident or collinear Gauss points
  Vec3 n3 = cr / cn;
  double rho = dot(n3, p1);
  if (rho < 0) n3 = -n3, rho = -rho;
  return int32_t(acc_.add(n3, rho));
}

// The Gauss points within on_plane_dist of (n, rho) into pts; returns how
// many of them are active.
uint32_t Hough::onPlane(const Vec3& n, double rho, std::vector<uint32_t>& pts) const {
  uint32_t fresh = 0;
  pts.clear();
  for (uint32_t q = 0; q < N_; ++q)
    if (std::fabs(dot(P_.normal[q], n) - rho) < prm_.on_plane_dist) {
      pts.push_back(q);
      if (pos_[q] != kNone) ++fresh;
    }
  return fresh;
}

// Draws a burst seed whose active neighbourhood (into local_) holds at
// least min_pts points; false when no seed is left.
bool Hough::nextBurst(uint32_t& seed) {
  while (!seeds_.empty()) {
    seed = seeds_[below(seeds_.size())];
    if (!nb_done_[seed]) {
      nb_cache_[seed] =
          neighbourhood(P_, seed, prm_.local_rings, prm_.local_max_patches, prm_.local_max_degree, mark_, ++stamp_);
      nb_done_[seed] = 1;
    }
    local_.assign(1, seed);
    for (uint32_t b : nb_cache_[seed])
      if (pos_[b] != kNone) local_.push_back(b);
    if (local_.size() >= min_pts_) return true;
    dropSeed(seed);
    dropped_for_good_[seed] = 1;
  }
  return false;
}

// Samples (bursts, else uniform triples) until an accumulator point has
// more than accept_votes votes and holds min_pts active points, or s
// reaches cap; returns that point (-1: none), its active points in fresh.
int32_t Hough::sample(uint32_t& s, uint32_t& cap, uint32_t& fresh) {
  int32_t accepted = -1;
  while (s < cap && accepted < 0) {
    uint32_t seed = kNone;
    const bool burst = nextBurst(seed);
    // No seed left: what remains is scattered (planes, small pieces), and
    // uniform triples get a reduced cap.
    if (!burst && prm_.local_rings > 0) cap = std::min(cap, std::max(s, prm_.seedless_samples));
    const uint32_t count = burst ? std::max<uint32_t>(prm_.local_burst, 1) : 1;
    // A burst whose leading accumulator point gained clearly more than a
    // random triple would (focus_gain times the mean per distinct triple,
    // and at least focus_min_share of the burst) is repeated from the same
    // neighbourhood, up to local_focus times: the surface there is a
    // circle worth finishing.
    const double triples = double(local_.size()) * double(local_.size() - 1) * double(local_.size() - 2) / 6.0;
    const double focus_votes =
        std::max(prm_.focus_min_share * count, prm_.focus_gain * count / std::max(1.0, triples));
    for (uint32_t rep = 0; rep <= (burst ? prm_.local_focus : 0) && accepted < 0 && s < cap; ++rep) {
      for (uint32_t e : gained_touched_) gained_[e] = 0;
      gained_touched_.clear();
      uint32_t top = 0;
      bool stop = false;
      for (uint32_t b = 0; b < count && s < cap; ++b) {
        ++s;
        const int32_t e = sampleFrom(burst ? local_ : act_);
        if (e < 0) continue;
        if (burst) {
          if (size_t(e) >= gained_.size()) gained_.resize(std::max<size_t>(2 * gained_.size(), size_t(e) + 1), 0);
          if (gained_[e] == 0) gained_touched_.push_back(uint32_t(e));
          top = std::max(top, ++gained_[e]);
        }
        if (acc_.entries()[e].k <= prm_.accept_votes) continue;
        const Acc& x = acc_.entries()[e];
        fresh = onPlane(normalized(x.n), x.rho, pts_);
        if (fresh >= min_pts_) {
          accepted = e;
          break;
        }
        // A handful of co-circular points voted over and over: discard.
        acc_.kill(uint32_t(e));
        if (burst) dropSeed(seed), exhausted_list_.push_back(seed);
        stop = true;
        break;
      }
      if (stop || top < focus_votes) break;
    }
  }
  return accepted;
}

// cadseg (refine_plane): least-squares plane through the active points
// near the accepted one (twice, the second time in a band of refine_band
// times the width), so that a circle accepted a little tilted still takes
// all its points. False when it then holds fewer than min_pts.
bool Hough::refine(GaussPlane& g, uint32_t& fresh) {
  for (double band : {prm_.on_plane_dist, prm_.refine_band * prm_.on_plane_dist}) {
    std::vector<Vec3> in;
    for (uint32_t q : pts_)
      if (pos_[q] != kNone && std::fabs(dot(P_.normal[q], g.n) - g.rho) < band) in.push_back(P_.normal[q]);
    Vec3 n2;
    double r2;
    if (in.size() < min_pts_ || !fitGaussPlane(in, n2, r2, prm_.gauss_plane_min_spread)) break;
    if (dot(n2, g.n) < 0) n2 = -n2, r2 = -r2;
    g.n = n2, g.rho = r2;
    onPlane(g.n, g.rho, pts_);
  }
  if (g.rho < 0) g.n = -g.n, g.rho = -g.rho;
  fresh = onPlane(g.n, g.rho, pts_);
  return fresh >= min_pts_;
}

std::vector<GaussPlane> Hough::run(const PlaneSink& sink) {
  std::vector<GaussPlane> planes;
  while (act_.size() >= min_pts_) {
    if (prm_.monitor) prm_.monitor->at("sparse", 1.0 - double(act_.size()) / double(N_));  // may throw Cancelled
    acc_.clear();
    for (uint32_t q : exhausted_list_)
      if (pos_[q] != kNone && !dropped_for_good_[q]) addSeed(q);
    exhausted_list_.clear();
    uint32_t fresh = 0, s = 0, cap = prm_.max_samples_per_plane;
    int32_t accepted = sample(s, cap, fresh);
    bool capped = false;
    if (accepted < 0) {
      // The cap: the point with the most votes, then the paper's stop rule.
      capped = true;
      uint32_t best_k = 0;
      for (size_t e = 0; e < acc_.entries().size(); ++e)
        if (!acc_.entries()[e].dead && acc_.entries()[e].k > best_k)
          best_k = acc_.entries()[e].k, accepted = int32_t(e);
      if (accepted < 0) break;  // nothing but degenerate samples
      const Acc& x = acc_.entries()[accepted];
      fresh = onPlane(normalized(x.n), x.rho, pts_);
    }
    if (fresh < min_pts_) break;  // paper: the new plane holds fewer than six points
    GaussPlane g;
    g.n = normalized(acc_.entries()[accepted].n);
    g.rho = acc_.entries()[accepted].rho;
    if (prm_.refine_plane && !refine(g, fresh)) break;
    g.votes = acc_.entries()[accepted].k;
    g.capped = capped;
    g.samples = s;
    g.points = pts_;
    std::optional<std::vector<uint32_t>> out;
    if (sink) out = sink(g, uint32_t(planes.size()));
    for (uint32_t q : out ? *out : g.points)
      if (q < N_) deactivate(q), dropSeed(q);
    planes.push_back(std::move(g));
  }
  return planes;
}

}  // namespace

std::vector<GaussPlane> houghPlanes(const Patches& P, const SparseParams& prm, const PlaneSink& sink) {
  return Hough(P, prm).run(sink);
}

}  // namespace cadseg::sparse_detail
