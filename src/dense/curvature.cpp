// Paper §5.1: integral-invariant mean curvature at face barycentres,
// H(P) = (2πr² − A_in(r, P)) / (πr³), r = β_r · l_r (shrunk where more
// than CurvatureParams::max_ball_faces triangles meet the sphere; sampled
// and interpolated where it is smooth and far finer than the field:
// CurvatureParams::sample_min_ball_faces).
//
// How A_in is computed (documented choice; the paper subdivides the sphere
// into 80 spherical triangles and refines the crossing ones three times,
// which leaves 10–20 % error on some faces). We integrate A_in exactly for
// the mesh instead. Let D = solid ∩ ball(P, r). The flux of the field
// (x − P)/|x − P|³ through ∂D (outward) is 2π when P lies inside a flat
// face (the principal value at a smooth boundary point). ∂D consists of the
// part of the sphere inside the solid, whose flux is A_in / r², and of the
// mesh clipped to the ball, whose flux is its signed solid angle Ω seen
// from P (sign by the triangles' outward orientation). Hence
//     A_in = r² (2π − Ω)   and   H = Ω / (π r).
// Ω is a sum over the triangles near P, each clipped to the ball: the
// clipped region (triangle ∩ disk, convex) is a polygon whose chords are
// integrated with the Van Oosterom–Strackee formula, plus, for each circle
// arc, the exact solid angle of the circular segment between chord and arc.
// This equals the paper's sphere subdivision refined infinitely often, has
// no discretisation error of its own, and needs no global inside test: only
// the triangles within r of P matter, found with a BVH built once. It is
// exact for watertight, consistently outward meshes; for slightly open
// meshes a hole near P simply contributes nothing (the sphere part behind
// it counts as half inside/half outside, like a plane), and holes farther
// than r do not matter at all. Sign: convex is positive.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "cadseg/dense.h"
#include "cadseg/error.h"
#include "cadseg/progress.h"
#include "dense/bvh.h"
#include "dense/curvature_paper.h"
#include "dense/curvature_sample.h"
#include "dense/solid_angle.h"

