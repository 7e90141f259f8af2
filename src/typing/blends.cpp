// Blend growing in freeform regions (beyond the paper): adjacent blends of
// one curvature (tori meeting tori, a sphere beside them) form one
// mean-shift group that no single primitive fits. Seeds in face order: a
// seed's rings (blend_seed_rings) fitted as a sphere, else a torus, to CAD
// precision (RMS at most row_fit_rel_tol x their size); the primitive grows
// over adjacent faces whose vertices lie on it (max_dev_factor x the same
// tolerance of the grown part's size) and whose normals agree
// (curved_normal_deg), is refitted and grown once more. Kept with at least
// blend_min_faces faces. Each face seeds at most once;
// max(blend_max_failures, blend_failure_share x faces) failures in a row
// end it.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "fit/covariance.h"
#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

namespace {

// Developable rings (planes, cylinder and cone strips: their normals lie on
// one circle of the Gauss sphere): the normal covariance's smallest
// eigenvalue is at most ratio times its largest.
bool developable(const FaceMetrics& fm, const std::vector<uint32_t>& faces, double ratio) {
  const fit::Covariance c = fit::covariance(fm.normal, faces, true);
  return fit::onOneGaussCircle(fit::eigenvaluesSorted(c, fit::EigenMethod::ClosedForm), ratio, 2);
}

// The search in one region; faces are addressed by their index in it.
class Grower {
 public:
  Grower(const Context& cx, const std::vector<uint32_t>& faces)
      : cx_(cx), p_(cx.p), faces_(faces), n_(uint32_t(faces.size())), owner_(n_, -1), tried_(n_, 0), stamp_(n_, kNone) {
    loc_.reserve(faces.size());
    for (uint32_t i = 0; i < n_; ++i) loc_.emplace(faces[i], i);
  }

  Pieces run() {
    uint32_t failures = 0;
    const double share = std::clamp(p_.blend_failure_share, 0.0, 1.0);  // NaN: rejected by the pipeline
    const uint32_t max_failures = std::max(p_.blend_max_failures, static_cast<uint32_t>(share * n_));
    for (uint32_t seed = 0; seed < n_ && failures < max_failures; ++seed) {
      if (owner_[seed] >= 0 || tried_[seed]) continue;
      const std::vector<uint32_t> ring = seedRing(seed);
      std::vector<uint32_t> ring_faces;
      for (uint32_t i : ring) ring_faces.push_back(faces_[i]);
      // Developable rings seed no sphere or torus; skipped without a fit
      // and without counting as a failure.
      if (developable(cx_.fm, ring_faces, p_.blend_developable_ratio)) {
        tried_[seed] = 1;
        continue;
      }
      // A failed seed seeds no more; its ring's faces still may (a ring
      // that strays onto a neighbouring surface fails for the whole ring).
      if (!growFrom(ring, ring_faces)) {
        tried_[seed] = 1;
        ++failures;
        continue;
      }
      failures = 0;
    }
    if (grown_.empty()) return {};
    addLeftovers();
    return std::move(grown_);
  }

