// Paper §4.2 (src/sparse/hough.cpp): the least-squares Gauss plane and the
// randomized Hough transform on Gauss points with known circles.
#include <gtest/gtest.h>

#include <cmath>

#include "sparse/internal.h"

namespace cadseg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Unit normals on the circle of polar angle theta about axis z (rotated to
// axis x when about_x).
std::vector<Vec3> circle(double theta, int n, bool about_x) {
  std::vector<Vec3> v;
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * kPi * (i + 0.5) / n;
    const Vec3 p{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
    v.push_back(about_x ? Vec3{p.z, p.x, p.y} : p);
  }
  return v;
}

TEST(Hough, GaussPlaneOfASmallCircle) {
  Vec3 n;
  double rho;
  ASSERT_TRUE(sparse_detail::fitGaussPlane(circle(kPi / 3, 20, false), n, rho, 1e-6));
  EXPECT_NEAR(std::fabs(n.z), 1.0, 1e-12);
  EXPECT_NEAR(rho * n.z, 0.5, 1e-12);  // cos 60°
  // All normals equal: no spread, no plane.
  EXPECT_FALSE(sparse_detail::fitGaussPlane(std::vector<Vec3>(8, Vec3{0, 0, 1}), n, rho, 1e-6));
}

TEST(Hough, FindsAGreatAndASmallCircle) {
  sparse_detail::Patches P;
  std::vector<Vec3> pts = circle(kPi / 2, 40, false);  // a cylinder about z
  for (const Vec3& v : circle(kPi / 4, 40, true)) pts.push_back(v);  // a cone about x
  for (size_t q = 0; q < pts.size(); ++q) {
    P.faces.push_back({uint32_t(q)});
    P.normal.push_back(pts[q]);
    P.area.push_back(1.0);
    P.nbrs.push_back(std::span<const uint32_t>{});  // no neighbours
  }
  P.num_sparse = P.size();
  SparseParams prm;
  prm.local_rings = 0;  // the paper's uniform triples (no patch adjacency here)
  const std::vector<sparse_detail::GaussPlane> planes = sparse_detail::houghPlanes(P, prm);
  ASSERT_GE(planes.size(), 2u);
  bool great = false, small = false;
  for (const auto& g : planes) {
    if (std::fabs(g.n.z) > 0.999 && std::fabs(g.rho) < 0.01 && g.points.size() >= 40) great = true;
    if (std::fabs(g.n.x) > 0.999 && std::fabs(g.rho - std::cos(kPi / 4)) < 0.01 && g.points.size() >= 40) small = true;
  }
  EXPECT_TRUE(great);
  EXPECT_TRUE(small);
}

}  // namespace
}  // namespace cadseg
