// Tests of the analytic fixtures (src/synth): topology (closed, conforming,
// consistently outward), ground truth (segment numbering, types, B-rep
// faces, the merging rule), geometry (vertices on their exact surfaces,
// areas within the chord error) and the CAD-like triangulation (planar
// faces use boundary vertices only).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/synth.h"
#include "cadseg/weld.h"
#include "test_util.h"

namespace {

using namespace cadseg;

double distToPrim(const Primitive& p, const Vec3& x) {
  switch (p.type) {
    case SurfaceType::Plane: return std::fabs(dot(p.axis, x) - p.offset);
    case SurfaceType::Cylinder: {
      const Vec3 q = x - p.point;
      return std::fabs(norm(q - p.axis * dot(q, p.axis)) - p.radius);
    }
    case SurfaceType::Cone: {
      const Vec3 q = x - p.point;
      const double along = dot(q, p.axis), rad = norm(q - p.axis * along);
      return std::fabs(rad * std::cos(p.angle) - along * std::sin(p.angle));
    }
    case SurfaceType::Sphere: return std::fabs(norm(x - p.point) - p.radius);
    case SurfaceType::Torus: {
      const Vec3 q = x - p.point;
      const double h = dot(q, p.axis), rad = norm(q - p.axis * h);
      return std::fabs(std::hypot(rad - p.radius, h) - p.radius2);
    }
    case SurfaceType::Freeform: return 0;
  }
  return 0;
}

bool samePrimitive(const Primitive& a, const Primitive& b, double tol) {
  if (a.type != b.type) return false;
  const double ang = 1e-6;
  switch (a.type) {
    case SurfaceType::Plane:
      return angleBetween(a.axis, b.axis) < ang && std::fabs(a.offset - b.offset) < tol;
    case SurfaceType::Cylinder:
      return std::min(angleBetween(a.axis, b.axis), angleBetween(a.axis, -b.axis)) < ang &&
             std::fabs(a.radius - b.radius) < tol && distToPrim(Primitive{SurfaceType::Cylinder, a.point, a.axis, 0},
                                                                b.point) < tol;
    default: return norm(a.point - b.point) < tol && std::fabs(a.radius - b.radius) < tol;
  }
}

struct EdgeStats {
  size_t edges = 0, boundary = 0, non_manifold = 0, same_direction = 0;
};

EdgeStats edgeStats(const Mesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<int>> e;  // +1: a->b with a<b, -1: reverse
  for (const Tri& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = t[c], b = t[(c + 1) % 3];
      e[{std::min(a, b), std::max(a, b)}].push_back(a < b ? 1 : -1);
    }
  EdgeStats s;
  s.edges = e.size();
  for (const auto& [k, v] : e) {
    if (v.size() == 1) ++s.boundary;
    if (v.size() > 2) ++s.non_manifold;
    if (v.size() == 2 && v[0] == v[1]) ++s.same_direction;
  }
  return s;
}

double signedVolume(const Mesh& m) {
  double v = 0;
  for (size_t f = 0; f < m.numFaces(); ++f) v += dot(m.corner(f, 0), cross(m.corner(f, 1), m.corner(f, 2)));
  return v / 6;
}

double diag(const Mesh& m) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : m.positions)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  return norm(hi - lo);
}

