// Paper §5.1: integral-invariant mean curvature against exact values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include "cadseg/adjacency.h"
#include "cadseg/dense.h"
#include "cadseg/error.h"
#include "dense/dense_fixtures.h"

using namespace cadseg;
using namespace cadseg::testing_dense;

namespace {

struct Err { double mean_rel = 0, max_rel = 0; size_t n = 0; };

// Relative errors of H over faces selected by `pick` (face -> expected H or NaN to skip).
Err curvatureError(const Mesh& m, const std::function<double(const Vec3&)>& expected, CurvatureParams cp = {}) {
  std::vector<uint32_t> faces;
  for (uint32_t f = 0; f < m.numFaces(); ++f) faces.push_back(f);
  std::vector<int32_t> group(m.numFaces(), 0);
  const Adjacency adj;
  const auto H = meanCurvature(m, adj, faces, group, cp);
  Err e;
  for (size_t i = 0; i < faces.size(); ++i) {
    const double want = expected(faceCentroid(m, faces[i]));
    if (std::isnan(want)) continue;
    const double rel = std::abs(H[i] - want) / std::abs(want);
    e.mean_rel += rel;
    e.max_rel = std::max(e.max_rel, rel);
    ++e.n;
  }
  if (e.n) e.mean_rel /= e.n;
  return e;
}

std::vector<uint32_t> allFaces(const Mesh& m) {
  std::vector<uint32_t> faces(m.numFaces());
  for (uint32_t f = 0; f < m.numFaces(); ++f) faces[f] = f;
  return faces;
}

void report(const char* what, const Err& e) {
  std::printf("[curvature] %-28s faces %6zu  mean |dH|/H %.4f  max %.4f\n", what, e.n, e.mean_rel, e.max_rel);
}

}  // namespace

TEST(DenseCurvature, SphereIsOneOverR) {
  const double R = 2.0;
  const Mesh m = icosphere(R, 11);  // edge ≈ 0.1 R
  const Err e = curvatureError(m, [&](const Vec3&) { return 1.0 / R; });
  report("sphere", e);
  EXPECT_EQ(e.n, m.numFaces());
  EXPECT_LE(e.mean_rel, 0.05);
  EXPECT_LE(e.max_rel, 0.15);
}

TEST(DenseCurvature, CylinderIsOneOverTwoR) {
  const double R = 1.0, h = 4.0;
  const Mesh m = closedCylinder(R, h, 63, 40);  // edge ≈ 0.1 R
  const double r = 1.5 * 0.1;                   // keep away from the rims by more than the sphere
  const Err e = curvatureError(m, [&](const Vec3& p) {
    const double rho = std::hypot(p.x, p.y);
    if (rho < 0.9 * R || p.z < 2 * r + 0.2 || p.z > h - 2 * r - 0.2) return double(NAN);
    return 1.0 / (2 * R);
  });
  report("cylinder", e);
  EXPECT_GT(e.n, 3000u);
  EXPECT_LE(e.mean_rel, 0.05);
  EXPECT_LE(e.max_rel, 0.15);
}

