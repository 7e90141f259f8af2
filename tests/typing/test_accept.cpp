// Acceptance tests of typing (src/typing/accept.cpp) on fixtures with known
// facet angles.
#include <gtest/gtest.h>

#include <cmath>

#include "cadseg/synth.h"
#include "mesh_builder.h"
#include "typing/accept.h"
#include "typing/typing_util.h"

using namespace cadseg;
using namespace cadseg::typing;

namespace {

std::vector<uint32_t> facesOf(const Fixture& fx, SurfaceType t) {
  std::vector<uint32_t> out;
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f)
    if (fx.type[f] == t) out.push_back(f);
  return out;
}

}  // namespace

TEST(TypingAccept, PlaneNormalsAgreeOnOneSideOnly) {
  const Fixture fx = box();
  const FaceMetrics fm = faceMetrics(fx.mesh);
  std::vector<uint32_t> side, two;
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f)
    if (fx.segment[f] == 0) side.push_back(f);
  const Vec3 n = fm.normal[side[0]];
  // The side and one perpendicular to it.
  two = side;
  for (uint32_t f = 0; f < fx.mesh.numFaces() && two.size() == side.size(); ++f)
    if (std::abs(dot(fm.normal[f], n)) < 1e-12) two.push_back(f);
  EXPECT_TRUE(planeNormalsAgree(fm, side, n, 0.5));
  EXPECT_TRUE(planeNormalsAgree(fm, side, n * -1.0, 0.5));  // either orientation
  EXPECT_FALSE(planeNormalsAgree(fm, two, n, 0.5));
  EXPECT_TRUE(planeNormalsAgree(fm, two, n, 91.0));
}

TEST(TypingAccept, CylinderFacetSpansOneSectorAndFitsItsNormals) {
  const int n = 64;
  const Fixture fx = cylinder(20, 40, n);
  const FaceMetrics fm = faceMetrics(fx.mesh);
  const std::vector<uint32_t> side = facesOf(fx, SurfaceType::Cylinder);
  const Primitive& cyl = fx.segment_prim[fx.segment[side[0]]];
  EXPECT_NEAR(maxFacetSpan(fx.mesh, side, cyl), 360.0 / n, 1e-9);
  // A chord facet's normal is off the surface's at its centroid by less
  // than the facet's angle.
  EXPECT_LT(meanNormalDeviation(fm, side, cyl), 360.0 / n);
  for (uint32_t f : side) EXPECT_LT(faceNormalDeg(fm, f, cyl), 360.0 / n);
  Primitive plane;
  plane.type = SurfaceType::Plane;
  EXPECT_EQ(maxFacetSpan(fx.mesh, side, plane), 0.0);  // not axial
}

TEST(TypingAccept, CoaxialWithinTheAngleAndDistance) {
  TypingParams p;
  Primitive a;
  a.type = SurfaceType::Cone;
  a.axis = {0, 0, 1};
  a.point = {0, 0, 0};
  Primitive b = a;
  b.type = SurfaceType::Torus;
  b.point = {0, 0, 5};  // along the axis
  EXPECT_TRUE(coaxial(a, b, p));
  b.point = {2 * p.coaxial_dist, 0, 5};
  EXPECT_FALSE(coaxial(a, b, p));
  b.point = {0.5 * p.coaxial_dist, 0, 5};
  EXPECT_TRUE(coaxial(a, b, p));
  const double t = 2 * p.coaxial_deg * M_PI / 180;
  b.axis = {std::sin(t), 0, std::cos(t)};
  EXPECT_FALSE(coaxial(a, b, p));
  b.axis = {0, 0, -1};  // either direction
  EXPECT_TRUE(coaxial(a, b, p));
  b.type = SurfaceType::Sphere;
  EXPECT_FALSE(coaxial(a, b, p));
  EXPECT_TRUE(rowLike(a));
  EXPECT_FALSE(rowLike(b));
}

TEST(TypingAccept, AcceptsBoundsRmsAndLargestDeviation) {
  TypingParams p;
  p.max_dev_factor = 4;
  FitResult f;
  f.rms = 1e-4;
  f.max_dev = 3e-4;
  EXPECT_TRUE(accepts(f, 1e-4, p));
  EXPECT_FALSE(accepts(f, 0.5e-4, p));
  f.max_dev = 5e-4;
  EXPECT_FALSE(accepts(f, 1e-4, p));
  f.rms = std::nan("");
  EXPECT_FALSE(accepts(f, 1.0, p));
}

// A pointed cone's apex lies on its axis and has no angle around it: the
// apex fan's facets span 360 / n, not the angle atan2 gives a point on the
// axis (a 70° cone typed a torus: occt__bug25045's tip).
TEST(TypingAccept, AConesApexSpansNothing) {
  test::MeshBuilder B;
  const int n = 48;
  const double t = std::tan(70.0 * M_PI / 180.0);
  auto ring = [&](double z, int i) {
    const double a = 2 * M_PI * i / n, rho = z * t;
    return Vec3{rho * std::cos(a), rho * std::sin(a), z};
  };
  for (int i = 0; i < n; ++i) {
    B.tri({0, 0, 0}, ring(1, i), ring(1, i + 1));
    B.quad(ring(1, i), ring(2, i), ring(2, i + 1), ring(1, i + 1));
  }
  const std::vector<uint32_t> all = test::allFaces(B.mesh);
  Primitive cone;
  cone.type = SurfaceType::Cone;
  cone.point = {0, 0, 0};
  cone.axis = {0, 0, 1};
  cone.angle = 70.0 * M_PI / 180.0;
  EXPECT_NEAR(maxFacetSpan(B.mesh, all, cone), 360.0 / n, 1e-6);
  const Mesh s = normalized(B.mesh);
  const Region r = typeFaces(s, faceMetrics(s), all, {});
  EXPECT_EQ(r.type, SurfaceType::Cone);
  EXPECT_NEAR(r.fit.angle, cone.angle, 1e-5);
}