// Every structural property a fixture promises. closed_sign: +1 closed and
// outward, -1 closed and inward (cavities).
// interior_plane_vertices: vertices inside planar faces that are allowed
// (the cell corners of the plates' cell-by-cell triangulation).
void checkFixture(const Fixture& f, int closed_sign = +1, double area_tol = 0.03, size_t interior_plane_vertices = 0) {
  SCOPED_TRACE(f.name);
  const Mesh& m = f.mesh;
  const size_t F = m.numFaces();
  ASSERT_GT(F, 0u);
  ASSERT_EQ(f.segment.size(), F);
  ASSERT_EQ(f.type.size(), F);
  ASSERT_EQ(f.brep_face.size(), F);
  ASSERT_EQ(f.segment_area.size(), f.segment_prim.size());
  const double D = diag(m);

  // Welded: no two vertices at the same position; every vertex used.
  {
    std::set<std::tuple<double, double, double>> seen;
    for (const Vec3& p : m.positions) EXPECT_TRUE(seen.insert({p.x, p.y, p.z}).second) << "duplicate vertex";
    std::vector<char> used(m.numVertices(), 0);
    for (const Tri& t : m.triangles)
      for (uint32_t v : t) {
        ASSERT_LT(v, m.numVertices());
        used[v] = 1;
      }
    EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "unused vertices";
  }
  // No degenerate triangles.
  size_t degenerate = 0;
  for (size_t i = 0; i < F; ++i) {
    const Tri& t = m.triangles[i];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || faceArea(m, i) <= 1e-10 * D * D) ++degenerate;
  }
  EXPECT_EQ(degenerate, 0u);
  // Closed, manifold, consistently oriented, outward.
  const EdgeStats es = edgeStats(m);
  EXPECT_EQ(es.boundary, 0u);
  EXPECT_EQ(es.non_manifold, 0u);
  EXPECT_EQ(es.same_direction, 0u);
  EXPECT_GT(closed_sign * signedVolume(m), 0.0);

  // Segment ids 0-based, numbered by first triangle; B-rep faces likewise
  // and contiguous; every face lies in one segment; types agree.
  int next_seg = 0;
  uint32_t next_face = 0;
  std::vector<int> face_seg;
  for (size_t i = 0; i < F; ++i) {
    const int s = f.segment[i];
    ASSERT_GE(s, 0);
    ASSERT_LT(static_cast<size_t>(s), f.numSegments());
    if (s == next_seg) ++next_seg;
    EXPECT_LT(s, next_seg) << "segment ids must be numbered by first triangle";
    EXPECT_EQ(f.type[i], f.segment_prim[s].type);
    const uint32_t b = f.brep_face[i];
    if (b == next_face) {
      ++next_face;
      face_seg.push_back(s);
    } else {
      EXPECT_EQ(b + 1, next_face) << "B-rep faces must be contiguous and numbered by first triangle";
    }
    ASSERT_LT(b, face_seg.size());
    EXPECT_EQ(face_seg[b], s);
  }
  EXPECT_EQ(static_cast<size_t>(next_seg), f.numSegments());

  // Vertices on their segment's exact surface.
  double worst = 0;
  for (size_t i = 0; i < F; ++i)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, distToPrim(f.segment_prim[f.segment[i]], m.corner(i, c)));
  EXPECT_LT(worst, 1e-9 * D);

  // Areas against the analytic ones (chord error of the facets).
  std::vector<double> area(f.numSegments(), 0);
  for (size_t i = 0; i < F; ++i) area[f.segment[i]] += faceArea(m, i);
  for (size_t s = 0; s < area.size(); ++s)
    EXPECT_NEAR(area[s], f.segment_area[s], area_tol * f.segment_area[s]) << "segment " << s;

  // Segments are connected, and adjacent distinct segments are distinct
  // surfaces (the ground-truth merging rule).
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> edge_faces;
  for (size_t i = 0; i < F; ++i)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = m.triangles[i][c], b = m.triangles[i][(c + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<uint32_t>(i));
    }
  std::vector<uint32_t> parent(F);
  for (size_t i = 0; i < F; ++i) parent[i] = static_cast<uint32_t>(i);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [e, fs] : edge_faces) {
    if (fs.size() != 2) continue;
    const int s0 = f.segment[fs[0]], s1 = f.segment[fs[1]];
    if (s0 == s1)
      parent[find(fs[0])] = find(fs[1]);
    else
      EXPECT_FALSE(samePrimitive(f.segment_prim[s0], f.segment_prim[s1], 1e-6 * D))
          << "adjacent segments " << s0 << " and " << s1 << " are one surface: merge them";
  }
  std::vector<int64_t> root(f.numSegments(), -1);
  for (size_t i = 0; i < F; ++i) {
    const int s = f.segment[i];
    if (root[s] < 0) root[s] = find(static_cast<uint32_t>(i));
    EXPECT_EQ(root[s], static_cast<int64_t>(find(static_cast<uint32_t>(i)))) << "segment " << s << " not connected";
    if (root[s] != static_cast<int64_t>(find(static_cast<uint32_t>(i)))) break;
  }

  // CAD-like: planar faces have no interior vertices (each vertex of a
  // planar face is shared with another B-rep face).
  std::vector<int64_t> first_face(m.numVertices(), -1);
  std::vector<char> multi(m.numVertices(), 0);
  for (size_t i = 0; i < F; ++i)
    for (uint32_t v : m.triangles[i]) {
      if (first_face[v] < 0)
        first_face[v] = f.brep_face[i];
      else if (first_face[v] != f.brep_face[i])
        multi[v] = 1;
    }
  std::set<uint32_t> interior;
  for (size_t i = 0; i < F; ++i)
    if (f.type[i] == SurfaceType::Plane)
      for (uint32_t v : m.triangles[i])
        if (!multi[v]) interior.insert(v);
  EXPECT_EQ(interior.size(), interior_plane_vertices) << "planar faces must use boundary vertices only";
}

