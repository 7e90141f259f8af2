// Torus-row chains (src/typing/row_chains.cpp): a band of a torus meshed
// as a grid, its rows given as regions, types as cones (two circles each);
// the chain of coaxial rows merges into the one torus that fits them exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "typing/typing_util.h"

using namespace cadseg;

namespace {

// Torus (major R, minor r, axis z) between minor angles v0 and v1 (degrees):
// `rows` rows of `n` quads (two triangles each); labels: row per face.
Mesh torusBand(double R, double r, double v0, double v1, int rows, int n, std::vector<int32_t>& labels) {
  Mesh m;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < n; ++i) {
      const double v = (v0 + (v1 - v0) * j / rows) * M_PI / 180, u = 2 * M_PI * i / n;
      m.positions.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto at = [&](int i, int j) { return uint32_t(j * n + i % n); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      labels.push_back(j);
      labels.push_back(j);
    }
  return m;
}

std::vector<Region> mergeRows(const TypingParams& p, std::vector<Region>* typed = nullptr) {
  std::vector<int32_t> labels;
  const Mesh m = torusBand(30, 10, 20, 70, 5, 48, labels);
  test::PassRig rig(normalized(m), labels, p);
  rig.typeAll();
  if (typed) *typed = rig.st->typed;
  return rig.mergeWith(typing::mergeSurfaces);
}

}  // namespace

TEST(TypingRowChains, ConeRowsOfATorusMergeIntoTheTorus) {
  std::vector<Region> typed;
  const auto rs = mergeRows({}, &typed);
  ASSERT_EQ(typed.size(), 5u);
  for (const Region& r : typed) EXPECT_EQ(r.type, SurfaceType::Cone);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].type, SurfaceType::Torus);
  EXPECT_NEAR(rs[0].fit.radius2 / rs[0].fit.radius, 10.0 / 30.0, 1e-6);
}

TEST(TypingRowChains, OffOrTooFewFacesTheRowsStayCones) {
  TypingParams off;
  off.merge_coaxial_rows = false;
  EXPECT_EQ(mergeRows(off).size(), 5u);
  TypingParams small;
  small.row_max_faces = 3 * 2 * 48 - 1;  // a run of three rows has 288 faces
  EXPECT_EQ(mergeRows(small).size(), 5u);
}

// Rows 2-4 cut in two by two strips across them (meridian columns, as §4
// can find them: each fits a cylinder of about the minor radius), rows 0-1
// whole: row 1 meets both pieces of row 2, which lie on one cone, so the
// chain still runs along the profile and the rows merge into the torus.
TEST(TypingRowChains, RowsCutByStripsAcrossThemStillMerge) {
  std::vector<int32_t> labels;
  const int rows = 5, n = 48;
  const Mesh m = torusBand(30, 10, 20, 70, rows, n, labels);
  for (size_t f = 0; f < labels.size(); ++f) {
    const int i = int(f / 2) % n, j = labels[f];
    if (j < 2) continue;
    if (i == 0 || i == n / 2) labels[f] = rows + (i == 0 ? 0 : 1);  // the strips
    else if (i > n / 2) labels[f] += rows + 2;                      // a row's second piece
  }
  test::PassRig rig(normalized(m), labels, {});
  rig.typeAll();
  const auto rs = rig.mergeWith(typing::mergeSurfaces);

  const Region* torus = nullptr;
  for (const Region& r : rs)
    if (std::find(r.faces.begin(), r.faces.end(), 2u) != r.faces.end()) torus = &r;  // face 2: row 0, first piece
  ASSERT_NE(torus, nullptr);
  EXPECT_EQ(torus->type, SurfaceType::Torus);
  size_t row_faces = 0;
  for (size_t f = 0; f < labels.size(); ++f) row_faces += labels[f] != rows && labels[f] != rows + 1;
  EXPECT_GE(torus->faces.size(), row_faces);
}
