// Paper §3: the metric, the paper's clustering against a brute-force
// reference, the robust rule, the overrides and degenerate faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/split.h"
#include "cadseg/weld.h"
#include "cluster/split_rules.h"

using namespace cadseg;

namespace {

Mesh triangleMesh(std::vector<std::array<Vec3, 3>> tris) {
  Mesh m;
  for (auto& t : tris) {
    const uint32_t b = static_cast<uint32_t>(m.positions.size());
    for (auto& p : t) m.positions.push_back(p);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

}  // namespace

TEST(LogMetric, HandMadeTriangles) {
  // Right triangle with legs 1 and 2: area 1, edges 1, 2, sqrt 5: ratio sqrt5.
  // Equilateral with side s: area sqrt3/4 s^2, ratio 1.
  const double s = 0.1;
  Mesh m = triangleMesh({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 2, 0}},
                         {Vec3{0, 0, 0}, Vec3{s, 0, 0}, Vec3{s / 2, s * std::sqrt(3.0) / 2, 0}},
                         {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0.01, 0}}});
  std::vector<uint32_t> deg;
  const auto lm = logMetric(m, &deg);
  ASSERT_EQ(lm.size(), 3u);
  EXPECT_NEAR(lm[0], std::log(1.0 * std::sqrt(5.0)), 1e-12);
  EXPECT_NEAR(lm[1], std::log(std::sqrt(3.0) / 4 * s * s), 1e-12);
  const double hyp = std::hypot(1.0, 0.01);
  EXPECT_NEAR(lm[2], std::log(0.5 * 0.01 * hyp / 0.01), 1e-12);
  EXPECT_TRUE(deg.empty());
}

TEST(LogMetric, DegenerateFacesAreFiniteAndReported) {
  Mesh m = triangleMesh({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},
                         {Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 1, 0}},     // zero-length edge
                         {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}},     // collinear: zero area
                         {Vec3{1, 1, 1}, Vec3{1, 1, 1}, Vec3{1, 1, 1}}});   // a point
  std::vector<uint32_t> deg;
  const auto lm = logMetric(m, &deg);
  for (double v : lm) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(deg, (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(lm[1], kDegenerateLogM);
  EXPECT_EQ(lm[2], kDegenerateLogM);
  EXPECT_EQ(lm[3], kDegenerateLogM);
}

TEST(PaperClustering, MatchesBruteForceOnRandomInputs) {
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 400; ++trial) {
    const size_t n = 1 + rng() % 120;
    std::vector<double> v(n);
    const int kind = trial % 4;
    for (auto& x : v) {
      if (kind == 0) x = std::normal_distribution<double>(-8, 3)(rng);                // continuous
      else if (kind == 1) x = std::floor(std::uniform_real_distribution<double>(-5, 5)(rng));  // many ties
      else if (kind == 2) x = 0.5 * static_cast<double>(rng() % 7);                   // equal gaps: distance ties
      else x = (rng() % 3 == 0 ? -14.0 : -3.0) + std::normal_distribution<double>(0, 0.7)(rng);  // bimodal
    }
    std::sort(v.begin(), v.end());
    EXPECT_EQ(paperDividingIndex(v), detail::paperDividingIndexBruteForce(v)) << "trial " << trial << " n " << n;
  }
}

TEST(PaperClustering, SmallCasesAndTwoModes) {
  EXPECT_EQ(paperDividingIndex({}), 0u);
  EXPECT_EQ(paperDividingIndex({1.0}), 0u);
  EXPECT_EQ(paperDividingIndex({1.0, 2.0}), 1u);
  // Two tight groups far apart: the division falls between them.
  std::vector<double> v;
  for (int i = 0; i < 30; ++i) v.push_back(-12 + 0.01 * i);
  for (int i = 0; i < 20; ++i) v.push_back(-4 + 0.01 * i);
  EXPECT_EQ(paperDividingIndex(v), 30u);
  EXPECT_EQ(detail::paperDividingIndexBruteForce(v), 30u);
  // A lone outlier far above: the paper's rule takes it alone as the upper
  // cluster (the failure the robust rule avoids).
  v.push_back(10.0);
  EXPECT_EQ(paperDividingIndex(v), 50u);
  std::vector<double> w(v.size(), 1.0);
  EXPECT_EQ(detail::robustDividingIndex(v, w), 30u);
}