std::map<SurfaceType, int> typeCounts(const Fixture& f) {
  std::map<SurfaceType, int> c;
  for (const Primitive& p : f.segment_prim) ++c[p.type];
  return c;
}

using ST = SurfaceType;

TEST(Synth, Box) {
  const Fixture f = box();
  checkFixture(f, 1, 1e-12);
  EXPECT_EQ(f.mesh.numFaces(), 12u);
  EXPECT_EQ(f.mesh.numVertices(), 8u);
  EXPECT_EQ(f.numSegments(), 6u);
  EXPECT_NEAR(signedVolume(f.mesh), 40.0 * 30 * 20, 1e-9);
}

TEST(Synth, Prism8) {
  const Fixture f = prism(8);
  checkFixture(f, 1, 1e-9);
  EXPECT_EQ(f.mesh.numFaces(), 28u);
  EXPECT_EQ(typeCounts(f)[ST::Plane], 10);
}

TEST(Synth, Cylinder256) {
  const Fixture f = cylinder();
  checkFixture(f);
  EXPECT_EQ(f.numSegments(), 3u);
  EXPECT_EQ(typeCounts(f)[ST::Cylinder], 1);
  EXPECT_EQ(f.mesh.numFaces(), 2u * 256 + 2u * 254);
  // Two half B-rep faces, one segment.
  std::set<uint32_t> cyl_faces;
  for (size_t i = 0; i < f.mesh.numFaces(); ++i)
    if (f.type[i] == ST::Cylinder) cyl_faces.insert(f.brep_face[i]);
  EXPECT_EQ(cyl_faces.size(), 2u);
}

TEST(Synth, CylinderFineAndConcave) {
  checkFixture(makeFixture("cylinder_fine"));
  checkFixture(makeFixture("cylinder_fine_concave"), -1);
}

TEST(Synth, ConeFrustum) {
  const Fixture f = coneFrustum();
  checkFixture(f);
  EXPECT_EQ(typeCounts(f)[ST::Cone], 1);
  EXPECT_EQ(typeCounts(f)[ST::Plane], 2);
  checkFixture(coneFrustum(5, 12, 10, 48));  // widening upwards
}

TEST(Synth, ShallowConeAndRotated) {
  const Fixture c = makeFixture("cone_shallow");
  checkFixture(c);
  EXPECT_NEAR(c.segment_prim[1].angle * 180 / M_PI, 1.432, 0.001);
  const Fixture r = makeFixture("filleted_block_rotated");
  checkFixture(r);
  const Fixture o = makeFixture("filleted_block");
  EXPECT_EQ(r.segment, o.segment);
  EXPECT_NEAR(signedVolume(r.mesh), signedVolume(o.mesh), 1e-9 * signedVolume(o.mesh));
}

TEST(Synth, SteppedShaft) {
  const Fixture f = steppedShaft();
  checkFixture(f);
  EXPECT_EQ(typeCounts(f)[ST::Cylinder], 2);
  EXPECT_EQ(typeCounts(f)[ST::Plane], 3);
}

