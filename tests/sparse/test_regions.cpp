// §4's plane regions (src/sparse/regions.cpp): the coplanar merge of plane
// patches. A finely meshed fillet whose strips escape the Hough transform
// is a chain of plane patches, each 1-2° from the next; tested pairwise,
// the chain joined the planes at its two ends (and a tangent blend's first
// rows joined its plane), and typing then called the whole a freeform
// region or a cylinder of huge radius.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/eval.h"
#include "cadseg/face_metrics.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/segmentation.h"
#include "cadseg/sparse.h"
#include "cadseg/split.h"
#include "cadseg/synth.h"
#include "cadseg/weld.h"
#include "test_util.h"

namespace cadseg {
namespace {

double typeAccuracy(const std::string& name, const PipelineParams& p) {
  const std::string base = test::dataDir() + "/real/" + name;
  const Mesh raw = readMesh(base + ".stl").mesh;
  const Mesh mesh = weld(raw).mesh;
  const Segmentation seg = segment(mesh, p);
  const Labels gt = readLabels(base + ".gt.txt", 2);
  std::vector<int64_t> pred(seg.region_of_face.begin(), seg.region_of_face.end());
  std::vector<std::string> types;
  for (int32_t r : seg.region_of_face) types.push_back(r >= 0 ? toString(seg.regions[size_t(r)].type) : "unknown");
  return score(gt.ids, gt.types, pred, types, scorerAreas(raw)).type_acc;
}

// The shipped mesh of a part whose fine fillets (one strip per facet) ran
// between two planes: type_acc 0.78 with the pairwise chain, 0.95 now.
// Typing's plane_fringe_share and split_two_facet_curves are off for the
// pairwise run: each types most of the chain's planes right on its own
// (0.964, 0.935), which is not what this tests.
TEST(SparseRegions, FineFilletStripsDoNotJoinThePlanesAtTheirEnds) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data";
  PipelineParams pairwise;
  pairwise.sparse.coplanar_facet_deg = 0;  // the pairwise chain alone
  pairwise.typing.plane_fringe_share = 0;
  pairwise.typing.split_two_facet_curves = false;
  EXPECT_GE(typeAccuracy("voron_trident__corner_ptfe_plate", {}), 0.94);
  EXPECT_LE(typeAccuracy("voron_trident__corner_ptfe_plate", pairwise), 0.80);
}

// Coarse fillets (15° a row) never chained: the two rules agree.
TEST(SparseRegions, CoarseFilletsUnchanged) {
  const Fixture f = filletedBlock();
  SparseParams pairwise;
  pairwise.coplanar_facet_deg = 0;
  const Mesh m = normalized(f.mesh);
  const Adjacency adj = buildAdjacency(m);
  const FaceMetrics fm = faceMetrics(m);
  const SplitResult split = splitSparseDense(m, adj, fm);
  const SparseResult a = segmentSparse(m, adj, fm, split.dense, {});
  const SparseResult b = segmentSparse(m, adj, fm, split.dense, pairwise);
  EXPECT_EQ(a.region_of_face, b.region_of_face);
  EXPECT_EQ(a.regions.size(), b.regions.size());
}

}  // namespace
}  // namespace cadseg