TEST(PaperClustering, RejectsUnsortedOrNonFinite) {
  EXPECT_THROW(paperDividingIndex({2.0, 1.0}), Error);
  EXPECT_THROW(paperDividingIndex({1.0, std::nan("")}), Error);
  EXPECT_THROW(paperDividingIndex({1.0, INFINITY}), Error);
}

namespace {

// A strip of n long thin triangles (sparse-like) next to a fan of small
// regular triangles (dense-like), in the unit box; plus degenerate faces.
Mesh mixedMesh() {
  Mesh m;
  // Sparse: a 1 x 0.1 strip split into 2 long triangles per cell, 10 cells along y.
  auto add = [&](Vec3 a, Vec3 b, Vec3 c) {
    const uint32_t i = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(a); m.positions.push_back(b); m.positions.push_back(c);
    m.triangles.push_back({i, i + 1, i + 2});
  };
  for (int j = 0; j < 10; ++j) {
    const double y0 = 0.02 * j, y1 = y0 + 0.02;
    add({0, y0, 0}, {1, y0, 0}, {1, y1, 0});
    add({0, y0, 0}, {1, y1, 0}, {0, y1, 0});
  }
  // Dense: a grid of small near-equilateral-ish triangles, 0.01 cells.
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = 0.5 + 0.01 * i, y = 0.5 + 0.01 * j;
      add({x, y, 0.1}, {x + 0.01, y, 0.1}, {x + 0.01, y + 0.01, 0.1});
      add({x, y, 0.1}, {x + 0.01, y + 0.01, 0.1}, {x, y + 0.01, 0.1});
    }
  return m;
}

}  // namespace

TEST(Split, OverridesAndRules) {
  const Mesh m = mixedMesh();
  Adjacency adj;
  adj.pair.assign(3 * m.numFaces(), kNone);
  adj.edge_of.assign(3 * m.numFaces(), kNone);
  adj.edge_offsets = {0};
  for (SplitRule rule : {SplitRule::Paper, SplitRule::Robust}) {
    SplitParams p;
    p.rule = rule;
    p.tiny_area = 0;
    const SplitResult r = splitSparseDense(m, adj, p);
    ASSERT_EQ(r.dense.size(), m.numFaces());
    for (size_t f = 0; f < 20; ++f) EXPECT_EQ(r.dense[f], 0) << f;
    for (size_t f = 20; f < m.numFaces(); ++f) EXPECT_EQ(r.dense[f], 1) << f;
    EXPECT_EQ(r.dense_count, 200u);
    EXPECT_EQ(r.threshold_index, 200u);
    EXPECT_GT(r.threshold_log_m, std::log(0.5e-4));
    EXPECT_LT(r.threshold_log_m, std::log(0.01));
  }
  SplitParams p;
  p.tiny_area = 0;
  p.log_m_threshold = -100.0;
  SplitResult r = splitSparseDense(m, adj, p);
  EXPECT_EQ(r.dense_count, 0u);
  p.log_m_threshold = 100.0;
  r = splitSparseDense(m, adj, p);
  EXPECT_EQ(r.dense_count, m.numFaces());
  EXPECT_EQ(r.threshold_index, m.numFaces());
  p.log_m_threshold.reset();
  p.no_split = true;
  r = splitSparseDense(m, adj, p);
  EXPECT_EQ(r.dense_count, 0u);
  // Paper default tiny_area 1e-5: the dense cells (area 5e-5) stay in.
  p = SplitParams{};
  r = splitSparseDense(m, adj, p);
  EXPECT_TRUE(r.tiny.empty());
  EXPECT_EQ(r.dense_count, 200u);
}