TEST(Synth, SphereAndTorus) {
  for (bool concave : {false, true}) {
    const Fixture s = sphere(10, 0, concave);
    checkFixture(s, concave ? -1 : 1);
    EXPECT_EQ(s.numSegments(), 1u);
    const Fixture t = torus(30, 10, 0, concave);
    checkFixture(t, concave ? -1 : 1);
    EXPECT_EQ(t.numSegments(), 1u);
  }
  // Edge length about 0.1 R.
  const Fixture s = sphere(10);
  double sum = 0, lo = 1e9, hi = 0;
  for (size_t i = 0; i < s.mesh.numFaces(); ++i) {
    const double e = norm(s.mesh.corner(i, 1) - s.mesh.corner(i, 0));
    sum += e;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  const double mean = sum / s.mesh.numFaces();
  EXPECT_NEAR(mean, 1.0, 0.25);
  EXPECT_GT(lo, 0.5);
  EXPECT_LT(hi, 1.5);
}

// Cell corners inside the top and bottom faces of a holes_x x holes_y plate.
size_t cellCorners(const PlateParams& p) { return 2u * (p.holes_x - 1) * (p.holes_y - 1); }

TEST(Synth, CapsuleSpherePatches) {
  const Fixture f = capsule();
  checkFixture(f);
  auto c = typeCounts(f);
  EXPECT_EQ(c[ST::Sphere], 2);
  EXPECT_EQ(c[ST::Cylinder], 1);
}

TEST(Synth, PlateWithHoles) {
  const Fixture f = plateWithHoles();
  checkFixture(f, 1, 0.03, cellCorners(PlateParams{}));
  EXPECT_EQ(typeCounts(f)[ST::Cylinder], 12);
  EXPECT_EQ(typeCounts(f)[ST::Plane], 6);
}

TEST(Synth, PlateFeatures) {
  PlateParams p;
  p.countersinks = 3;
  p.counterbores = 3;
  p.bosses = 3;
  const Fixture f = plateWithHoles(p);
  checkFixture(f, 1, 0.03, cellCorners(p));
  auto c = typeCounts(f);
  EXPECT_EQ(c[ST::Cone], 3);
  EXPECT_EQ(c[ST::Cylinder], 3 + 6 + 3 + 3);
  EXPECT_EQ(c[ST::Plane], 6 + 3 + 3);
  for (const Primitive& pr : f.segment_prim)
    if (pr.type == ST::Cone) { EXPECT_NEAR(pr.angle, M_PI / 4, 1e-12); }
}

TEST(Synth, Countersink) {
  const Fixture f = makeFixture("countersink");
  checkFixture(f);
  auto c = typeCounts(f);
  EXPECT_EQ(c[ST::Cone], 1);
  EXPECT_EQ(c[ST::Cylinder], 1);
}

TEST(Synth, TwinHolesTouch) {
  const Fixture f = twinHoles();
  checkFixture(f);
  EXPECT_EQ(typeCounts(f)[ST::Cylinder], 2);
  // The two cylinder segments share edges.
  std::map<std::pair<uint32_t, uint32_t>, std::set<int>> e;
  for (size_t i = 0; i < f.mesh.numFaces(); ++i)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = f.mesh.triangles[i][c], b = f.mesh.triangles[i][(c + 1) % 3];
      e[{std::min(a, b), std::max(a, b)}].insert(f.segment[i]);
    }
  int shared = 0;
  for (const auto& [k, s] : e) {
    if (s.size() != 2) continue;
    if (f.segment_prim[*s.begin()].type == ST::Cylinder && f.segment_prim[*s.rbegin()].type == ST::Cylinder) ++shared;
  }
  EXPECT_EQ(shared, 2);
}

TEST(Synth, ScalePlate) {
  const auto t0 = std::chrono::steady_clock::now();
  const Fixture f = plateWithHoles(scalePlateParams());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(secs, 2.0);
  checkFixture(f, 1, 0.03, cellCorners(scalePlateParams()));
  auto c = typeCounts(f);
  EXPECT_EQ(c[ST::Cylinder], 1000);
  EXPECT_EQ(c[ST::Cone], 200);
  EXPECT_EQ(c[ST::Plane], 6);
}

TEST(Synth, RadialHoles300Axes) {
  const Fixture f = radialHoles();
  checkFixture(f);
  auto c = typeCounts(f);
  EXPECT_EQ(c[ST::Cylinder], 300);
  EXPECT_EQ(c[ST::Plane], 602);
  std::vector<Vec3> axes;
  for (const Primitive& p : f.segment_prim)
    if (p.type == ST::Cylinder) axes.push_back(p.axis);
  for (size_t i = 0; i < axes.size(); ++i)
    for (size_t j = i + 1; j < axes.size(); ++j)
      ASSERT_GT(std::min(angleBetween(axes[i], axes[j]), angleBetween(axes[i], -axes[j])), 0.5 * M_PI / 180);
}

