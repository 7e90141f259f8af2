// Beyond the paper (§4, recover_curved): curved surfaces the randomized
// Hough transform missed (noisy normals on an irregular tessellation
// scatter the triple planes beyond 1°): chains of patches left as planes,
// adjacent under the §4.3 angle and area rules, with their Gauss plane
// fitted by least squares, checked like a §4.3 group.
#include <algorithm>
#include <cmath>

#include "fit/subsample.h"
#include "mesh/union_find.h"
#include "sparse/run.h"

namespace cadseg::sparse_detail {

namespace {

// The width along unit axis a of a box with the given extent.
double widthAlong(const Vec3& extent, const Vec3& a) {
  return extent.x * std::abs(a.x) + extent.y * std::abs(a.y) + extent.z * std::abs(a.z);
}

}  // namespace

// A group from patches with their least-squares Gauss plane, checked like
// a §4.3 group; out holds it when the check keeps it (not registered).
bool SparseRun::testGroup(const std::vector<uint32_t>& members, uint32_t num_planes, CurvedGroup& out) {
  res_.recover_fitted += members.size();
  std::vector<Vec3> nrm;
  for (uint32_t q : members) nrm.push_back(P_.normal[q]);
  GaussPlane fake;
  if (!fitGaussPlane(nrm, fake.n, fake.rho, prm_.gauss_plane_min_spread)) return false;
  fake.points = members;
  current_ = &fake;
  out = CurvedGroup{members, num_planes, SurfaceType::Cylinder, {}};
  const bool kept = checkGroup(out) && out.patches.size() >= prm_.recover_min_patches;
  current_ = nullptr;
  return kept;
}

void SparseRun::registerGroup(CurvedGroup&& g) {
  for (uint32_t q : g.patches) curved_[q] = 1;
  ++res_.recovered;
  groups_.push_back(std::move(g));
}

bool SparseRun::tryGroup(const std::vector<uint32_t>& members, uint32_t num_planes) {
  CurvedGroup g;
  if (!testGroup(members, num_planes, g)) return false;
  registerGroup(std::move(g));
  return true;
}

// A cylinder's or cone's radius at the group (its first vertex's distance
// to the axis).
double SparseRun::localRadius(const CurvedGroup& g) const {
  return axisDistance(g.fit, mesh_.positions[mesh_.triangles[P_.faces[g.patches[0]][0]][0]]);
}

void SparseRun::spanAlong(uint32_t q, const Primitive& prim, double& lo, double& hi) const {
  for (uint32_t f : P_.faces[q])
    for (uint32_t w : mesh_.triangles[f]) {
      const double t = dot(mesh_.positions[w] - prim.point, prim.axis);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
}

// The group's span along its axis, in local radii.
double SparseRun::axialSpanInRadii(const CurvedGroup& g) const {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (uint32_t q : g.patches) spanAlong(q, g.fit, lo, hi);
  const double r = localRadius(g);
  return r > 0 ? (hi - lo) / r : HUGE_VAL;
}

// A seed that fitted a cylinder while short but not once long enough is a
// piece of a doubly curved surface: a sphere or a torus when one fits its
// vertices (the patches off it dropped, as checkGroup does), then grown
// over the patches on it (refitted while it grows).
bool SparseRun::tryBlend(const std::vector<uint32_t>& members, uint32_t num_planes, CurvedGroup& out) {
  res_.recover_fitted += members.size();
  std::vector<uint32_t> cur;
  for (SurfaceType type : {SurfaceType::Sphere, SurfaceType::Torus}) {
    auto fit = [&](const std::vector<Vec3>& p, const std::vector<Vec3>& n) {
      return type == SurfaceType::Sphere ? fitSphere(p) : fitTorus(p, n);
    };
    // As checkGroup: at most check_rounds fits, the patches off the
    // surface dropped each time; no surface when fewer than keep_share of
    // the patches stay on it.
    cur = members;
    std::optional<FitResult> f;
    bool clean = false;
    for (uint32_t round = 0; round < prm_.check_rounds && !clean; ++round) {
      std::vector<Vec3> pts, nrm;
      regionPoints(facesOf(cur), pts, nrm);
      if (pts.size() < prm_.min_fit_vertices) break;
      const double tol = typeTolerance(pts);  // the fit's RMS, as typeCurved's
      // As the cylinder and cone fits: on at most fit_max_points points (a
      // stride subsample), the RMS on all.
      if (pts.size() > prm_.fit_max_points) {
        std::vector<Vec3> sp, sn;
        fit::subsample(pts, nrm, prm_.fit_max_points, sp, sn);
        f = fit(sp, sn);
        if (f) f = evaluateFit(f->prim, pts);
      } else {
        f = fit(pts, nrm);
      }
      if (!f) break;
      std::vector<uint32_t> keep;
      for (uint32_t q : cur)
        if (relativeDeviation(P_.faces[q], f->prim) <= 1.0) keep.push_back(q);
      if (keep.size() == cur.size()) {
        clean = f->rms <= tol;
        break;
      }
      if (double(keep.size()) < prm_.keep_share * double(cur.size())) break;
      cur.swap(keep);
    }
    if (!clean || cur.size() < prm_.recover_min_patches) continue;
    out = CurvedGroup{cur, num_planes, type, f->prim};
    for (uint32_t round = 0; round < prm_.check_rounds && growGroup(out.patches, out.fit); ++round) {
      std::vector<Vec3> gp, gn;
      regionPoints(facesOf(out.patches), gp, gn);
      // A stride subsample bounds the refit on a large blend.
      const size_t stride = std::max<size_t>(1, gp.size() / prm_.blend_refit_points);
      std::vector<Vec3> sp, sn;
      for (size_t i = 0; i < gp.size(); i += stride) sp.push_back(gp[i]), sn.push_back(gn[i]);
      const auto g2 = fit(sp, sn);
      if (!g2) break;
      bool still = true;
      for (uint32_t q : out.patches)
        if (!(relativeDeviation(P_.faces[q], g2->prim) <= 1.0)) { still = false; break; }
      if (!still) break;
      out.fit = g2->prim;
    }
    return true;
  }
  return false;
}

// Several surfaces in one chain: grow from seeds of a few patches, largest
// patches first. After a failed seed set, its dense-seeded patches (the
// bulk of a blend's chain) seed no more (all of its patches when it failed
// grown to span its radii, with recover_drop_failed_span); failed attempts per chain are
// capped at max(recover_max_failed, chain size / recover_failed_share).
// Both bound the fits. A seed that takes all of its part of the chain, when
// that part already failed whole, is not fitted again (the part has only
// lost patches since, and no group was found) until failed seeds have taken
// recover_whole_retry_share of it out: without it each failed seed of a
// finely meshed freeform chain refitted the whole chain.
//
// A seed that fits is accepted only once it spans recover_seed_radii of
// its radius, or all of the chain it can reach: any smooth surface lies
// within the tolerance τ of a cylinder over a short enough piece (a torus
// of major radius R over a length sqrt(8 R τ)), and recover_seed_patches
// patches are a short piece on a finely meshed blend, where each triangle
// is a patch of its own. So the seed grows, breadth first, until it spans
// that many radii along the fitted axis (the direction a torus bends
// away in), and the longer seed must fit too; when it does not, it is
// tried as a sphere or torus (recover_blends, tryBlend).
void SparseRun::recoverChain(std::vector<uint32_t>& chain, uint32_t num_planes) {
  std::vector<uint32_t>&rem = rem_, &seen = seen_;
  uint32_t &rem_stamp = rem_stamp_, &seed_stamp = seed_stamp_;
  std::vector<uint32_t> order = chain;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return P_.area[a] > P_.area[b]; });
  ++rem_stamp;
  for (uint32_t q : chain) rem[q] = rem_stamp;
  size_t failed = 0;
  const size_t max_failed = std::max<size_t>(prm_.recover_max_failed, chain.size() / prm_.recover_failed_share);
  std::vector<uint32_t> set, sorted;
  for (uint32_t seed : order) {
    if (curved_[seed] || rem[seed] != rem_stamp) continue;
    set.assign(1, seed);
    ++seed_stamp;
    seen[seed] = seed_stamp;
    // Breadth first over the chain's free patches; `head` is the patch
    // whose neighbours are being taken (kept when a stop cuts it short).
    // With an axis set, lo / hi track the set's span along it.
    size_t head = 0;
    const Primitive* along = nullptr;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    auto extend = [&](uint32_t q) {
      if (along) spanAlong(q, *along, lo, hi);
    };
    auto take = [&](auto&& enough) {
      while (head < set.size() && !enough()) {
        bool stopped = false;
        for (uint32_t b : P_.nbrs[set[head]]) {
          if (rem[b] != rem_stamp || curved_[b] || seen[b] == seed_stamp) continue;
          seen[b] = seed_stamp;
          set.push_back(b);
          extend(b);
          if ((stopped = enough())) break;
        }
        if (!stopped) ++head;
      }
    };
    take([&] { return set.size() >= prm_.recover_seed_patches; });
    if (set.size() < prm_.recover_min_patches) continue;
    sorted.assign(set.begin(), set.end());
    std::sort(sorted.begin(), sorted.end());
    CurvedGroup g;
    bool kept = testGroup(sorted, num_planes, g);
    bool span_failed = false;  // the grown seed (not its whole part) fitted nothing
    const double k = prm_.recover_seed_radii;
    if (kept && k > 0 && head < set.size() && axialSpanInRadii(g) < k) {
      const double need = k * localRadius(g);
      // The seed's part of the chain failed whole, no group has been found
      // since, and failed seeds took out less than recover_whole_retry_share
      // of it: the part has only lost patches, so a seed it cannot hold
      // need along the seed's axis (its box is narrower there) would take
      // it all again; and a part taken whole is not fitted again.
      const uint32_t epoch = uint32_t(groups_.size()) + 1;
      const WholeFailure* failed_whole =
          whole_failed_[seed] ? &whole_failures_[whole_failed_[seed] - 1] : nullptr;
      if (failed_whole && failed_whole->epoch != epoch) failed_whole = nullptr;
      if (failed_whole && double(failed_whole->removed) >= prm_.recover_whole_retry_share * failed_whole->size)
        failed_whole = nullptr;
      if (failed_whole && need > widthAlong(failed_whole->extent, g.fit.axis) * (1 + 1e-9)) {
        kept = false;
      } else {
        const Primitive fit = g.fit;
        along = &fit;
        for (uint32_t q : set) extend(q);
        take([&] { return hi - lo >= need; });
        const bool whole = head >= set.size();
        if (whole && failed_whole) {
          kept = false;
        } else {
          sorted.assign(set.begin(), set.end());
          std::sort(sorted.begin(), sorted.end());
          // The longer seed must fit, and still span the radii (unless it
          // is all the chain could give).
          kept = testGroup(sorted, num_planes, g) && (whole || axialSpanInRadii(g) >= k);
          if (!kept && prm_.recover_blends) kept = tryBlend(sorted, num_planes, g);
          span_failed = !kept && !whole;
          if (!kept && whole) {
            const Bounds b = bounds(mesh_, facesOf(sorted));
            whole_failures_.push_back({epoch, b.extent(), uint32_t(set.size()), 0});
            for (uint32_t q : set) whole_failed_[q] = uint32_t(whole_failures_.size());
          }
        }
      }
    }
    if (kept) {
      registerGroup(std::move(g));
    } else {
      const bool drop_all = span_failed && prm_.recover_drop_failed_span;
      for (uint32_t q : set)
        if (drop_all || q >= P_.num_sparse || q == seed) {
          if (rem[q] && whole_failed_[q]) ++whole_failures_[whole_failed_[q] - 1].removed;
          rem[q] = 0;
        }
      if (++failed > max_failed) break;
    }
  }
}