TEST(Split, RejectsBadParams) {
  const Mesh m = mixedMesh();
  Adjacency adj;
  adj.pair.assign(3 * m.numFaces(), kNone);
  adj.edge_of.assign(3 * m.numFaces(), kNone);
  SplitParams p;
  p.tiny_area = -1;
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  p = SplitParams{};
  p.log_m_threshold = std::nan("");
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  for (double bad : {-0.1, std::nan(""), HUGE_VAL}) {
    p = SplitParams{};
    p.doubly_curved_ratio = bad;
    EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  }
  p = SplitParams{};
  p.doubly_curved_min_deg = 90;
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  p = SplitParams{};
  p.doubly_curved_smooth_deg = 0;
  EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  for (double bad : {-1.0, 90.0, std::nan("")}) {
    p = SplitParams{};
    p.doubly_curved_plane_deg = bad;
    EXPECT_THROW(splitSparseDense(m, adj, p), Error);
  }
  Adjacency wrong;
  EXPECT_THROW(splitSparseDense(m, wrong, SplitParams{}), Error);
}

TEST(Split, DegenerateFaceTakesNeighboursSide) {
  // A grid of small dense cells with one collapsed triangle sharing their
  // edges, and a far strip of long sparse faces.
  Mesh m = mixedMesh();
  // Collapsed face on the dense grid's corner edge (vertices of face 20).
  const Tri t = m.triangles[20];
  m.triangles.push_back({t[1], t[0], t[0]});
  const Adjacency adj = buildAdjacency(m);
  for (bool by_nb : {false, true}) {
    SplitParams p;
    p.tiny_by_neighbours = by_nb;
    const SplitResult r = splitSparseDense(m, adj, p);
    ASSERT_EQ(r.degenerate.size(), 1u);
    EXPECT_EQ(r.degenerate[0], m.numFaces() - 1);
    EXPECT_EQ(r.dense.back(), 1);
    for (double v : r.log_m) EXPECT_TRUE(std::isfinite(v));
  }
}

namespace {

std::vector<double> randomSorted(std::mt19937_64& rng, size_t n, int kind) {
  std::vector<double> v(n);
  for (auto& x : v) {
    if (kind == 0) x = std::normal_distribution<double>(-8, 3)(rng);
    else if (kind == 1) x = std::floor(std::uniform_real_distribution<double>(-5, 5)(rng));
    else if (kind == 2) x = 0.5 * static_cast<double>(rng() % 7);
    else if (kind == 3) x = (rng() % 3 == 0 ? -14.0 : -3.0) + std::normal_distribution<double>(0, 0.7)(rng);
    else x = -10.0 + 0.1 * static_cast<double>(rng() % 40);  // inexact values with equal gaps
  }
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

// Both implementations behind paperDividingIndex, each against the
// reference: the O(n) local-minimum merging (where it accepts the input) and
// the exact heap (always).
TEST(PaperClustering, ChainAndHeapMatchBruteForce) {
  std::mt19937_64 rng(777);
  int chain_used = 0, chain_refused = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const size_t n = 1 + rng() % 200;
    const auto v = randomSorted(rng, n, trial % 5);
    const size_t ref = detail::paperDividingIndexBruteForce(v);
    EXPECT_EQ(detail::paperDividingIndexHeap(v), ref) << "trial " << trial;
    const size_t k = detail::paperDividingIndexChain(v);
    if (k == detail::kNoIndex) {
      ++chain_refused;
    } else {
      ++chain_used;
      EXPECT_EQ(k, ref) << "trial " << trial;
    }
    EXPECT_EQ(paperDividingIndex(v), ref) << "trial " << trial;
  }
  // Both paths are exercised: continuous values pass the chain, equal
  // values make it hand over to the heap.
  EXPECT_GT(chain_used, 500);
  EXPECT_GT(chain_refused, 50);
}

TEST(SortByLogM, SameAsComparisonSort) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const size_t n = rng() % 5000;
    std::vector<double> lm(n);
    for (auto& x : lm) {
      const int k = static_cast<int>(rng() % 4);
      x = k == 0 ? std::floor(std::normal_distribution<double>(0, 4)(rng))  // ties, signs, zeros
          : k == 1 ? kDegenerateLogM
                   : std::normal_distribution<double>(-10, 5)(rng);
    }
    std::vector<uint8_t> left_out(n);
    for (auto& b : left_out) b = rng() % 5 == 0;
    std::vector<uint32_t> expect;
    for (uint32_t f = 0; f < n; ++f)
      if (!left_out[f]) expect.push_back(f);
    std::sort(expect.begin(), expect.end(),
              [&](uint32_t a, uint32_t b) { return lm[a] != lm[b] ? lm[a] < lm[b] : a < b; });
    EXPECT_EQ(detail::sortByLogM(lm, &left_out), expect);
    std::vector<uint32_t> all(n);
    for (uint32_t f = 0; f < n; ++f) all[f] = f;
    std::sort(all.begin(), all.end(), [&](uint32_t a, uint32_t b) { return lm[a] != lm[b] ? lm[a] < lm[b] : a < b; });
    EXPECT_EQ(detail::sortByLogM(lm), all);
  }
}