TEST(Synth, FilletBlockSection5) {
  const Fixture f = filletedBlock();
  checkFixture(f);
  auto c = typeCounts(f);
  EXPECT_EQ(c[ST::Plane], 7);
  EXPECT_EQ(c[ST::Cylinder], 13);
  EXPECT_EQ(c[ST::Sphere], 8);
  EXPECT_EQ(c[ST::Torus], 1);
  EXPECT_EQ(f.numSegments(), 29u);
  for (const Primitive& p : f.segment_prim) {
    if (p.type == ST::Sphere) { EXPECT_DOUBLE_EQ(p.radius, 5); }
    if (p.type == ST::Torus) {
      EXPECT_DOUBLE_EQ(p.radius, 12);
      EXPECT_DOUBLE_EQ(p.radius2, 3);
    }
  }
  // Blends have small regular triangles: longest edge below 2.5 mm.
  for (size_t i = 0; i < f.mesh.numFaces(); ++i) {
    const ST t = f.type[i];
    if (t != ST::Sphere && t != ST::Torus && !(t == ST::Cylinder && f.segment_prim[f.segment[i]].radius == 5))
      continue;
    for (int k = 0; k < 3; ++k) ASSERT_LT(norm(f.mesh.corner(i, k) - f.mesh.corner(i, (k + 1) % 3)), 2.5);
  }
  // Outer volume of the rounded block plus boss, within the chord error.
  const double R = 5, box_v = 100.0 * 60 * 40;
  const double edges = 4 * (100 - 2 * R + 60 - 2 * R + 40 - 2 * R) * R * R * (1 - M_PI / 4);
  const double corners = 8 * R * R * R * (1 - M_PI / 6);
  // Boss: the torus fillet removes a spandrel of area 9 (1 - pi/4) whose
  // centroid lies 0.5 / (1 - pi/4) outside the torus centre circle (Pappus).
  const double boss = M_PI * 15 * 15 * 20 - 2 * M_PI * (12 + 0.5 / (1 - M_PI / 4)) * 9 * (1 - M_PI / 4);
  EXPECT_NEAR(signedVolume(f.mesh), box_v - edges - corners + boss, 0.002 * box_v);
}

TEST(Synth, FilletBlockVariants) {
  const Fixture a = makeFixture("filleted_block_plain");
  checkFixture(a);
  EXPECT_EQ(a.numSegments(), 26u);
  const Fixture b = makeFixture("filleted_block");
  checkFixture(b);
  auto c = typeCounts(b);
  EXPECT_EQ(b.numSegments(), 31u);
  EXPECT_EQ(c[ST::Cone], 1);
  EXPECT_EQ(c[ST::Cylinder], 14);
  // The blend segments are those of the section 5 fixture.
  const Fixture s5 = filletedBlock();
  std::vector<Primitive> blends_a, blends_b;
  for (const Primitive& p : s5.segment_prim)
    if (p.type == ST::Sphere || p.type == ST::Torus) blends_a.push_back(p);
  for (const Primitive& p : b.segment_prim)
    if (p.type == ST::Sphere || p.type == ST::Torus) blends_b.push_back(p);
  ASSERT_EQ(blends_a.size(), blends_b.size());
  for (size_t i = 0; i < blends_a.size(); ++i) EXPECT_TRUE(samePrimitive(blends_a[i], blends_b[i], 1e-12));
}

TEST(Synth, CatalogAndGroundTruthFile) {
  const auto& cat = fixtureCatalog();
  ASSERT_FALSE(cat.empty());
  EXPECT_EQ(cat.front().name, "filleted_block");
  EXPECT_THROW(makeFixture("no_such_part"), Error);
  for (const auto& e : cat) {
    if (e.name == "plate_1m" || e.name == "plate_1000_holes") continue;  // covered elsewhere / slow
    const Fixture f = e.make();
    EXPECT_FALSE(e.description.empty());
    const bool grid_plate = e.name.rfind("plate_", 0) == 0;  // the 4 x 3 default grid
    checkFixture(f, e.name.find("concave") != std::string::npos ? -1 : 1, 0.03,
                 grid_plate ? cellCorners(PlateParams{}) : 0);
  }
  const Fixture f = box();
  const std::string gt = encodeGroundTruth(f);
  std::istringstream in(gt);
  std::string line;
  size_t lines = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    int seg;
    std::string type;
    unsigned face;
    ASSERT_TRUE(ls >> seg >> type >> face) << line;
    EXPECT_EQ(seg, f.segment[lines]);
    EXPECT_EQ(type, "plane");
    EXPECT_EQ(face, f.brep_face[lines]);
    ++lines;
  }
  EXPECT_EQ(lines, f.mesh.numFaces());
  const auto dir = std::filesystem::temp_directory_path() / "cadseg_synth_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "box.gt.txt").string();
  writeGroundTruth(path, f);
  std::ifstream r(path);
  std::stringstream ss;
  ss << r.rdbuf();
  EXPECT_EQ(ss.str(), gt);
  std::filesystem::remove_all(dir);
}

