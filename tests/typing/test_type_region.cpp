// Per-region typing (src/typing/type_region.cpp): the faces of each analytic
// surface type as it, with its exact radius (scaled frame).
#include <gtest/gtest.h>

#include <cmath>

#include "cadseg/synth.h"
#include "mesh_builder.h"
#include "typing/typing_util.h"

using namespace cadseg;

TEST(TypingTypeRegion, EachSegmentOfACylinderTypesAsItself) {
  const Fixture fx = cylinder(20, 40, 64);
  const Mesh s = normalized(fx.mesh);
  const FaceMetrics fm = faceMetrics(s);
  for (size_t g = 0; g < fx.numSegments(); ++g) {
    std::vector<uint32_t> faces;
    for (uint32_t f = 0; f < s.numFaces(); ++f)
      if (fx.segment[f] == int32_t(g)) faces.push_back(f);
    const Region r = typeFaces(s, fm, faces, {});
    EXPECT_EQ(r.type, fx.segment_prim[g].type) << g;
    EXPECT_EQ(r.faces, faces);
    if (r.type == SurfaceType::Cylinder) { EXPECT_NEAR(r.fit.radius, 0.5, 1e-6); }
  }
}

TEST(TypingTypeRegion, BoxAsOneRegionIsFreeformAndASideIsAPlane) {
  const Fixture fx = box();
  const Mesh s = normalized(fx.mesh);
  const FaceMetrics fm = faceMetrics(s);
  std::vector<uint32_t> all(s.numFaces()), side;
  for (uint32_t f = 0; f < s.numFaces(); ++f) {
    all[f] = f;
    if (fx.segment[f] == 0) side.push_back(f);
  }
  EXPECT_EQ(typeFaces(s, fm, all, {}).type, SurfaceType::Freeform);
  const Region r = typeFaces(s, fm, side, {});
  EXPECT_EQ(r.type, SurfaceType::Plane);
  EXPECT_NEAR(r.area, fx.segment_area[0] / (40.0 * 40.0), 1e-12);
}

// A narrow strip across a finely meshed torus's tube fits a cylinder within
// fit_rel_tol; its vertices lie on the torus exactly, so it types as the torus
// (exact_type_tol), and as the cylinder with that rule off.
TEST(TypingTypeRegion, FineTorusStripTypesAsTheTorusItLiesOnExactly) {
  const Fixture fx = torus(30, 10, 0.3);
  const Mesh s = normalized(fx.mesh);
  const FaceMetrics fm = faceMetrics(s);
  std::vector<uint32_t> strip;
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f) {
    const Vec3 c = (fx.mesh.corner(f, 0) + fx.mesh.corner(f, 1) + fx.mesh.corner(f, 2)) / 3.0;
    if (std::fabs(std::atan2(c.y, c.x)) < 1.0 * M_PI / 180.0) strip.push_back(f);
  }
  ASSERT_GT(strip.size(), 200u);
  const Region exact = typeFaces(s, fm, strip, {});
  EXPECT_EQ(exact.type, SurfaceType::Torus);
  TypingParams off;
  off.exact_type_tol = 0;
  EXPECT_EQ(typeFaces(s, fm, strip, off).type, SurfaceType::Cylinder);
}

