// Beyond the paper (§3): cadseg's robust dividing rule (Otsu on the sorted
// log m) and its two neighbourhood tests, flat faces (sparse whatever their
// m) and doubly curved ones (dense: normals off one Gauss circle).
#include <algorithm>
#include <array>
#include <cmath>

#include "cadseg/split.h"
#include "cluster/split_rules.h"
#include "fit/covariance.h"

namespace cadseg {

namespace detail {

size_t otsuDividingIndex(const std::vector<double>& v, const std::vector<double>& w) {
  const size_t n = v.size();
  if (n < 2) return 0;
  auto wt = [&](size_t i) { return w.empty() ? 1.0 : w[i]; };
  double W = 0, S = 0;
  for (size_t i = 0; i < n; ++i) { W += wt(i); S += wt(i) * v[i]; }
  if (!(W > 0)) return 0;
  double w0 = 0, s0 = 0, best = -1;
  size_t best_k = 0;
  for (size_t k = 1; k < n; ++k) {
    w0 += wt(k - 1);
    s0 += wt(k - 1) * v[k - 1];
    if (v[k] == v[k - 1]) continue;  // never split equal values
    const double w1 = W - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double mu0 = s0 / w0, mu1 = (S - s0) / w1;
    const double between = w0 * w1 * (mu1 - mu0) * (mu1 - mu0);
    if (between > best) { best = between; best_k = k; }
  }
  return best_k;
}

// The robust rule: Otsu's two-class split of the sorted log m values, each
// face counting once (area weights were measured and are worse: the few
// large sparse faces then pull the line up into the sparse side). Otsu
// maximises the between-class variance, so a handful of outliers at either
// end cannot form a class of their own, the paper's rule's failure (an
// outlier cluster of one or a few faces above everything else). Measured
// with bench/split_quality.cpp on the shared data; see the note of the §3
// issue. The weights argument is kept for experiments. With the flat test
// (SplitParams::flat_deg) the values are those of the faces whose
// neighbourhood turns: curved strips against blends. Area weights to a power
// γ trade one side for the other there (real/: sparse 0.944 / dense 0.824 at
// γ = 0, 0.918 / 0.861 at 0.5, 0.855 / 0.921 at 1); no γ gives both 0.9.
// What the line cannot see, blends meshed as coarsely as the strips, the
// doubly-curved test after it finds (SplitParams::doubly_curved_ratio):
// real/ 0.912 / 0.903 with it.
size_t robustDividingIndex(const std::vector<double>& v, const std::vector<double>&) {
  return otsuDividingIndex(v, {});
}

// Walks the faces within `rings` edge rings of f, reached across edges whose
// dihedral angle is below the smooth limit (cos_smooth, on the unit normals
// n) and, where `allowed` is given, only through allowed faces; calls
// visit(h) for each face reached (not f itself) until it returns false.
// stamp (one entry per face, holding no f before the call) marks the faces
// reached, so each face's walk is its own and the result does not depend on
// the order of the faces.
template <class Visit>
void walkSmoothRings(const Adjacency& adj, const std::vector<Vec3>& n, uint32_t f, uint32_t rings, double cos_smooth,
                     const std::vector<uint8_t>* allowed, std::vector<uint32_t>& stamp, std::vector<uint32_t>& cur,
                     std::vector<uint32_t>& next, Visit&& visit) {
  bool go = true;
  cur.assign(1, f);
  stamp[f] = f;
  for (uint32_t ring = 0; ring < rings && go && !cur.empty(); ++ring) {
    next.clear();
    for (uint32_t g : cur) {
      adj.forEachNeighbour(g, [&](uint32_t h, uint32_t, uint32_t) {
        if (!go || stamp[h] == f || norm2(n[h]) == 0 || (allowed && !(*allowed)[h])) return;
        if (dot(n[g], n[h]) < cos_smooth) return;  // across a crease: another surface
        stamp[h] = f;
        go = visit(h);
        next.push_back(h);
      });
      if (!go) break;
    }
    cur.swap(next);
  }
}

// The flat-neighbourhood test of SplitParams::flat_deg; returns the flat
// faces ascending (a face needs at least one smooth neighbour to count as
// flat).
std::vector<uint32_t> flatFaces(const std::vector<Vec3>& n, const Adjacency& adj, const SplitParams& p) {
  const size_t nf = n.size();
  const double cos_flat = std::cos(p.flat_deg * M_PI / 180.0);
  const double cos_smooth = std::cos(p.flat_smooth_deg * M_PI / 180.0);
  std::vector<uint32_t> stamp(nf, kNone), cur, next, out;
  for (uint32_t f = 0; f < nf; ++f) {
    if (norm2(n[f]) == 0) continue;
    bool flat = true;
    size_t reached = 0;
    walkSmoothRings(adj, n, f, p.flat_rings, cos_smooth, nullptr, stamp, cur, next, [&](uint32_t h) {
      ++reached;
      flat = dot(n[f], n[h]) >= cos_flat;
      return flat;
    });
    // A face with no smooth neighbour gives no evidence: m decides.
    if (flat && reached > 0) out.push_back(f);
  }
  return out;
}

// Whether the faces reached from f across edges, through faces whose unit
// normals are within cos_plane of f's, number at least `want` (f included):
// f is a facet of a plane, not one of a curved surface's two-triangle quads
// (SplitParams::doubly_curved_plane_faces). stamp as in walkSmoothRings;
// the walk stops as soon as the count is reached.
bool coplanarPatchReaches(const Adjacency& adj, const std::vector<Vec3>& n, uint32_t f, uint32_t want,
                          double cos_plane, std::vector<uint32_t>& stamp, std::vector<uint32_t>& todo) {
  size_t patch = 1;
  stamp[f] = f;
  todo.assign(1, f);
  while (!todo.empty() && patch < want) {
    const uint32_t g = todo.back();
    todo.pop_back();
    adj.forEachNeighbour(g, [&](uint32_t h, uint32_t, uint32_t) {
      if (stamp[h] == f || patch >= want || dot(n[f], n[h]) < cos_plane) return;
      stamp[h] = f;
      ++patch;
      todo.push_back(h);
    });
  }
  return patch >= want;
}

bool offOneGaussCircle(const std::vector<Vec3>& n, const std::vector<uint32_t>& faces, const SplitParams& p) {
  if (faces.size() < 4) return false;  // three normals always lie on a circle
  // Ascending; ev[0] is the mean squared distance of the normals from the
  // plane of their best circle.
  const std::array<double, 3> ev =
      fit::eigenvaluesSorted(fit::averaged(fit::covariance(n, faces, true)), fit::EigenMethod::ClosedForm);
  const double min_rms = std::sin(p.doubly_curved_min_deg * M_PI / 180.0);
  return !fit::onOneGaussCircle(ev, p.doubly_curved_ratio, 1) && ev[0] > min_rms * min_rms;
}

// The doubly-curved test of SplitParams::doubly_curved_ratio. The normals of
// a developable surface (plane, cylinder, cone, extrusion) lie on one circle
// of the Gauss sphere, so their covariance's smallest eigenvalue is zero; a
// sphere's, a torus's or a doubly curved freeform's spread two ways.
std::vector<uint32_t> doublyCurvedFaces(const std::vector<Vec3>& n, const Adjacency& adj, const SplitParams& p,
                                        const std::vector<uint8_t>& candidate) {
  const size_t nf = n.size();
  const double cos_smooth = std::cos(p.doubly_curved_smooth_deg * M_PI / 180.0);
  const double cos_plane = std::cos(p.doubly_curved_plane_deg * M_PI / 180.0);
  std::vector<uint32_t> stamp(nf, kNone), stamp2(nf, kNone), cur, next, out, ring, todo;
  for (uint32_t f = 0; f < nf; ++f) {
    if (!candidate[f] || norm2(n[f]) == 0) continue;
    if (p.doubly_curved_plane_faces > 0 && coplanarPatchReaches(adj, n, f, p.doubly_curved_plane_faces, cos_plane,
                                                                 stamp2, todo))
      continue;  // a facet of a plane
    ring.assign(1, f);
    walkSmoothRings(adj, n, f, p.doubly_curved_rings, cos_smooth, &candidate, stamp, cur, next, [&](uint32_t h) {
      ring.push_back(h);
      return true;
    });
    if (offOneGaussCircle(n, ring, p)) out.push_back(f);
  }
  return out;
}

}  // namespace detail

}  // namespace cadseg
