// Planes closer than the merging can tell (src/typing/split_planes.cpp): a
// roof of three planes meeting at kinks of a tenth of a degree, passed to
// typing as one region, comes out as its three planes (one with the pass
// off); an exact plane, and a gently curved sheet typed plane whose faces
// are coplanar with none of their neighbours, stay one region. A curve of
// two exact facets is two planes unless a neighbour meets it smoothly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh_builder.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

// Three planes along x, each 1 long and 1 wide, sloping 0, kink and 2 x kink
// degrees and meeting edge to edge (a polyline profile extruded along y);
// each a grid of cols x 2 cells of two triangles. GT segment = plane.
test::MeshBuilder roof(double kink_deg, int cols) {
  test::MeshBuilder B;
  double x0 = 0, z0 = 0;
  for (int k = 0; k < 3; ++k) {
    const int seg = B.segment(SurfaceType::Plane);
    const double a = k * kink_deg * M_PI / 180.0;
    for (int i = 0; i < cols; ++i) {
      const double s0 = double(i) / cols, s1 = double(i + 1) / cols;
      const Vec3 p0{x0 + s0 * std::cos(a), 0, z0 + s0 * std::sin(a)};
      const Vec3 p1{x0 + s1 * std::cos(a), 0, z0 + s1 * std::sin(a)};
      for (int j = 0; j < 2; ++j) {
        const double y0 = 0.5 * j, y1 = 0.5 * (j + 1);
        B.quad({p0.x, y0, p0.z}, {p1.x, y0, p1.z}, {p1.x, y1, p1.z}, {p0.x, y1, p0.z}, seg);
      }
    }
    x0 += std::cos(a);
    z0 += std::sin(a);
  }
  return B;
}

std::vector<Region> typedAsOne(const Mesh& m, const TypingParams& p = {}) {
  const Mesh s = normalized(m);
  const Adjacency adj = buildAdjacency(s);
  std::vector<int32_t> rof(s.numFaces(), 0);
  std::vector<Region> regions(1);
  test::runTyping(s, adj, rof, regions, p);
  return regions;
}

// A polyline profile in the xz plane extruded 2 along y in 4 rows of
// quads; piece k (from point k to k + 1) is region and GT segment region[k].
struct Profile {
  test::MeshBuilder B;
  std::vector<int32_t> rof;
};
Profile extrude(const std::vector<Vec3>& pts, const std::vector<int>& region, const std::vector<SurfaceType>& types) {
  Profile pr;
  for (SurfaceType t : types) pr.B.segment(t);
  for (size_t k = 0; k + 1 < pts.size(); ++k)
    for (int j = 0; j < 4; ++j) {
      const double y0 = 0.5 * j, y1 = 0.5 * (j + 1);
      const Vec3 &a = pts[k], &b = pts[k + 1];
      pr.B.quad({a.x, y0, a.z}, {b.x, y0, b.z}, {b.x, y1, b.z}, {a.x, y1, a.z}, region[k]);
    }
  for (int g : pr.B.gt) pr.rof.push_back(g);
  return pr;
}

std::vector<Region> typed(Profile& pr, const TypingParams& p = {}) {
  const Mesh s = normalized(pr.B.mesh);
  const Adjacency adj = buildAdjacency(s);
  int32_t n = 0;
  for (int32_t r : pr.rof) n = std::max(n, r + 1);
  std::vector<Region> regions(static_cast<size_t>(n));
  std::vector<int32_t> rof = pr.rof;
  test::runTyping(s, adj, rof, regions, p);
  return regions;
}

Vec3 at(double x, double z) { return {x, 0, z}; }

}  // namespace

