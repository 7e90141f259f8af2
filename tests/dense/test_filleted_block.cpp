// Issue 5 acceptance fixture: a 100 × 60 × 40 block, all edges filleted at
// radius 5 (cylinder strips, sphere corners) and a boss whose top edge is a
// radius-3 torus. With the blends as the dense mask, segmentDense gives
// every blend its own region with best IoU >= 0.9. Active once the synth
// fixtures (cadseg/synth.h) are on the branch.
#if __has_include("cadseg/synth.h")
#include <gtest/gtest.h>

#include <map>

#include "cadseg/adjacency.h"
#include "cadseg/dense.h"
#include "cadseg/synth.h"

using namespace cadseg;

TEST(DenseSegment, FilletedBlockEveryBlendItsOwnRegion) {
  const Fixture fx = filletedBlock();
  const Mesh m = normalized(fx.mesh);
  const Adjacency adj = buildAdjacency(m);
  std::vector<uint8_t> dense(m.numFaces(), 0);
  for (size_t f = 0; f < m.numFaces(); ++f) {
    const SurfaceType t = fx.type[f];
    const bool blend = t == SurfaceType::Sphere || t == SurfaceType::Torus ||
                       (t == SurfaceType::Cylinder && fx.segment_prim[fx.segment[f]].radius < 10);
    dense[f] = blend;
  }
  const DenseResult r = segmentDense(m, adj, dense);
  const std::vector<double> area = faceAreas(m);
  std::map<int32_t, double> seg_area, reg_area;
  std::map<std::pair<int32_t, int32_t>, double> inter;
  for (size_t f = 0; f < m.numFaces(); ++f) {
    reg_area[r.region_of_face[f]] += area[f];
    if (!dense[f]) continue;
    seg_area[fx.segment[f]] += area[f];
    if (r.region_of_face[f] >= 0) inter[{fx.segment[f], r.region_of_face[f]}] += area[f];
  }
  EXPECT_EQ(seg_area.size(), 21u);  // 12 fillets, 8 corners, 1 torus
  for (const auto& [s, a] : seg_area) {
    double best = 0;
    for (const auto& [k, i] : inter)
      if (k.first == s) best = std::max(best, i / (a + reg_area[k.second] - i));
    EXPECT_GE(best, 0.9) << "segment " << s;
  }
}
#endif