 private:
  template <class Fn>
  void nbrs(uint32_t i, Fn&& fn) {
    cx_.adj.forEachNeighbour(faces_[i], [&](uint32_t g, uint32_t, uint32_t) {
      const auto it = loc_.find(g);
      if (it != loc_.end() && owner_[it->second] < 0) fn(it->second);
    });
  }
  double tight(double size) const { return exactTolerance(p_, size); }
  bool fitsTight(const std::optional<FitResult>& f, double size) const {
    if (!f || !std::isfinite(f->rms) || f->rms > tight(size) || f->max_dev > p_.max_dev_factor * tight(size))
      return false;
    // A huge sphere or torus fits any gentle patch: blends are smaller than the part.
    const Primitive& q = f->prim;
    if (q.type == SurfaceType::Sphere) return q.radius <= p_.blend_max_sphere_radius;
    return std::abs(q.radius) <= p_.blend_max_torus_radius && q.radius2 <= p_.blend_max_torus_radius;
  }
  bool onSurface(uint32_t i, const Primitive& pr, double tol) const {
    const uint32_t f = faces_[i];
    for (uint32_t v : cx_.m.triangles[f])
      if (distanceTo(pr, cx_.m.positions[v]) > tol) return false;
    return faceNormalDeg(cx_.fm, f, pr) <= p_.curved_normal_deg;
  }
  // The seed and blend_seed_rings rings of unowned faces around it.
  std::vector<uint32_t> seedRing(uint32_t seed) {
    std::vector<uint32_t> ring{seed}, cur{seed}, next;
    stamp_[seed] = seed;
    for (uint32_t k = 0; k < p_.blend_seed_rings; ++k) {
      next.clear();
      for (uint32_t i : cur)
        nbrs(i, [&](uint32_t j) {
          if (stamp_[j] == seed) return;
          stamp_[j] = seed;
          next.push_back(j);
          ring.push_back(j);
        });
      cur.swap(next);
    }
    return ring;
  }
  // Grows members over unowned faces on pr (first call: from the ring's faces on it).
  void grow(std::vector<uint32_t>& members, const std::vector<uint32_t>& ring, int32_t gid, const Primitive& pr,
            double tol) {
    std::vector<uint32_t> queue = members;
    if (members.empty())
      for (uint32_t i : ring)
        if (onSurface(i, pr, tol)) {
          owner_[i] = gid;
          members.push_back(i);
          queue.push_back(i);
        }
    for (size_t q = 0; q < queue.size(); ++q)
      nbrs(queue[q], [&](uint32_t j) {
        if (owner_[j] >= 0 || !onSurface(j, pr, tol)) return;
        owner_[j] = gid;
        members.push_back(j);
        queue.push_back(j);
      });
  }
  // Fits the ring and grows a blend from it; false when nothing was kept.
  bool growFrom(const std::vector<uint32_t>& ring, const std::vector<uint32_t>& ring_faces) {
    const Sample rs = sampleFaces(cx_.m, cx_.fm, ring_faces);
    std::optional<FitResult> fit;
    for (SurfaceType t : {SurfaceType::Sphere, SurfaceType::Torus}) {
      if (rs.pts.size() < minPoints(t) + 2) continue;
      auto f = fitType(t, rs, {});
      if (fitsTight(f, rs.size)) {
        fit = f;
        break;
      }
    }
    if (!fit) return false;
    const int32_t gid = int32_t(grown_.size());
    std::vector<uint32_t> members;
    // First grown with the seed ring's tolerance widened
    // (blend_seed_tol_factor), then with the grown part's own.
    grow(members, ring, gid, fit->prim, p_.max_dev_factor * tight(rs.size) * p_.blend_seed_tol_factor);
    if (!members.empty()) {
      std::vector<uint32_t> mf;
      for (uint32_t i : members) mf.push_back(faces_[i]);
      const Sample ms = sampleFaces(cx_.m, cx_.fm, mf);
      auto refit = fitType(fit->prim.type, ms, {});
      if (fitsTight(refit, ms.size)) grow(members, ring, gid, refit->prim, p_.max_dev_factor * tight(ms.size));
    }
    if (members.size() < p_.blend_min_faces) {
      for (uint32_t i : members) owner_[i] = -1;
      return false;
    }
    std::vector<uint32_t> piece;
    for (uint32_t i : members) piece.push_back(faces_[i]);
    std::sort(piece.begin(), piece.end());
    grown_.push_back(std::move(piece));
    return true;
  }
  // Leftovers: connected parts of the unowned faces.
  void addLeftovers() {
    std::vector<uint32_t> seen(n_, 0);
    for (uint32_t i = 0; i < n_; ++i) {
      if (owner_[i] >= 0 || seen[i]) continue;
      std::vector<uint32_t> comp{i}, piece;
      seen[i] = 1;
      for (size_t q = 0; q < comp.size(); ++q)
        nbrs(comp[q], [&](uint32_t j) {
          if (seen[j]) return;
          seen[j] = 1;
          comp.push_back(j);
        });
      for (uint32_t j : comp) piece.push_back(faces_[j]);
      std::sort(piece.begin(), piece.end());
      grown_.push_back(std::move(piece));
    }
  }

  const Context& cx_;
  const TypingParams& p_;
  const std::vector<uint32_t>& faces_;
  const uint32_t n_;
  std::unordered_map<uint32_t, uint32_t> loc_;
  std::vector<int32_t> owner_;
  std::vector<uint8_t> tried_;
  std::vector<uint32_t> stamp_;
  Pieces grown_;
};

}  // namespace

Pieces blendPieces(const Context& cx, const std::vector<uint32_t>& faces) { return Grower(cx, faces).run(); }

void growBlends(const Context& cx, State& st) {
  // Computed in parallel, applied in region order.
  std::vector<int32_t> cand;
  for (int32_t r = 0; r < st.size(); ++r)
    if (st.typed[r].type == SurfaceType::Freeform && st.faces[r].size() >= cx.p.blend_min_region_faces)
      cand.push_back(r);
  std::vector<Pieces> grown(cand.size());
  std::vector<std::vector<Region>> gtyped(cand.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, cand.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t c = range.begin(); c < range.end(); ++c) {
      grown[c] = blendPieces(cx, st.faces[cand[c]]);
      for (const auto& pc : grown[c]) gtyped[c].push_back(cx.type(pc));
    }
  });
  for (size_t c = 0; c < cand.size(); ++c) st.replaceByPieces(cand[c], grown[c], gtyped[c]);
}

}  // namespace cadseg::typing
