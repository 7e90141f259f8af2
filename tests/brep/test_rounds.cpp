// The incremental construction rounds against rebuilding from scratch.
#include <gtest/gtest.h>

#include "brep/internal.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"

using namespace cadseg;

TEST(BrepRounds, AFallbackRebuildsOnlyWhatItTouchesAndMatchesAFreshBuild) {
  const Fixture fx = filletedBlock();
  const Segmentation seg = segment(fx.mesh);
  const int32_t nr = int32_t(seg.regions.size());
  const brep::Topology topo = brep::buildTopology(fx.mesh, seg.region_of_face, nr);
  std::vector<std::vector<uint32_t>> faces_of(size_t(nr) + 1);
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f) faces_of[topo.label[f]].push_back(f);
  std::vector<Primitive> prim(size_t(nr) + 1);
  std::vector<uint8_t> faceted(size_t(nr) + 1, 1);
  int32_t victim = -1;  // the largest plane: faceting it touches many chains
  for (int32_t l = 0; l < nr; ++l) {
    prim[l] = seg.regions[l].fit;
    faceted[l] = seg.regions[l].type == SurfaceType::Freeform;
    if (seg.regions[l].type == SurfaceType::Plane && (victim < 0 || faces_of[l].size() > faces_of[victim].size()))
      victim = l;
  }
  ASSERT_GE(victim, 0);
  const BrepParams params;
  const std::vector<brep::FreeformFit> no_fits(size_t(nr) + 1);  // freeform regions stay faceted here
  std::vector<uint8_t> no_bspline(size_t(nr) + 1, 1);
  const brep::Context ctx{fx.mesh, topo, faces_of, prim, params, 1e-4 * bounds(fx.mesh).diagonal(), no_fits, &no_bspline};
  brep::Construction inc(ctx);
  const brep::Round first = inc.update(faceted);
  ASSERT_TRUE(first.failed.empty());
  faceted[victim] = 1;
  const brep::Round& again = inc.update(faceted);
  brep::Construction fresh_c(ctx);
  const brep::Round& fresh = fresh_c.update(faceted);
  EXPECT_EQ(again.faces.size(), fresh.faces.size());
  EXPECT_EQ(again.faces_per_region, fresh.faces_per_region);
  EXPECT_EQ(again.face_label, fresh.face_label);
  EXPECT_EQ(again.failed, fresh.failed);
  EXPECT_EQ(again.counts.line, fresh.counts.line);
  EXPECT_EQ(again.counts.circle, fresh.counts.circle);
  EXPECT_EQ(again.counts.bspline, fresh.counts.bspline);
  EXPECT_EQ(again.counts.polyline, fresh.counts.polyline);
  EXPECT_GT(again.counts.polyline, first.counts.polyline);  // the victim's triangles
  ASSERT_EQ(again.pos.size(), fresh.pos.size());
  for (size_t v = 0; v < fresh.pos.size(); ++v) EXPECT_EQ(norm(again.pos[v] - fresh.pos[v]), 0.0) << v;
  // Faces of regions far from the victim are the very same shapes as before.
  size_t kept = 0;
  for (int32_t l = 0; l < nr; ++l)
    if (!first.region_face[l].IsNull() && first.region_face[l].IsSame(again.region_face[l])) ++kept;
  EXPECT_GT(kept, 0u);
}