// Three rows of a roll's inner side (a torus R 14.32, r 3, its tube turning
// 20 degrees over the rows) around 190 degrees of the axis, its four circles
// cut into 20, 37, 24 and 19 points as a mesher does (rows zipped between
// them), as one region: the normal lines of so narrow a band put the torus
// fit's start too far off (it ends near a sphere), a cone through the band
// has the axis, and the fit from there holds the vertices exactly
// (bench/modes' mode4_handle rolls).
TEST(TypingTypeRegion, NarrowTorusBandTypesAsItsTorusFromTheConesAxis) {
  test::MeshBuilder B;
  const double R = 14.32, r = 3, arc = 190.0 * M_PI / 180.0;
  const int count[4] = {20, 37, 24, 19};
  auto at = [&](int j, int i) {
    const double u = arc * i / (count[j] - 1), v = (20.0 * M_PI / 180.0) * j / 3;
    const double rho = R - r * std::cos(v);
    return Vec3{float(rho * std::cos(u)), float(rho * std::sin(u)), float(61.0 - r * std::sin(v))};  // as STL stores it
  };
  for (int j = 0; j < 3; ++j) {
    int a = 0, b = 0;  // zip circle j (a) and j + 1 (b) by the smaller next angle
    while (a < count[j] - 1 || b < count[j + 1] - 1) {
      const double na = a < count[j] - 1 ? double(a + 1) / (count[j] - 1) : 2.0;
      const double nb = b < count[j + 1] - 1 ? double(b + 1) / (count[j + 1] - 1) : 2.0;
      if (na <= nb) {
        B.tri(at(j, a), at(j, a + 1), at(j + 1, b));
        ++a;
      } else {
        B.tri(at(j, a), at(j + 1, b + 1), at(j + 1, b));
        ++b;
      }
    }
  }
  const Mesh s = normalized(B.mesh);
  const Region t = typeFaces(s, faceMetrics(s), test::allFaces(s), {});
  ASSERT_EQ(t.type, SurfaceType::Torus);
  EXPECT_LT(t.rms, 1e-7);
  const double k = norm(s.positions[0] - s.positions[1]) / norm(B.mesh.positions[0] - B.mesh.positions[1]);
  EXPECT_NEAR(t.fit.radius / k, R, 1e-4);
  EXPECT_NEAR(t.fit.radius2 / k, r, 1e-4);
}

// A plane 60 x 20 meshed as exporters mesh planes (vertices on its rims
// only: long triangles zipped across), with a fringe of its fillet's first
// row along one side (a cylinder r 3 tangent to it, the row turning 1.4
// degrees, as at ~1M triangles): the plane holds the vertices within the
// tolerance but the fringe fails plane_normal_deg, and a cylinder of a
// radius far beyond the part fits as loosely. With plane_fringe_share the
// region is the plane; three rows of the fillet alone stay its cylinder.
namespace {
using test::allFaces;

test::MeshBuilder plateWithFringe(int fillet_rows, bool plate) {
  test::MeshBuilder B;
  const double r = 3, step = 1.4 * M_PI / 180.0;
  auto fillet = [&](double x, int j) {  // row line j of the fillet along y = 20
    const double t = step * j;
    return Vec3{x, 20 + r * std::sin(t), -r + r * std::cos(t)};
  };
  for (int i = 0; i < 60; ++i) {
    const double x0 = i, x1 = i + 1;
    if (plate) {
      B.tri({x0, 0, 0}, {x1, 0, 0}, {x1, 20, 0});
      B.tri({x0, 0, 0}, {x1, 20, 0}, {x0, 20, 0});
    }
    for (int j = 0; j < fillet_rows; ++j) {
      B.tri(fillet(x0, j), fillet(x1, j), fillet(x1, j + 1));
      B.tri(fillet(x0, j), fillet(x1, j + 1), fillet(x0, j + 1));
    }
  }
  return B;
}
}  // namespace

TEST(TypingTypeRegion, APlaneWithAFringeOfItsFilletIsThePlane) {
  const test::MeshBuilder B = plateWithFringe(1, true);
  const Mesh s = normalized(B.mesh);
  const FaceMetrics fm = faceMetrics(s);
  const std::vector<uint32_t> all = allFaces(s);
  TypingParams off;
  off.plane_fringe_share = 0;
  const Region before = typeFaces(s, fm, all, off);
  ASSERT_EQ(before.type, SurfaceType::Cylinder);
  EXPECT_GT(before.fit.radius, 10.0);  // the part is 1 long (scaled frame)
  const Region r = typeFaces(s, fm, all, {});
  EXPECT_EQ(r.type, SurfaceType::Plane);
  EXPECT_GT(std::fabs(r.fit.axis.z), 0.99999);

  const test::MeshBuilder F = plateWithFringe(3, false);
  const Mesh fs = normalized(F.mesh);
  const Region c = typeFaces(fs, faceMetrics(fs), allFaces(fs), {});
  EXPECT_EQ(c.type, SurfaceType::Cylinder);
  const double k = norm(fs.positions[0] - fs.positions[1]) / norm(F.mesh.positions[0] - F.mesh.positions[1]);
  EXPECT_NEAR(c.fit.radius / k, 3.0, 1e-3);
}
