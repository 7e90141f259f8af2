// The whole method (src/pipeline.cpp) on the §5 fixture: issue 5's
// acceptance is that `cadseg segment` gives every blend surface (fillet
// cylinders, sphere corners, the boss's torus fillet) its own region with
// best IoU >= 0.9 against the fixture's ground truth, with the default
// parameters. Checked here for every segment, blends and the rest.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

namespace {

struct Best {
  double iou = 0;
  int32_t region = -1;
};

// Per GT segment: the best area IoU with any predicted region.
std::map<int32_t, Best> bestIoU(const Fixture& fx, const Segmentation& seg) {
  const std::vector<double> area = faceAreas(fx.mesh);
  std::map<int32_t, double> seg_area, reg_area;
  std::map<std::pair<int32_t, int32_t>, double> inter;
  for (size_t f = 0; f < fx.mesh.numFaces(); ++f) {
    seg_area[fx.segment[f]] += area[f];
    reg_area[seg.region_of_face[f]] += area[f];
    inter[{fx.segment[f], seg.region_of_face[f]}] += area[f];
  }
  std::map<int32_t, Best> best;
  for (const auto& [k, i] : inter) {
    if (k.second < 0) continue;
    const double iou = i / (seg_area[k.first] + reg_area[k.second] - i);
    if (iou > best[k.first].iou) best[k.first] = {iou, k.second};
  }
  return best;
}

}  // namespace

class PipelineFilletedBlock : public ::testing::TestWithParam<std::string> {};

TEST_P(PipelineFilletedBlock, EveryBlendItsOwnRegion) {
  const Fixture fx = makeFixture(GetParam());
  const Segmentation seg = segment(fx.mesh);
  ASSERT_EQ(seg.region_of_face.size(), fx.mesh.numFaces());
  const std::map<int32_t, Best> best = bestIoU(fx, seg);
  size_t blends = 0;
  for (size_t s = 0; s < fx.numSegments(); ++s) {
    const SurfaceType t = fx.segment_prim[s].type;
    const auto it = best.find(static_cast<int32_t>(s));
    ASSERT_NE(it, best.end()) << "segment " << s << " has no region";
    EXPECT_GE(it->second.iou, 0.9) << GetParam() << ": segment " << s << " (" << toString(t) << ")";
    const bool blend = t == SurfaceType::Sphere || t == SurfaceType::Torus ||
                       (t == SurfaceType::Cylinder && std::abs(fx.segment_prim[s].radius - 5.0) < 1e-6);  // the R5 fillets
    if (!blend) continue;
    ++blends;
    // Its own region, typed as its surface.
    EXPECT_EQ(seg.regions[it->second.region].type, t) << GetParam() << ": segment " << s;
  }
  EXPECT_EQ(blends, 21u);  // 12 fillets, 8 corners, 1 torus
}

INSTANTIATE_TEST_SUITE_P(Fixtures, PipelineFilletedBlock,
                         ::testing::Values("filleted_block_s5", "filleted_block", "filleted_block_rotated"));

// PipelineParams::doubly_curved_to_dense: the faces §3's doubly-curved test
// makes dense go to §4 by default, so the segmentation is the one without
// the test; asked, they go to §5 and it changes. On a real part whose
// freeform faces are meshed with large triangles (skipped without the data).
TEST(Pipeline, DoublyCurvedFacesGoToSparseUnlessAsked) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  const Mesh mesh =
      weld(readMesh(test::dataDir() + "/real/ps2_portable__Travel_Case_Latch_Left_REF2022.stl").mesh).mesh;
  const Segmentation seg = segment(mesh);
  PipelineParams no_test;
  no_test.split.doubly_curved_ratio = 0;
  const Segmentation ref = segment(mesh, no_test);
  size_t dense = 0, dense_ref = 0;
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    dense += seg.dense[f];
    dense_ref += ref.dense[f];
  }
  ASSERT_GT(dense, dense_ref + 100);  // the test finds the part's large-triangle blends
  EXPECT_EQ(seg.region_of_face, ref.region_of_face);
  EXPECT_EQ(seg.stats.f_d, ref.stats.f_d);
  PipelineParams to_dense;
  to_dense.doubly_curved_to_dense = true;
  const Segmentation moved = segment(mesh, to_dense);
  EXPECT_EQ(moved.stats.f_d, dense);
  EXPECT_NE(moved.region_of_face, ref.region_of_face);
}

// Parameters the pipeline checks before it runs: each bad value is an Error
// that names it, never a crash or a silent clamp.
TEST(Pipeline, RejectsBadParams) {
  const Mesh mesh = makeFixture("box").mesh;
  auto rejects = [&](const PipelineParams& p, const char* name) {
    try {
      segment(mesh, p);
      ADD_FAILURE() << name << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  PipelineParams p;
  p.typing.fit_rel_tol = 0;
  rejects(p, "fit_rel_tol");
  for (double bad : {-0.5, 1.5, std::nan("")}) {
    p = {};
    p.typing.blend_failure_share = bad;
    rejects(p, "blend_failure_share");
  }
  p = {};
  p.split.doubly_curved_ratio = -1;
  rejects(p, "doubly_curved_ratio");
  p = {};
  p.threads = -1;
  rejects(p, "threads");
  EXPECT_NO_THROW(segment(mesh, PipelineParams{}));
}

// typing.row_max_chain bounds the torus-row chain walk: at 1 (the merging
// pair alone) no chain of three rows is ever formed, and the boss fillet's
// cone rows stay apart, as with the row merging off.
TEST(Pipeline, RowChainWalkLengthIsTheParameter) {
  const Fixture fx = makeFixture("filleted_block");
  int32_t torus = -1;
  for (size_t s = 0; s < fx.numSegments(); ++s)
    if (fx.segment_prim[s].type == SurfaceType::Torus) torus = static_cast<int32_t>(s);
  ASSERT_GE(torus, 0);
  EXPECT_GE(bestIoU(fx, segment(fx.mesh)).at(torus).iou, 0.9);
  PipelineParams short_walk;
  short_walk.typing.row_max_chain = 1;
  // Its rows turn by equal steps above α_angle, so with the facet step §4
  // already joins them; off, so that only the chain walk can.
  short_walk.sparse.facet_step_factor = 0;
  EXPECT_LT(bestIoU(fx, segment(fx.mesh, short_walk))[torus].iou, 0.5);
}
