// Paper §4.3 (src/sparse/merge.cpp): the facets of a cylinder on its Gauss
// circle merge into one curved group when they turn by less than α_angle.
#include <gtest/gtest.h>

#include <cmath>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/synth.h"
#include "sparse/internal.h"

namespace cadseg {
namespace {

struct Cyl {
  sparse_detail::Patches P;
  sparse_detail::GaussPlane plane;
};

// A 32-facet cylinder (facets turn by 11.25°) and its great circle.
Cyl cylinderPatches() {
  const Fixture f = cylinder(20, 40, 32);
  const FaceMetrics fm = faceMetrics(f.mesh);
  Cyl c{sparse_detail::buildPatches(f.mesh, buildAdjacency(f.mesh), std::vector<uint8_t>(f.mesh.numFaces(), 0),
                                    fm.normal, fm.area, SparseParams{}),
        {}};
  c.plane.n = {0, 0, 1};
  for (uint32_t q = 0; q < c.P.size(); ++q)
    if (std::fabs(c.P.normal[q].z) < 0.5) c.plane.points.push_back(q);
  return c;
}

TEST(Merge, CylinderFacetsFormOneGroup) {
  const Cyl c = cylinderPatches();
  ASSERT_EQ(c.plane.points.size(), 32u);
  std::vector<uint8_t> curved(c.P.size(), 0);
  const auto groups = sparse_detail::mergeCircle(c.P, c.plane, 0, curved, SparseParams{}, {});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].patches, c.plane.points);
  EXPECT_EQ(groups[0].type, SurfaceType::Cylinder);  // |ρ| = 0: a great circle
  for (uint32_t q : c.plane.points) EXPECT_EQ(curved[q], 1);
}

TEST(Merge, SharperFacetsThanAlphaAngleStayPlanesAndRejectedGroupsStayCandidates) {
  const Cyl c = cylinderPatches();
  std::vector<uint8_t> curved(c.P.size(), 0);
  SparseParams p;
  p.alpha_angle_deg = 10;  // below the facets' 11.25°
  EXPECT_TRUE(sparse_detail::mergeCircle(c.P, c.plane, 0, curved, p, {}).empty());
  const auto none = sparse_detail::mergeCircle(c.P, c.plane, 0, curved, SparseParams{},
                                               [](sparse_detail::CurvedGroup&) { return false; });
  EXPECT_TRUE(none.empty());
  for (uint8_t v : curved) EXPECT_EQ(v, 0);
}

}  // namespace
}  // namespace cadseg