TEST(Synth, Deterministic) {
  const Fixture a = filletedBlock(), b = filletedBlock();
  ASSERT_EQ(a.mesh.numVertices(), b.mesh.numVertices());
  EXPECT_EQ(std::memcmp(a.mesh.positions.data(), b.mesh.positions.data(), a.mesh.numVertices() * sizeof(Vec3)), 0);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.segment, b.segment);
}

TEST(Synth, ChordTolerance) {
  EXPECT_EQ(facetsForChordTolerance(10, 10, 8), 8);
  const int n = facetsForChordTolerance(10, 0.01);
  EXPECT_LE(10 * (1 - std::cos(M_PI / n)), 0.01);
  EXPECT_GT(10 * (1 - std::cos(M_PI / (n - 1))), 0.01);
  EXPECT_THROW(plateWithHoles([] {
                 PlateParams p;
                 p.hole_radius = 50;
                 return p;
               }()),
               Error);
}

}  // namespace

// With the library's adjacency and mesh facts (the same conventions as
// `cadseg info`), and the demo command end to end.
namespace {

TEST(Synth, MeshInfoOfFixtures) {
  for (const char* name : {"filleted_block", "plate_mixed", "twin_holes", "radial_holes_300", "capsule"}) {
    SCOPED_TRACE(name);
    const cadseg::Fixture f = cadseg::makeFixture(name);
    const cadseg::Adjacency adj = cadseg::buildAdjacency(f.mesh);
    const cadseg::MeshInfo info = cadseg::meshInfo(f.mesh, adj);
    EXPECT_EQ(info.boundary_edges, 0u);
    EXPECT_EQ(info.non_manifold_edges, 0u);
    EXPECT_EQ(info.degenerate_triangles, 0u);
    EXPECT_EQ(info.inconsistent_pairs, 0u);
    EXPECT_EQ(info.components, 1u);
    EXPECT_EQ(info.sliver_triangles, 0u);  // smallest angle >= 0.01 degrees
  }
}

TEST(Synth, DemoCommandWritesStlAndGroundTruth) {
  cadseg::test::TempDir dir;
  std::string out;
  ASSERT_EQ(cadseg::test::runCommand(cadseg::test::cadsegBinary() + " demo --out " + dir.path.string(), &out), 0)
      << out;
  const cadseg::Fixture f = cadseg::makeFixture(cadseg::fixtureCatalog().front().name);
  const std::string stl = dir.file(f.name + ".stl"), gt = dir.file(f.name + ".gt.txt");
  // The STL welds back (exact positions, float32) to the same mesh.
  const cadseg::ReadResult r = cadseg::readMesh(stl);
  const cadseg::Mesh m = cadseg::weld(r.mesh).mesh;
  ASSERT_EQ(m.numFaces(), f.mesh.numFaces());
  EXPECT_EQ(m.numVertices(), f.mesh.numVertices());
  const cadseg::MeshInfo info = cadseg::meshInfo(m, cadseg::buildAdjacency(m));
  EXPECT_EQ(info.boundary_edges, 0u);
  EXPECT_EQ(info.non_manifold_edges, 0u);
  EXPECT_EQ(info.degenerate_triangles, 0u);
  const cadseg::Labels l = cadseg::readLabels(gt, 2);
  ASSERT_EQ(l.ids.size(), f.mesh.numFaces());
  for (size_t i = 0; i < l.ids.size(); ++i) ASSERT_EQ(l.ids[i], f.segment[i]);
  EXPECT_NE(cadseg::test::runCommand(cadseg::test::cadsegBinary() + " demo --out " + dir.path.string() +
                                     " --part no_such_part", &out), 0);
  EXPECT_NE(out.find("known parts"), std::string::npos);
  ASSERT_EQ(cadseg::test::runCommand(cadseg::test::cadsegBinary() + " demo --list", &out), 0);
  EXPECT_NE(out.find("plate_1000_holes"), std::string::npos);
}

}  // namespace