TEST(LogMetric, SameBitsAsTheDefinitionAndAreas) {
  // m = area * longest / shortest edge, computed plainly; the one-pass
  // metric must give the same doubles, and the same areas as faceAreas.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  Mesh m;
  for (int i = 0; i < 3000; ++i) m.positions.push_back({u(rng), u(rng), 0.01 * u(rng)});
  for (int i = 0; i < 3000; ++i)
    m.triangles.push_back({static_cast<uint32_t>(rng() % 3000), static_cast<uint32_t>(rng() % 3000),
                           static_cast<uint32_t>(rng() % 3000)});
  std::vector<double> lm, area;
  std::vector<uint32_t> deg;
  detail::logMetricAndArea(m, lm, &area, &deg);
  EXPECT_EQ(area, faceAreas(m));
  EXPECT_EQ(lm, logMetric(m));
  for (size_t f = 0; f < m.numFaces(); ++f) {
    const Vec3 &a = m.corner(f, 0), &b = m.corner(f, 1), &c = m.corner(f, 2);
    const double l0 = norm(b - a), l1 = norm(c - b), l2 = norm(a - c);
    const double lmin = std::min({l0, l1, l2}), lmax = std::max({l0, l1, l2});
    const double ar = 0.5 * norm(cross(b - a, c - a));
    const double expect = lmin > 0 && ar > 0 ? std::log(ar) + std::log(lmax / lmin) : kDegenerateLogM;
    EXPECT_EQ(lm[f], expect) << f;
  }
}