namespace cadseg {

namespace {

constexpr double kPi = std::numbers::pi;

// l_r per group: mean side length over the group's faces (each side of
// each face once; interior edges thus count twice, like boundary-free sums);
// faces outside every group use the mean side length of the faces asked for.
struct LengthScales {
  std::vector<double> sum;
  std::vector<size_t> count;
  double fallback = 0;
  double of(int32_t g) const { return (g >= 0 && count[g]) ? sum[g] / count[g] : fallback; }
};

LengthScales lengthScales(const FaceMetrics& fm, const std::vector<uint32_t>& faces,
                          const std::vector<int32_t>& group) {
  int32_t ng = 0;
  for (int32_t g : group) ng = std::max(ng, g + 1);
  LengthScales ls;
  ls.sum.assign(ng, 0.0);
  ls.count.assign(ng, 0);
  for (size_t f = 0; f < group.size(); ++f) {
    const int32_t g = group[f];
    if (g < 0) continue;
    for (double e2 : fm.edge2(f)) ls.sum[g] += std::sqrt(e2);
    ls.count[g] += 3;
  }
  double all_sum = 0;
  size_t all_cnt = 0;
  for (uint32_t f : faces)
    for (double e2 : fm.edge2(f)) all_sum += std::sqrt(e2), ++all_cnt;
  ls.fallback = all_cnt ? all_sum / all_cnt : 0.0;
  return ls;
}

// Ω of the mesh clipped to the ball (Q, r), over the candidate triangles
// `local`; `skip` (its own face, whose plane holds Q) is left out.
double clippedOmega(const Mesh& scaled, const std::vector<Vec3>& normal, const std::vector<uint32_t>& local,
                    const Vec3& Q, double r, uint32_t skip) {
  dense::AngleSum omega;
  for (uint32_t t : local) {
    // Zero-area faces have no normal.
    if (t == skip || normal[t] == Vec3{}) continue;
    dense::clippedSolidAngle(omega, scaled.corner(t, 0) - Q, scaled.corner(t, 1) - Q, scaled.corner(t, 2) - Q,
                             normal[t], r);
  }
  return omega.total();
}

// The faces any query can meet: those whose box meets the box of reach
// around some listed face's centroid (reach: per listed face), found on
// grids of cells of the largest reach and 8, 64, ... times it: each query
// box marks its cells on every grid, and a face is tested on the finest grid
// where its box spans at most 64 cells (conservative: a marked cell may hold
// no query box there). The BVH then holds only these faces: on a part whose
// blends are a few percent of it, a few percent of the faces and memory.
std::vector<uint32_t> facesWithinReach(const Mesh& scaled, const FaceMetrics& fm, const std::vector<uint32_t>& faces,
                                       const std::vector<double>& reach) {
  const size_t F = scaled.numFaces();
  double h = 0;
  for (double r : reach) h = std::max(h, r);
  std::vector<uint32_t> out;
  if (!(h > 0) || !std::isfinite(h) || 4 * faces.size() > F) {  // most of the mesh: no gain
    out.resize(F);
    for (size_t f = 0; f < F; ++f) out[f] = uint32_t(f);
    return out;
  }
  // The scaled frame is the unit box: cell indices fit 21 bits (offset).
  std::vector<double> size;
  for (double c = std::max(h, 1.0 / (1 << 19));; c *= 8) {
    size.push_back(c);
    if (c >= 1) break;
  }
  auto cell = [](double x, double c) { return int64_t(std::floor(x / c)) + (1 << 20); };
  auto key = [](int64_t i, int64_t j, int64_t k) { return uint64_t(i) << 42 | uint64_t(j) << 21 | uint64_t(k); };
  std::vector<std::vector<uint64_t>> marked(size.size());
  for (size_t l = 0; l < size.size(); ++l) {
    const double c = size[l];
    for (size_t i = 0; i < faces.size(); ++i) {
      const Vec3 p = fm.centroid(faces[i]);
      const double r = reach[i];
      for (int64_t x = cell(p.x - r, c); x <= cell(p.x + r, c); ++x)
        for (int64_t y = cell(p.y - r, c); y <= cell(p.y + r, c); ++y)
          for (int64_t z = cell(p.z - r, c); z <= cell(p.z + r, c); ++z) marked[l].push_back(key(x, y, z));
    }
    std::sort(marked[l].begin(), marked[l].end());
    marked[l].erase(std::unique(marked[l].begin(), marked[l].end()), marked[l].end());
  }
  for (size_t f = 0; f < F; ++f) {
    Vec3 lo = scaled.corner(f, 0), hi = lo;
    for (int k = 1; k < 3; ++k) {
      const Vec3& p = scaled.corner(f, k);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    bool near = true;  // a box beyond the unit frame's grids (not scaled): kept
    for (size_t l = 0; l < size.size(); ++l) {
      const double c = size[l];
      const int64_t x0 = cell(lo.x, c), x1 = cell(hi.x, c), y0 = cell(lo.y, c), y1 = cell(hi.y, c);
      const int64_t z0 = cell(lo.z, c), z1 = cell(hi.z, c);
      if ((x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1) > 64) continue;
      near = false;
      const std::vector<uint64_t>& m = marked[l];
      for (int64_t x = x0; x <= x1 && !near; ++x)
        for (int64_t y = y0; y <= y1 && !near; ++y)
          for (int64_t z = z0; z <= z1 && !near; ++z) near = std::binary_search(m.begin(), m.end(), key(x, y, z));
      break;
    }
    if (near) out.push_back(uint32_t(f));
  }
  return out;
}

// Scratch of one thread's exact H queries: the ball lists, and the shrink
// count of the thread's last face (neighbouring faces mostly shrink alike).
struct BallScratch {
  std::vector<uint32_t> local, spare;
  int guess = 0;
};

// Exact H of face f (sphere radius r).
double exactH(const Mesh& scaled, const FaceMetrics& fm, const dense::TriangleBvh& bvh, uint32_t f, double r,
              const CurvatureParams& params, BallScratch& sc) {
  const Vec3 P = fm.centroid(f);
  const Vec3& nf = fm.normal[f];
  // Query once with room for the lifted point (|δ| <= max_lift · r). Where
  // more than max_ball_faces triangles meet it (fine triangles beside the
  // long slivers that set l_r), r shrinks by √2 until they fit, at most
  // kMaxShrinks times: each face's work stays bounded whatever the density.
  // The radius is the largest of r, r/√2, ... that fits (the ball's face
  // count only falls as it shrinks), searched from the thread's last face's
  // (down while the next fits, else up): the same radius as trying them
  // all from r, with two or three queries where a face shrinks six times.
  constexpr int kMaxShrinks = 8;
  const size_t limit = params.max_ball_faces > 0 ? params.max_ball_faces : SIZE_MAX;
  double rk[kMaxShrinks + 1];
  rk[0] = r;
  for (int k = 1; k <= kMaxShrinks; ++k) rk[k] = rk[k - 1] * std::sqrt(0.5);
  auto fits = [&](int k, std::vector<uint32_t>& out) {
    out.clear();
    return bvh.queryBall(P, rk[k] * (1 + params.max_lift), out, k < kMaxShrinks ? limit : SIZE_MAX);
  };
  int k = std::clamp(sc.guess, 0, kMaxShrinks);
  if (fits(k, sc.local)) {
    while (k > 0 && fits(k - 1, sc.spare)) {
      --k;
      sc.local.swap(sc.spare);
    }
  } else {
    while (!fits(++k, sc.local)) {
    }
  }
  sc.guess = k;
  r = rk[k];
  const bool shrunk = k > 0;
  std::vector<uint32_t>& local = sc.local;
  std::sort(local.begin(), local.end());  // sums in face order: H does not depend on the tree
  // P lies in its own face's plane (flux 0).
  double omega = clippedOmega(scaled, fm.normal, local, P, r, f);
  // A shrunk sphere is smaller than the long sides of its face: the lift's
  // model below (curvature alike in every direction over a face inside the
  // sphere) overstates the depth of a sliver, curved across only, by
  // (length / width)² — and a lift clamped at max_lift · r then biases H by
  // about 2 max_lift / r. There the centroid's own depth (of the order of
  // width² H) is negligible: no lift (tests/dense, the sliver cylinder).
  if (params.lift_centroid && !shrunk && !(nf == Vec3{})) {
    // Second pass at P' = P + δ n. A smooth surface of mean curvature H₀
    // through the corners lies ½ H₀ · mean |v_i − P|² above the centroid,
    // but the faceted surface around P is itself below the smooth one:
    // averaged over a face its depth is ¾ of the centroid's (for a
    // quadratic surface: mean |x|² over the face = ¼ of the corners'
    // mean), so the centroid sits ¼ of that below the mesh's mean
    // surface — δ = ⅛ H₀ · mean |v_i − P|² (measured: removes the bias
    // on spheres, cylinders and tori at every β_r, tests/dense).
    //
    // A small lift is taken to first order in δ: off the surface A_in =
    // r² (4π w − Ω'), w = 1 inside (δ < 0), 0 outside, and the face's own
    // plane seen from δ above it subtends 2π (1 − |δ| / r), so Ω' ± 2π =
    // Ω + 2π δ / r; the other triangles' part changes as δ H, second order.
    // Up to |δ| = linear_lift · r (0.01) that differs from the second pass
    // below by at most 0.035 in H·r on the ~1M meshes of bench/README.md
    // (whose scores it left unchanged there and on the shared data), and
    // it saves that pass for 75-96 % of the faces.
    double m2 = 0;
    for (int c = 0; c < 3; ++c) m2 += norm2(scaled.corner(f, c) - P);
    const double h0 = omega / (kPi * r);
    const double lift = params.max_lift * r;
    const double delta = std::clamp(0.125 * h0 * m2 / 3.0, -lift, lift);
    if (std::abs(delta) <= params.linear_lift * r) {  // false for a NaN
      omega += 2.0 * kPi * delta / r;
    } else if (std::abs(delta) > 1e-9 * r && std::isfinite(delta)) {
      const double om = clippedOmega(scaled, fm.normal, local, P + nf * delta, r, UINT32_MAX);
      // Off the surface: A_in = r² (4π w − Ω), w = 1 inside (δ < 0), 0 outside.
      omega = om + (delta < 0 ? -2.0 * kPi : 2.0 * kPi);
    }
  }
  const double h = omega / (kPi * r);
  return std::isfinite(h) ? h : 0.0;
}

}  // namespace

std::vector<double> meanCurvature(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& fm,
                                  const std::vector<uint32_t>& faces, const std::vector<int32_t>& group,
                                  const CurvatureParams& params) {
  const size_t F = scaled.numFaces();
  if (group.size() != F) throw Error("meanCurvature: group must have one entry per face of the mesh");
  if (fm.size() != F) throw Error("meanCurvature: the face metrics must be those of the mesh (faceMetrics(scaled))");
  if (!(params.beta_r > 0) || !std::isfinite(params.beta_r))
    throw Error("meanCurvature: beta_r must be a positive finite number (paper: 1.0 to 2.0)");
  if (!(params.max_lift >= 0 && params.max_lift < 1))
    throw Error("meanCurvature: max_lift must be in [0, 1) (a fraction of the sphere radius; default 0.1)");
  if (!(params.linear_lift >= 0 && params.linear_lift < 1))
    throw Error("meanCurvature: linear_lift must be in [0, 1) (a fraction of the sphere radius; default 0.01)");
  for (uint32_t f : faces)
    if (f >= F) throw Error("meanCurvature: face id out of range");

  const LengthScales ls = lengthScales(fm, faces, group);
  std::vector<double> H(faces.size(), 0.0);
  if (faces.empty()) return H;
  const bool paper = params.method == CurvatureMethod::PaperSphere;
  std::vector<double> radius(ls.sum.size());
  std::vector<size_t> members(ls.sum.size());
  for (size_t g = 0; g < radius.size(); ++g) {
    radius[g] = params.beta_r * ls.of(int32_t(g));
    members[g] = ls.count[g] / 3;
  }
  dense::SamplePlan plan = paper ? dense::SamplePlan{} : dense::samplePlan(fm, group, radius, members, params);
  // The representatives of the groups of the sampled faces asked for.
  std::vector<uint32_t> needed;
  if (!plan.reps.empty()) {
    std::vector<uint8_t> wanted(plan.cell.size(), 0);
    for (uint32_t f : faces)
      if (plan.sampled(fm, group, f)) wanted[group[f]] = 1;
    for (uint32_t e = 0; e < plan.reps.size(); ++e)
      if (wanted[plan.reps[e].first.g]) needed.push_back(e);
  }
  // Reach of each query (the faces', then the representatives'): 2r
  // (paper: the sphere points' nearest triangles), r (1 + max_lift) (exact).
  std::vector<uint32_t> queried = faces;
  for (uint32_t e : needed) queried.push_back(plan.reps[e].second);
  std::vector<double> reach(queried.size());
  for (size_t i = 0; i < queried.size(); ++i)
    reach[i] = params.beta_r * ls.of(group[queried[i]]) * (paper ? 2.0 : 1.0 + params.max_lift);
  const dense::TriangleBvh bvh(scaled, facesWithinReach(scaled, fm, queried, reach));
  std::vector<uint32_t>().swap(queried);
  if (paper && (params.refine_depth < 0 || params.refine_depth > 8))
    throw Error("meanCurvature: refine_depth must be between 0 and 8 (paper: 3)");
  const dense::PseudoNormals pn = paper ? dense::pseudoNormals(scaled, adj, fm.normal) : dense::PseudoNormals{};

  const int threads = params.threads > 0 ? params.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, needed.size(), 64), [&](const tbb::blocked_range<size_t>& range) {
      if (params.monitor) params.monitor->poll();  // may throw Cancelled
      BallScratch sc;
      for (size_t k = range.begin(); k < range.end(); ++k) {
        const uint32_t e = needed[k], f = plan.reps[e].second;
        plan.H[e] = exactH(scaled, fm, bvh, f, params.beta_r * ls.of(group[f]), params, sc);
      }
    });
  });

  auto work = [&](const tbb::blocked_range<size_t>& range) {
    if (params.monitor) params.monitor->add("curvature", range.size(), faces.size());  // may throw Cancelled
    std::vector<uint32_t> local;
    BallScratch sc;
    for (size_t i = range.begin(); i < range.end(); ++i) {
      const uint32_t f = faces[i];
      const double r = params.beta_r * ls.of(group[f]);
      if (!(r > 0)) continue;
      if (!paper) {
        double h = NAN;
        if (!plan.reps.empty() && plan.sampled(fm, group, f)) {
          const size_t e = plan.find(plan.key(fm.centroid(f), group[f]));
          const bool rep = e != SIZE_MAX && plan.reps[e].second == f;
          h = rep ? plan.H[e] : dense::interpolatedH(fm, group, plan, f, r, params);
        }
        H[i] = std::isnan(h) ? exactH(scaled, fm, bvh, f, r, params, sc) : h;
        continue;
      }
      // Nearest-triangle inside test needs the triangles within reach of
      // the sphere points: a ball of 2r around P.
      const Vec3 P = fm.centroid(f);
      local.clear();
      bvh.queryBall(P, 2 * r, local);
      std::sort(local.begin(), local.end());
      const double om = dense::paperSphereOmega(scaled, fm.normal, pn, local, P, r, params.refine_depth);
      const double hp = om / (kPi * r);
      H[i] = std::isfinite(hp) ? hp : 0.0;
    }
  };
  // Each face's value depends on nothing but the mesh and the groups:
  // identical for any thread count, partition or subset of faces asked for.
  arena.execute([&] { tbb::parallel_for(tbb::blocked_range<size_t>(0, faces.size(), 256), work); });
  return H;
}

std::vector<double> meanCurvature(const Mesh& scaled, const Adjacency& adj, const std::vector<uint32_t>& faces,
                                  const std::vector<int32_t>& group, const CurvatureParams& params) {
  return meanCurvature(scaled, adj, faceMetrics(scaled), faces, group, params);
}

}  // namespace cadseg
