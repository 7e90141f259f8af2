// The mesh's facet step (src/sparse/facet_step.cpp, SparseParams::
// facet_step_factor): equal turns along runs of patches above α_angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"
#include "sparse/internal.h"

namespace cadseg {
namespace {

double stepOf(const Mesh& m, const SparseParams& p = {}) {
  const FaceMetrics fm = faceMetrics(m);
  const auto P = sparse_detail::buildPatches(m, buildAdjacency(m), std::vector<uint8_t>(m.numFaces(), 0), fm.normal,
                                             fm.area, p);
  return sparse_detail::estimateFacetStep(P, fm, p);
}

TEST(FacetStep, ACoarseCylinderGivesItsStrips) {
  EXPECT_NEAR(stepOf(cylinder(20, 40, 16).mesh), 22.5, 1e-6);
  EXPECT_NEAR(stepOf(cylinder(20, 40, 12).mesh), 30.0, 1e-6);
  // Steps within α_angle need nothing; above alpha_angle_max_deg they are edges.
  EXPECT_EQ(stepOf(cylinder(20, 40, 64).mesh), 0.0);
  SparseParams low_cap;
  low_cap.alpha_angle_max_deg = 20;
  EXPECT_EQ(stepOf(cylinder(20, 40, 16).mesh, low_cap), 0.0);
}

TEST(FacetStep, PrismsAndBoxesHaveNone) {
  EXPECT_EQ(stepOf(box().mesh), 0.0);
  EXPECT_EQ(stepOf(prism(8).mesh), 0.0);  // 45°: above the cap
  EXPECT_EQ(stepOf(prism(6).mesh), 0.0);
}

// Two bodies side by side in one mesh.
Mesh beside(const Mesh& a, const Mesh& b, const Vec3& shift) {
  Mesh m = a;
  const uint32_t off = uint32_t(a.positions.size());
  for (const Vec3& p : b.positions) m.positions.push_back(p + shift);
  for (const auto& t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return m;
}

// A designed 16-sided prism beside a small finely cut cylinder: the
// exporter's step at the smaller radius is finer, so 22.5° is no step.
// Beside a small cylinder cut as coarsely, it is.
TEST(FacetStep, APolygonIsNoStepWhenASmallerArcIsCutFiner) {
  const Mesh fine = beside(prism(16, 20, 30).mesh, cylinder(2, 10, 64).mesh, {60, 0, 0});
  EXPECT_EQ(stepOf(fine), 0.0);
  const Mesh coarse = beside(prism(16, 20, 30).mesh, cylinder(2, 10, 16).mesh, {60, 0, 0});
  EXPECT_NEAR(stepOf(coarse), 22.5, 1e-6);
  // An exporter cuts each arc into equal steps of at most its deflection:
  // 18.9° (19 steps) on a small arc beside 22.5° is the same exporter.
  const Mesh equal_cut = beside(cylinder(20, 30, 16).mesh, cylinder(2, 10, 19).mesh, {60, 0, 0});
  EXPECT_NEAR(stepOf(equal_cut), 22.5, 1e-6);
}

// A plate whose holes are cut into sixteen 22.5° strips (a coarse export):
// with the step each hole is one cylinder region; with α_angle alone
// (facet_step_factor 0) the strips stay apart.
TEST(FacetStep, CoarseHolesAreCylinders) {
  PlateParams pp;
  pp.hole_facets = 16;
  const Fixture fx = plateWithHoles(pp);
  auto holesFound = [&](const PipelineParams& params) {
    const Segmentation seg = segment(fx.mesh, params);
    int found = 0;
    for (size_t s = 0; s < fx.numSegments(); ++s) {
      if (fx.segment_prim[s].type != SurfaceType::Cylinder) continue;
      // One region holds exactly the hole's faces, typed cylinder of its radius.
      std::map<int32_t, size_t> count;
      size_t n = 0;
      for (size_t f = 0; f < fx.mesh.numFaces(); ++f)
        if (fx.segment[f] == int32_t(s)) ++count[seg.region_of_face[f]], ++n;
      const int32_t r = count.begin()->first;
      if (count.size() != 1 || r < 0) continue;
      const Region& reg = seg.regions[r];
      if (reg.type == SurfaceType::Cylinder && reg.faces.size() == n && std::fabs(reg.fit.radius - 4.0) < 0.05)
        ++found;
    }
    return found;
  };
  PipelineParams params;
  const Segmentation seg = segment(fx.mesh, params);
  EXPECT_NEAR(seg.stats.facet_step_deg, 22.5, 1e-6);
  EXPECT_NEAR(seg.stats.alpha_angle_deg, 22.5 * 1.25, 1e-6);
  EXPECT_EQ(holesFound(params), 12);
  params.sparse.facet_step_factor = 0;
  EXPECT_LT(holesFound(params), 12);
}

}  // namespace
}  // namespace cadseg