namespace {

// An indexed nu x nv grid of a parametric surface over [0,1]^2, two
// triangles per quad (shared vertices, so the faces are edge-adjacent).
template <class F>
Mesh gridSurface(uint32_t nu, uint32_t nv, F&& point) {
  Mesh m;
  for (uint32_t j = 0; j <= nv; ++j)
    for (uint32_t i = 0; i <= nu; ++i) m.positions.push_back(point(double(i) / nu, double(j) / nv));
  auto id = [&](uint32_t i, uint32_t j) { return j * (nu + 1) + i; };
  for (uint32_t j = 0; j < nv; ++j)
    for (uint32_t i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

size_t doublyCurvedCount(const Mesh& m, const SplitParams& p = {}) {
  const Mesh s = normalized(m);
  const Adjacency adj = buildAdjacency(s);
  return detail::doublyCurvedFaces(faceNormals(s), adj, p, std::vector<uint8_t>(s.numFaces(), 1)).size();
}

// The faces of gridSurface(nu, nv) off the grid's border, whose rings are
// whole, and how many of them the test finds.
size_t interiorFaces(uint32_t nu, uint32_t nv) { return 2 * size_t(nu - 2) * (nv - 2); }
size_t doublyCurvedInterior(const Mesh& m, uint32_t nu, uint32_t nv, const SplitParams& p = {}) {
  const Mesh s = normalized(m);
  const Adjacency adj = buildAdjacency(s);
  size_t n = 0;
  for (uint32_t f : detail::doublyCurvedFaces(faceNormals(s), adj, p, std::vector<uint8_t>(s.numFaces(), 1))) {
    const uint32_t i = (f / 2) % nu, j = (f / 2) / nu;
    n += i > 0 && i + 1 < nu && j > 0 && j + 1 < nv;
  }
  return n;
}

}  // namespace

// The doubly-curved test (SplitParams::doubly_curved_ratio) on grids as
// coarse as CAD exports mesh blends (15 degree cells): the normals of
// developable surfaces lie on one Gauss circle, whatever the triangle shape
// (plane, cylinder, cone, a sine extrusion); those of a sphere or torus
// patch do not. The test finds a spread of the normals of about 30 degrees
// or more around a face (the ratio grows with the square of the spread), so
// on these grids it takes nearly every face off the border, and most on it
// (a border face's ring is one-sided).
TEST(DoublyCurved, DevelopableNeverSphereAndTorusAlways) {
  const double pi = M_PI;
  const Mesh cylinder = gridSurface(12, 3, [&](double u, double v) {
    return Vec3{std::cos(u * pi), std::sin(u * pi), 2 * v};
  });
  const Mesh cone = gridSurface(12, 3, [&](double u, double v) {
    const double r = 1 + v;
    return Vec3{r * std::cos(u * pi), r * std::sin(u * pi), 1.5 * v};
  });
  const Mesh extrusion = gridSurface(16, 2, [&](double u, double v) {
    return Vec3{4 * u, 0.5 * std::sin(2 * pi * u), 3 * v};
  });
  const Mesh plane = gridSurface(6, 6, [&](double u, double v) { return Vec3{u, v * v, 0}; });
  EXPECT_EQ(doublyCurvedCount(cylinder), 0u);
  EXPECT_EQ(doublyCurvedCount(cone), 0u);
  EXPECT_EQ(doublyCurvedCount(extrusion), 0u);
  EXPECT_EQ(doublyCurvedCount(plane), 0u);
  SplitParams no_exemption;  // the circle test itself, not the plane facets' exemption
  no_exemption.doubly_curved_plane_faces = 0;
  EXPECT_EQ(doublyCurvedCount(plane, no_exemption), 0u);
  EXPECT_EQ(doublyCurvedCount(cylinder, no_exemption), 0u);

  const Mesh sphere = gridSurface(6, 6, [&](double u, double v) {
    const double lon = u * pi / 2, lat = (v - 0.5) * pi / 2;
    return Vec3{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  });
  const Mesh torus = gridSurface(12, 12, [&](double u, double v) {
    const double a = u * pi, b = v * pi - pi / 2;  // the outer half of the tube
    const double r = 3 + std::cos(b);
    return Vec3{r * std::cos(a), r * std::sin(a), std::sin(b)};
  });
  EXPECT_GE(doublyCurvedInterior(sphere, 6, 6), interiorFaces(6, 6) * 9 / 10);
  EXPECT_EQ(doublyCurvedInterior(torus, 12, 12), interiorFaces(12, 12));
  EXPECT_GE(doublyCurvedCount(sphere), sphere.numFaces() * 3 / 4);
  EXPECT_GE(doublyCurvedCount(torus), torus.numFaces() * 3 / 4);
  // A stricter ratio leaves the sphere: over a small spread any cap of
  // normals is near a plane.
  SplitParams strict;
  strict.doubly_curved_ratio = 0.5;
  EXPECT_EQ(doublyCurvedCount(sphere, strict), 0u);
}

// doubly_curved_plane_faces: a plane ringed by coarse fillets of two axes
// (x along one side, y along the next, 15 degree rows, the corner open).
// Near the corner a plane face's rings reach both fillets, whose normals lie
// on two great circles: off one circle, so without the exemption the circle
// test takes those plane faces. As plane facets (a coplanar patch of at
// least four faces) they are never tested; the fillet rows are two-triangle
// quads, still tested, and those away from the corner stay developable.
TEST(DoublyCurved, PlaneFacetsRingedByFilletsStayDevelopable) {
  const double pi = M_PI, r = 0.5;
  const uint32_t n = 6, rows = 6;
  Mesh m = gridSurface(n, n, [&](double u, double v) { return Vec3{u, v, 0}; });
  const size_t plane_faces = m.numFaces();
  auto append = [](Mesh& a, const Mesh& b) {
    const uint32_t base = static_cast<uint32_t>(a.positions.size());
    for (const Vec3& q : b.positions) a.positions.push_back(q);
    for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  };
  append(m, gridSurface(n, rows, [&](double u, double v) {  // along x, beyond y = 1
    const double t = v * pi / 2;
    return Vec3{u, 1 + r * std::sin(t), -r * (1 - std::cos(t))};
  }));
  append(m, gridSurface(rows, n, [&](double u, double v) {  // along y, beyond x = 1
    const double t = u * pi / 2;
    return Vec3{1 + r * std::sin(t), v, -r * (1 - std::cos(t))};
  }));
  const Mesh welded = weld(m).mesh;
  ASSERT_EQ(welded.numFaces(), m.numFaces());
  const Mesh s = normalized(welded);
  const Adjacency adj = buildAdjacency(s);
  const std::vector<uint8_t> all(s.numFaces(), 1);
  const std::vector<Vec3> normals = faceNormals(s);
  auto planeHits = [&](const SplitParams& p) {
    size_t k = 0;
    for (uint32_t f : detail::doublyCurvedFaces(normals, adj, p, all)) k += f < plane_faces;
    return k;
  };
  SplitParams no_exemption;
  no_exemption.doubly_curved_plane_faces = 0;
  EXPECT_GT(planeHits(no_exemption), 0u);  // the fixture has the case
  EXPECT_EQ(planeHits(SplitParams{}), 0u);
  // Fillet faces in the first half of each strip (far from the corner):
  // their rings hold one fillet and the plane, normals on one circle.
  size_t far_hits = 0;
  for (uint32_t f : detail::doublyCurvedFaces(normals, adj, SplitParams{}, all)) {
    if (f < plane_faces) continue;
    const size_t g = f - plane_faces, strip = 2 * size_t(n) * rows;
    if (g < strip) far_hits += (g / 2) % n < n / 2;           // along x: i is x
    else far_hits += ((g - strip) / 2) / rows < n / 2;        // along y: j is y
  }
  EXPECT_EQ(far_hits, 0u);
}

// The criterion itself on given normals: any number on one circle (a great
// one, a cylinder's, or a small one, a cone's) is not doubly curved; a cap
// of normals is, if it spreads above the floor; three never are.
TEST(DoublyCurved, OffOneGaussCircleOnGivenNormals) {
  const double pi = M_PI;
  auto unit = [](double theta, double phi) {  // polar angle theta from z
    return Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  };
  std::vector<Vec3> great, small, cap, tiny;
  for (int i = 0; i < 12; ++i) {
    great.push_back(unit(pi / 2, i * pi / 18));
    small.push_back(unit(pi / 3, i * pi / 18));
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      cap.push_back(unit(0.1 + 0.15 * i, 0.15 * j));
      tiny.push_back(unit(0.1 + 1e-4 * i, 1e-3 * j));  // spread far below doubly_curved_min_deg
    }
  auto all = [](const std::vector<Vec3>& v) {
    std::vector<uint32_t> f(v.size());
    for (uint32_t i = 0; i < f.size(); ++i) f[i] = i;
    return f;
  };
  const SplitParams p;
  EXPECT_FALSE(detail::offOneGaussCircle(great, all(great), p));
  EXPECT_FALSE(detail::offOneGaussCircle(small, all(small), p));
  EXPECT_TRUE(detail::offOneGaussCircle(cap, all(cap), p));
  EXPECT_FALSE(detail::offOneGaussCircle(tiny, all(tiny), p));
  EXPECT_FALSE(detail::offOneGaussCircle(cap, {0, 5, 15}, p));
}

// doubly_curved_min_deg: a finely meshed cylinder whose vertices are off its
// rulings (faces across three rulings tilt slightly off the Gauss circle)
// stays developable by the floor, and is taken without it.
TEST(DoublyCurved, TessellationNoiseStaysBelowTheFloor) {
  const double pi = M_PI;
  const uint32_t nu = 64, nv = 8;
  const Mesh cylinder = gridSurface(nu, nv, [&](double u, double v) {
    const double i = u * nu, j = v * nv;
    const double jitter = (i > 0 && i < nu) ? 0.3 * std::sin(7 * i + 3 * j) : 0.0;
    const double a = (i + jitter) / nu * pi / 2;
    return Vec3{std::cos(a), std::sin(a), 0.5 * v};
  });
  EXPECT_EQ(doublyCurvedCount(cylinder), 0u);
  SplitParams no_floor;
  no_floor.doubly_curved_min_deg = 0;
  EXPECT_GT(doublyCurvedCount(cylinder, no_floor), 0u);
}

// In the split: a coarse sphere cap on a cylinder, beside a finely meshed
// sphere. The line puts the fine sphere dense and the cylinder and the
// coarse cap (large triangles) sparse; the doubly-curved test then takes
// the cap. It sees neighbourhoods, not surfaces: the cylinder faces within
// doubly_curved_rings of the cap see the cap's normals too and go with it
// (a known cost, measured on the shared data as the sparse share's drop);
// the rows beyond stay sparse.
TEST(DoublyCurved, TakesACoarseCapAndOnlyTheNearRowsOfItsCylinder) {
  const double pi = M_PI;
  const uint32_t nu = 24, rows = 8;
  auto append = [](Mesh& m, const Mesh& part) {
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (const Vec3& p : part.positions) m.positions.push_back(p);
    for (const auto& t : part.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  };
  // Cylinder r = 1 along z in [-4, 0] in 8 rows; above it a cap up to 81
  // degrees of latitude in 4 rows, on the same u spacing.
  Mesh m = gridSurface(nu, rows, [&](double u, double v) {
    return Vec3{std::cos(2 * pi * u), std::sin(2 * pi * u), -4 + 4 * v};
  });
  const size_t cyl_faces = m.numFaces();
  append(m, gridSurface(nu, 4, [&](double u, double v) {
    const double lat = v * pi / 2 * 0.9;
    return Vec3{std::cos(lat) * std::cos(2 * pi * u), std::cos(lat) * std::sin(2 * pi * u), std::sin(lat)};
  }));
  const size_t coarse_faces = m.numFaces();
  append(m, gridSurface(96, 48, [&](double u, double v) {
    const double lon = 2 * pi * u, lat = (v - 0.5) * pi * 0.9;
    return Vec3{5 + std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  }));
  const Mesh welded = weld(m).mesh;
  ASSERT_EQ(welded.numFaces(), m.numFaces());
  const Mesh s = normalized(welded);
  const Adjacency adj = buildAdjacency(s);
  auto count = [&](const SplitResult& r, size_t a, size_t b) {
    size_t n = 0;
    for (size_t f = a; f < b; ++f) n += r.dense[f];
    return n;
  };
  const SplitParams defaults;
  const SplitResult on = splitSparseDense(s, adj);
  // Cylinder rows (2 nu faces each, row 0 at the bottom) farther from the
  // cap than the test's rings: all sparse.
  const size_t far_rows = rows - defaults.doubly_curved_rings;
  EXPECT_EQ(count(on, 0, 2 * nu * far_rows), 0u);
  // The cap, but for faces at its open top and its seam (one-sided rings).
  EXPECT_GE(count(on, cyl_faces, coarse_faces), (coarse_faces - cyl_faces) * 8 / 10);
  EXPECT_EQ(count(on, coarse_faces, s.numFaces()), s.numFaces() - coarse_faces);
  EXPECT_EQ(on.doubly_curved.size(), count(on, 0, coarse_faces));
  SplitParams off;
  off.doubly_curved_ratio = 0;
  const SplitResult r0 = splitSparseDense(s, adj, off);
  EXPECT_TRUE(r0.doubly_curved.empty());
  EXPECT_EQ(count(r0, 0, coarse_faces), 0u);  // the line alone leaves the cap sparse
  EXPECT_EQ(count(r0, coarse_faces, s.numFaces()), s.numFaces() - coarse_faces);
}
