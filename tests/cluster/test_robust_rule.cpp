// Beyond the paper (src/cluster/robust_rule.cpp): the doubly-curved test
// and the Gauss-circle criterion behind it.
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
