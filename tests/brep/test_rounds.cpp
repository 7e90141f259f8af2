// The incremental construction rounds against rebuilding from scratch.
#include <gtest/gtest.h>

#include <memory>

#include "brep/internal.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"

using namespace cadseg;

namespace {

// The filleted block's segmentation, ready for brep::Construction; victim:
// its largest plane (faceting it touches many chains).
struct Block {
  Fixture fx = filletedBlock();
  Segmentation seg = segment(fx.mesh);
  int32_t nr = int32_t(seg.regions.size());
  brep::Topology topo = brep::buildTopology(fx.mesh, seg.region_of_face, nr);
  std::vector<std::vector<uint32_t>> faces_of = std::vector<std::vector<uint32_t>>(size_t(nr) + 1);
  std::vector<double> area_of = std::vector<double>(size_t(nr) + 1, 0.0);
  std::vector<Primitive> prim = std::vector<Primitive>(size_t(nr) + 1);
  std::vector<uint8_t> faceted = std::vector<uint8_t>(size_t(nr) + 1, 1);
  int32_t victim = -1;
  BrepParams params;
  std::vector<brep::FreeformFit> no_fits = std::vector<brep::FreeformFit>(size_t(nr) + 1);  // freeform stays faceted
  std::vector<uint8_t> no_bspline = std::vector<uint8_t>(size_t(nr) + 1, 1);
  std::unique_ptr<brep::Context> ctx;
  Block() {
    for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f) faces_of[topo.label[f]].push_back(f);
    for (int32_t l = 0; l < nr; ++l) {
      prim[l] = seg.regions[l].fit;
      faceted[l] = seg.regions[l].type == SurfaceType::Freeform;
      if (seg.regions[l].type == SurfaceType::Plane && (victim < 0 || faces_of[l].size() > faces_of[victim].size()))
        victim = l;
    }
    for (size_t l = 0; l < faces_of.size(); ++l)
      for (uint32_t f : faces_of[l]) area_of[l] += faceArea(fx.mesh, f);
    ctx.reset(new brep::Context{fx.mesh, topo, faces_of, area_of, prim, params, 1e-4 * bounds(fx.mesh).diagonal(), no_fits,
                                &no_bspline});
  }
};

void expectSameRound(const brep::Round& a, const brep::Round& b) {
  EXPECT_EQ(a.faces.size(), b.faces.size());
  EXPECT_EQ(a.faces_per_region, b.faces_per_region);
  EXPECT_EQ(a.face_label, b.face_label);
  EXPECT_EQ(a.failed, b.failed);
  EXPECT_EQ(a.counts.line, b.counts.line);
  EXPECT_EQ(a.counts.circle, b.counts.circle);
  EXPECT_EQ(a.counts.bspline, b.counts.bspline);
  EXPECT_EQ(a.counts.polyline, b.counts.polyline);
  ASSERT_EQ(a.pos.size(), b.pos.size());
  for (size_t v = 0; v < b.pos.size(); ++v) EXPECT_EQ(norm(a.pos[v] - b.pos[v]), 0.0) << v;
}

}  // namespace

TEST(BrepRounds, AFallbackRebuildsOnlyWhatItTouchesAndMatchesAFreshBuild) {
  Block s;
  ASSERT_GE(s.victim, 0);
  brep::Construction inc(*s.ctx);
  const brep::Round first = inc.update(s.faceted);
  ASSERT_TRUE(first.failed.empty());
  s.faceted[s.victim] = 1;
  const brep::Round& again = inc.update(s.faceted);
  brep::Construction fresh_c(*s.ctx);
  expectSameRound(again, fresh_c.update(s.faceted));
  EXPECT_GT(again.counts.polyline, first.counts.polyline);  // the victim's triangles
  // Faces of regions far from the victim are the very same shapes as before.
  size_t kept = 0;
  for (int32_t l = 0; l < s.nr; ++l)
    if (!first.region_face[l].IsNull() && first.region_face[l].IsSame(again.region_face[l])) ++kept;
  EXPECT_GT(kept, 0u);
}

// The B-spline guard's step: a label faceted in one pass gets its face back
// in the next (and a redone one its own surface), as a fresh build gives.
TEST(BrepRounds, AFacetedLabelGivenBackItsFaceMatchesAFreshBuild) {
  Block s;
  ASSERT_GE(s.victim, 0);
  const std::vector<uint8_t> start = s.faceted;
  brep::Construction inc(*s.ctx);
  const brep::Round first = inc.update(start);
  s.faceted[s.victim] = 1;
  const size_t polyline_faceted = inc.update(s.faceted).counts.polyline;
  inc.redo(uint32_t(s.victim == 0 ? 1 : 0));
  const brep::Round back = inc.update(start);
  EXPECT_LT(back.counts.polyline, polyline_faceted);
  expectSameRound(back, first);
  EXPECT_FALSE(back.region_face[s.victim].IsNull());
  EXPECT_FALSE(first.region_face[s.victim].IsSame(back.region_face[s.victim]));  // made again
}