TEST(DenseCurvature, BallFaceCapShrinksTheSphereOnSlivers) {
  // One ring of 400 axial slivers 4 long and 0.016 wide (an exporter's
  // fine cylinder): their mean side sets r = β_r l_r ≈ 3.3 > R, a sphere
  // holding the whole part, and H is meaningless. With the cap, r shrinks
  // until at most 64 triangles meet the sphere (about 0.2): H = 1/(2R).
  const double R = 1.0, h = 4.0;
  const Mesh m = closedCylinder(R, h, 400, 1);
  auto mid = [&](const Vec3& p) {
    const double rho = std::hypot(p.x, p.y);
    return (rho > 0.9 * R && p.z > 1 && p.z < 3) ? 1.0 / (2 * R) : double(NAN);  // centroids at h/3, 2h/3
  };
  CurvatureParams capped;
  capped.max_ball_faces = 64;
  const Err e = curvatureError(m, mid, capped);
  report("sliver cylinder, cap 64", e);
  EXPECT_EQ(e.n, 800u);
  EXPECT_LE(e.max_rel, 0.05);
  CurvatureParams uncapped;
  uncapped.max_ball_faces = 0;
  const Err u = curvatureError(m, mid, uncapped);
  report("sliver cylinder, no cap", u);
  EXPECT_GT(u.mean_rel, 0.2);
  // A cap above the count changes nothing, bit for bit.
  const std::vector<uint32_t> faces = allFaces(m);
  const std::vector<int32_t> group(m.numFaces(), 0);
  CurvatureParams loose;
  loose.max_ball_faces = 100000;
  const auto a = meanCurvature(m, Adjacency{}, faces, group, uncapped);
  const auto b = meanCurvature(m, Adjacency{}, faces, group, loose);
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

TEST(DenseCurvature, TorusOuterAndInnerEquator) {
  const double R = 3.0, a = 1.0;
  const Mesh m = torus(R, a, 250, 63);  // edge ≈ 0.1 a
  auto onRing = [&](const Vec3& p, double rho_want) {
    return std::abs(std::hypot(p.x, p.y) - rho_want) < 0.15 * a && std::abs(p.z) < 0.15 * a;
  };
  const Err outer = curvatureError(m, [&](const Vec3& p) {
    return onRing(p, R + a) ? 0.5 * (1 / a + 1 / (R + a)) : double(NAN);
  });
  const Err inner = curvatureError(m, [&](const Vec3& p) {
    return onRing(p, R - a) ? 0.5 * (1 / a - 1 / (R - a)) : double(NAN);
  });
  report("torus outer equator", outer);
  report("torus inner equator", inner);
  EXPECT_GT(outer.n, 400u);
  EXPECT_GT(inner.n, 400u);
  EXPECT_LE(outer.mean_rel, 0.05);
  EXPECT_LE(outer.max_rel, 0.15);
  EXPECT_LE(inner.mean_rel, 0.05);
  EXPECT_LE(inner.max_rel, 0.15);
}

TEST(DenseCurvature, PlaneIsZero) {
  const Mesh m = gridBox(1.0, 20);
  std::vector<uint32_t> faces;
  for (uint32_t f = 0; f < m.numFaces(); ++f) faces.push_back(f);
  const std::vector<int32_t> group(m.numFaces(), 0);
  const CurvatureParams cp;
  const auto H = meanCurvature(m, Adjacency{}, faces, group, cp);
  const double r = cp.beta_r * 0.05 * (2 + std::sqrt(2.0)) / 3;  // mean side of the grid triangles
  size_t n = 0;
  for (size_t i = 0; i < faces.size(); ++i) {
    const Vec3 p = faceCentroid(m, faces[i]);
    int near_edge = 0;
    for (int k = 0; k < 3; ++k) near_edge += (p[k] < 1.5 * r || p[k] > 1 - 1.5 * r) ? 1 : 0;
    if (near_edge > 1) continue;  // within r of a box edge (the face's own coordinate always counts once)
    EXPECT_LE(std::abs(H[i]) * r, 0.01);
    ++n;
  }
  EXPECT_GT(n, 1000u);
}

TEST(DenseCurvature, ConcaveHoleFlipsSign) {
  const double R = 1.0, h = 4.0;
  const Mesh m = flipped(closedCylinder(R, h, 63, 40));  // inside out: a cylindrical hole
  const Err e = curvatureError(m, [&](const Vec3& p) {
    const double rho = std::hypot(p.x, p.y);
    if (rho < 0.9 * R || p.z < 0.6 || p.z > h - 0.6) return double(NAN);
    return -1.0 / (2 * R);
  });
  report("cylindrical hole (concave)", e);
  EXPECT_GT(e.n, 3000u);
  EXPECT_LE(e.mean_rel, 0.05);
  const Mesh s = flipped(icosphere(1.0, 11));
  const Err es = curvatureError(s, [&](const Vec3&) { return -1.0; });
  report("spherical cavity (concave)", es);
  EXPECT_LE(es.mean_rel, 0.05);
}

TEST(DenseCurvature, ThreadCountInvariant) {
  const Mesh m = torus(3.0, 1.0, 120, 40);
  std::vector<uint32_t> faces;
  for (uint32_t f = 0; f < m.numFaces(); ++f) faces.push_back(f);
  const std::vector<int32_t> group(m.numFaces(), 0);
  CurvatureParams one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = meanCurvature(m, Adjacency{}, faces, group, one);
  const auto b = meanCurvature(m, Adjacency{}, faces, group, two);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

// A few listed faces: the BVH holds only the faces within their reach, yet
// each face's H is bit-identical to the one computed with every face listed
// (same length scale: the few form their own group).
// The shrunk radius is searched from the previous face's (src/dense/
// curvature.cpp): in any face order, each face gets the value it gets
// alone (a search from the full radius), bit for bit, on a part whose faces
// shrink by different counts: a ring of slivers (shrunk) beside a sphere
// of its own group (not shrunk), in both orders.
TEST(DenseCurvature, ShrinkSearchFromThePreviousFaceChangesNoValue) {
  Mesh m = closedCylinder(1.0, 4.0, 400, 1);
  const uint32_t n_cyl = uint32_t(m.numFaces());
  const Mesh ball = icosphere(1.0, 6);
  const uint32_t base = uint32_t(m.positions.size());
  for (const Vec3& p : ball.positions) m.positions.push_back(p + Vec3{5, 0, 0});
  for (const Tri& t : ball.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  std::vector<int32_t> group(m.numFaces(), 0);
  for (uint32_t f = n_cyl; f < m.numFaces(); ++f) group[f] = 1;
  CurvatureParams cp;
  cp.max_ball_faces = 64;
  cp.threads = 1;
  std::vector<uint32_t> up, down;
  for (uint32_t f = 0; f < m.numFaces(); ++f) up.push_back(f);
  down.assign(up.rbegin(), up.rend());
  const auto a = meanCurvature(m, Adjacency{}, up, group, cp);
  const auto b = meanCurvature(m, Adjacency{}, down, group, cp);
  for (uint32_t f = 0; f < m.numFaces(); ++f) {
    const auto alone = meanCurvature(m, Adjacency{}, {f}, group, cp);
    ASSERT_EQ(0, std::memcmp(&alone[0], &a[f], sizeof(double))) << "face " << f;
    ASSERT_EQ(0, std::memcmp(&alone[0], &b[m.numFaces() - 1 - f], sizeof(double))) << "face " << f;
  }
  // The sphere is not shrunk: H = 1 there (the slivers' shrunk value is 1/2).
  EXPECT_NEAR(a[n_cyl], 1.0, 0.15);
}

TEST(DenseCurvature, FewFacesSameValuesAsAllFaces) {
  const Mesh m = torus(3.0, 1.0, 120, 40);
  std::vector<int32_t> group(m.numFaces(), 0);
  std::vector<uint32_t> few, all;
  for (uint32_t f = 0; f < m.numFaces(); ++f) {
    all.push_back(f);
    if (f % 40 < 6 && f < 1200) {
      few.push_back(f);
      group[f] = 1;
    }
  }
  ASSERT_LT(4 * few.size(), m.numFaces());
  for (const CurvatureMethod method : {CurvatureMethod::Exact, CurvatureMethod::PaperSphere}) {
    CurvatureParams cp;
    cp.method = method;
    const auto a = meanCurvature(m, Adjacency{}, few, group, cp);
    const auto b = meanCurvature(m, Adjacency{}, all, group, cp);
    for (size_t i = 0; i < few.size(); ++i) {
      ASSERT_NE(a[i], 0.0) << "face " << few[i];
      ASSERT_EQ(a[i], b[few[i]]) << "face " << few[i];
    }
  }
}

TEST(DenseCurvature, RejectsBadInput) {
  const Mesh m = icosphere(1.0, 2);
  const std::vector<int32_t> group(m.numFaces(), 0);
  CurvatureParams cp;
  cp.beta_r = -1;
  EXPECT_THROW(meanCurvature(m, Adjacency{}, {0}, group, cp), Error);
  EXPECT_THROW(meanCurvature(m, Adjacency{}, {static_cast<uint32_t>(m.numFaces())}, group, {}), Error);
  EXPECT_THROW(meanCurvature(m, Adjacency{}, {0}, {}, {}), Error);
}

TEST(DenseCurvature, MaxLiftBoundsTheCentroidLift) {
  // max_lift = 0 clamps the lift to nothing: exactly the unlifted values.
  // The default lift moves H on a sphere (it removes the faceting bias).
  const Mesh m = icosphere(1.0, 8);
  std::vector<uint32_t> faces;
  for (uint32_t f = 0; f < m.numFaces(); ++f) faces.push_back(f);
  const std::vector<int32_t> group(m.numFaces(), 0);
  CurvatureParams off, zero, lifted;
  off.lift_centroid = false;
  zero.max_lift = 0;
  const auto a = meanCurvature(m, Adjacency{}, faces, group, off);
  const auto b = meanCurvature(m, Adjacency{}, faces, group, zero);
  const auto c = meanCurvature(m, Adjacency{}, faceMetrics(m), faces, group, lifted);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
  double moved = 0;
  for (size_t i = 0; i < a.size(); ++i) moved = std::max(moved, std::abs(c[i] - a[i]));
  EXPECT_GT(moved, 0.01);  // H = 1: the unlifted bias is several percent
  for (double bad : {-0.1, 1.0, double(NAN)}) {
    CurvatureParams cp;
    cp.max_lift = bad;
    EXPECT_THROW(meanCurvature(m, Adjacency{}, faces, group, cp), Error);
  }
  // A table of another mesh is refused.
  EXPECT_THROW(meanCurvature(m, Adjacency{}, faceMetrics(icosphere(1.0, 2)), faces, group, lifted), Error);
}

TEST(DenseCurvature, FirstOrderLiftAgreesWithTheSecondPass) {
  // Small lifts are taken to first order (linear_lift); 0 evaluates every
  // lifted face a second time. On a sphere (edge about 0.1 R, lifts about
  // 0.004 r) the two agree to a small fraction of H, but are not the same
  // computation.
  const Mesh m = icosphere(1.0, 11);
  const std::vector<uint32_t> faces = allFaces(m);
  const std::vector<int32_t> group(m.numFaces(), 0);
  CurvatureParams second;
  second.linear_lift = 0;
  const auto a = meanCurvature(m, Adjacency{}, faces, group, second);
  const auto b = meanCurvature(m, Adjacency{}, faces, group, CurvatureParams{});
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(b[i] - a[i]) / std::abs(a[i]));
  std::printf("[curvature] first-order lift vs second pass: largest |dH|/H %.5f\n", worst);
  EXPECT_LE(worst, 1e-3);
  EXPECT_NE(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
  for (double bad : {-0.1, 1.0, std::nan("")}) {
    CurvatureParams cp;
    cp.linear_lift = bad;
    EXPECT_THROW(meanCurvature(m, Adjacency{}, faces, group, cp), Error) << bad;
  }
}

TEST(DenseCurvature, PaperSubdivisionAgreesWithExactIntegral) {
  // The paper's 80 spherical triangles refined three times (finest crossing
  // ones by inside fraction) against the exact integral, both at the raw
  // centroid: the two computations of A_in agree to well under 1 %.
  const Mesh m = torus(3.0, 1.0, 60, 20);
  const Adjacency adj = buildAdjacency(m);
  std::vector<uint32_t> faces;
  for (uint32_t f = 0; f < m.numFaces(); f += 3) faces.push_back(f);
  const std::vector<int32_t> group(m.numFaces(), 0);
  CurvatureParams exact, paper;
  exact.lift_centroid = paper.lift_centroid = false;
  paper.method = CurvatureMethod::PaperSphere;
  const auto a = meanCurvature(m, adj, faces, group, exact);
  const auto b = meanCurvature(m, adj, faces, group, paper);
  double worst = 0;
  for (size_t i = 0; i < faces.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) * 1.0 /* a = 1 */);
  std::printf("[curvature] paper subdivision vs exact: largest |dH| %.4f (H in 0.25..0.625)\n", worst);
  EXPECT_LE(worst, 0.01);
  paper.refine_depth = 9;
  EXPECT_THROW(meanCurvature(m, adj, faces, group, paper), Error);
}