// Two facets 19° apart between walls they meet at about 80° (a V-shaped
// machining step, as mfcad parts have): they fit a cylinder exactly, as
// any two facets do, and nothing beside them continues a curve: two planes.
TEST(TypingSplitPlanes, TwoFacetsBetweenSharpEdgesAreTwoPlanes) {
  const double rise = std::tan(9.6 * M_PI / 180.0);
  Profile pr = extrude({at(0, -1), at(0, 0), at(1, rise), at(2, 0), at(2, -1)}, {0, 1, 1, 2},
                       {SurfaceType::Plane, SurfaceType::Plane, SurfaceType::Plane});
  TypingParams off;
  off.split_two_facet_curves = false;
  const std::vector<Region> joined = typed(pr, off);
  ASSERT_EQ(joined.size(), 3u);  // the case the rule is for: the facets typed one cylinder
  EXPECT_EQ(joined[1].type, SurfaceType::Cylinder);
  const std::vector<Region> rs = typed(pr);
  ASSERT_EQ(rs.size(), 4u);
  for (const Region& r : rs) {
    EXPECT_EQ(r.type, SurfaceType::Plane);
    EXPECT_EQ(r.faces.size(), 8u);
  }
}

// A 40° blend in two facets (10° and 30°) between the planes it joins,
// meeting them across 10° turns, half its own 20°: a cylinder still.
TEST(TypingSplitPlanes, TwoFacetsMeetingTheirNeighboursSmoothlyStayACylinder) {
  auto dir = [](double deg) { return Vec3{std::cos(deg * M_PI / 180.0), 0, std::sin(deg * M_PI / 180.0)}; };
  const Vec3 p1 = at(0, 0), p2 = p1 + dir(10) * 0.5, p3 = p2 + dir(30) * 0.5, p4 = p3 + dir(40) * 1.5;
  Profile pr = extrude({at(-1.5, 0), p1, p2, p3, p4}, {0, 1, 1, 2},
                       {SurfaceType::Plane, SurfaceType::Cylinder, SurfaceType::Plane});
  const std::vector<Region> rs = typed(pr);
  ASSERT_EQ(rs.size(), 3u);
  EXPECT_EQ(rs[0].type, SurfaceType::Plane);
  EXPECT_EQ(rs[1].type, SurfaceType::Cylinder);
  EXPECT_EQ(rs[2].type, SurfaceType::Plane);
}

TEST(TypingSplitPlanes, NearCoplanarPlanesComeApart) {
  for (int cols : {1, 4}) {
    const test::MeshBuilder B = roof(0.1, cols);
    TypingParams off;
    off.split_planes = false;
    const std::vector<Region> joined = typedAsOne(B.mesh, off);
    ASSERT_EQ(joined.size(), 1u) << cols;  // the case the pass is for: one plane within the tolerance
    ASSERT_EQ(joined[0].type, SurfaceType::Plane);
    const std::vector<Region> rs = typedAsOne(B.mesh);
    ASSERT_EQ(rs.size(), 3u) << cols;
    for (const Region& r : rs) {
      EXPECT_EQ(r.type, SurfaceType::Plane);
      ASSERT_EQ(r.faces.size(), size_t(4 * cols));
      for (uint32_t f : r.faces) EXPECT_EQ(B.gt[f], B.gt[r.faces[0]]) << "face " << f;
    }
  }
}

TEST(TypingSplitPlanes, AnExactPlaneStaysWhole) {
  const test::MeshBuilder B = roof(0.0, 4);
  const std::vector<Region> rs = typedAsOne(B.mesh);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].type, SurfaceType::Plane);
  EXPECT_EQ(rs[0].faces.size(), B.mesh.numFaces());  // the region handed on whole, not emptied
}

TEST(TypingSplitPlanes, AGentlyCurvedSheetTypedPlaneStaysWhole) {
  // z = 2e-4 sin(5x) cos(4y) on an 8 x 8 grid: a plane within the typing
  // tolerance, but no two neighbouring faces coplanar to CAD precision.
  test::MeshBuilder B;
  auto z = [](double x, double y) { return 2e-4 * std::sin(5 * x) * std::cos(4 * y); };
  const int n = 8;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = double(i) / n, x1 = double(i + 1) / n, y0 = double(j) / n, y1 = double(j + 1) / n;
      B.quad({x0, y0, z(x0, y0)}, {x1, y0, z(x1, y0)}, {x1, y1, z(x1, y1)}, {x0, y1, z(x0, y1)});
    }
  const std::vector<Region> rs = typedAsOne(B.mesh);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].type, SurfaceType::Plane);
  EXPECT_EQ(rs[0].faces.size(), B.mesh.numFaces());
}
