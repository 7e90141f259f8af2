// Results independent of input order (src/pipeline.cpp runs every stage on
// the canonical order, cadseg/canonical.h): a mesh with its faces shuffled,
// corners rotated and vertices renumbered gives the same partition, the
// same region types and fits, on fixtures and on shared real parts.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"
#include "cadseg/weld.h"
#include "test_util.h"

using namespace cadseg;

namespace {

// b is a reordering of a (b's face g is a's face face_of[g]): asserts the
// same partition (a bijection of region ids), types and fitted parameters.
void expectSameResult(const Mesh& a, const Mesh& b, const std::vector<uint32_t>& face_of) {
  const Segmentation sa = segment(a), sb = segment(b);
  ASSERT_EQ(sa.regions.size(), sb.regions.size());
  std::map<int32_t, int32_t> to_b;
  for (size_t g = 0; g < b.numFaces(); ++g) {
    const int32_t ra = sa.region_of_face[face_of[g]], rb = sb.region_of_face[g];
    ASSERT_EQ(ra < 0, rb < 0) << "face " << face_of[g];
    if (ra < 0) continue;
    const auto [it, fresh] = to_b.try_emplace(ra, rb);
    ASSERT_EQ(it->second, rb) << "region " << ra << " of face " << face_of[g] << " split differently";
  }
  ASSERT_EQ(to_b.size(), sa.regions.size());
  for (const auto& [ra, rb] : to_b) {
    const Region &x = sa.regions[ra], &y = sb.regions[rb];
    EXPECT_EQ(x.type, y.type) << "region " << ra;
    EXPECT_EQ(x.fit.radius, y.fit.radius) << "region " << ra;
    EXPECT_EQ(x.fit.axis.x, y.fit.axis.x) << "region " << ra;
    EXPECT_NEAR(x.area, y.area, 1e-9 * (1 + x.area)) << "region " << ra;
  }
  EXPECT_EQ(sa.stats.r_s, sb.stats.r_s);
  EXPECT_EQ(sa.stats.n_f, sb.stats.n_f);
}

}  // namespace

class PipelineOrder : public ::testing::TestWithParam<std::string> {};

TEST_P(PipelineOrder, ShuffledFacesGiveTheSamePartition) {
  const Mesh m = makeFixture(GetParam()).mesh;
  std::vector<uint32_t> face_of;
  const Mesh r = test::reordered(m, 5, &face_of);
  expectSameResult(m, r, face_of);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, PipelineOrder,
                         ::testing::Values("filleted_block", "plate_mixed", "capsule", "torus", "stepped_shaft",
                                           "cylinder_fine"));

TEST(PipelineOrder, SharedRealPartsShuffled) {
  if (!test::haveData()) GTEST_SKIP() << "no shared data at " << test::dataDir();
  // Small real parts with planes, holes, fillets and freeform blends.
  for (const char* name : {"occt__bm2_ec_lever-A", "mfcad__1-4-6-7-11-23", "odri__motor_antigravity_4004_custom_shaft",
                           "occt__screw", "kicad__MMCX_Molex_73415-1471_Vertical"}) {
    const std::string path = test::dataDir() + "/real/" + name + ".stl";
    if (!std::filesystem::exists(path)) continue;
    SCOPED_TRACE(name);
    const Mesh m = weld(readMesh(path).mesh).mesh;
    std::vector<uint32_t> face_of;
    const Mesh r = test::reordered(m, 9, &face_of);
    expectSameResult(m, r, face_of);
  }
}

TEST(PipelineOrder, RegionsNumberedByFirstInputFace) {
  const Segmentation s = segment(makeFixture("filleted_block").mesh);
  int32_t next = 0;
  for (size_t f = 0; f < s.region_of_face.size(); ++f) {
    const int32_t r = s.region_of_face[f];
    if (r < 0 || r < next) continue;
    ASSERT_EQ(r, next) << "face " << f << " opens region " << r << " before region " << next;
    ++next;
  }
  EXPECT_EQ(size_t(next), s.regions.size());
  for (size_t i = 0; i < s.regions.size(); ++i) EXPECT_EQ(s.regions[i].id, i);
}