void SparseRun::recoverCurved(uint32_t num_planes) {
  const double cos_angle = std::cos(prm_.alpha_angle_deg * M_PI / 180.0);
  UnionFind dsu(P_.size());
  for (uint32_t a = 0; a < P_.size(); ++a) {
    if (curved_[a]) continue;
    for (uint32_t b : P_.nbrs[a]) {
      if (b <= a || curved_[b]) continue;
      const double ratio = std::max(P_.area[a], P_.area[b]) / std::max(std::min(P_.area[a], P_.area[b]), 1e-300);
      if (dot(P_.normal[a], P_.normal[b]) > cos_angle && dot(P_.normal[a], P_.normal[b]) < prm_.alpha_p &&
          ratio < prm_.alpha_area)
        dsu.unite(a, b);
    }
  }
  check_axis_ = false;
  rem_.assign(P_.size(), 0);
  seen_.assign(P_.size(), 0);
  whole_failed_.assign(P_.size(), 0);
  whole_failures_.clear();
  std::vector<std::vector<uint32_t>> comp(P_.size());
  for (uint32_t q = 0; q < P_.size(); ++q)
    if (!curved_[q]) comp[dsu.find(q)].push_back(q);
  for (uint32_t r = 0; r < P_.size(); ++r) {
    if (comp[r].size() < prm_.recover_min_patches) continue;
    std::erase_if(comp[r], [&](uint32_t q) { return curved_[q] != 0; });
    if (comp[r].size() < prm_.recover_min_patches) continue;
    if (tryGroup(comp[r], num_planes)) continue;
    recoverChain(comp[r], num_planes);
  }
}

}  // namespace cadseg::sparse_detail
