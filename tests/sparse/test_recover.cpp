// §4 recovery of curved chains (src/sparse/recover.cpp): a seed of a few
// patches on a finely meshed blend is a short piece, and a short piece of
// any smooth surface fits a cylinder; the seed must span
// recover_seed_radii of its radius before it is kept.
#include <gtest/gtest.h>

#include <cmath>

#include "cadseg/adjacency.h"
#include "cadseg/sparse.h"
#include "sparse/fixtures.h"

using namespace cadseg;
using namespace cadseg::testfix;

namespace {

// A quarter tube of radius r swept along an arc of radius R (a torus
// fillet, R = 0 gives a straight cylinder fillet of the same length) over
// length len, as a (u, v) grid of squares of side about `edge`, each cut
// into two triangles: the tessellation of a CAD mesher on a fine export.
Builder quarterTube(double R, double r, double len, double edge) {
  Builder B;
  const SurfaceType type = R > 0 ? SurfaceType::Torus : SurfaceType::Cylinder;
  const int seg = B.segment(type);
  const int nu = int(std::ceil(len / edge)), nv = int(std::ceil(0.5 * M_PI * r / edge));
  // Interior samples shifted around the tube by up to 0.3 of a step (on the
  // surface still): an irregular mesher's triangles, each its own §4.1
  // patch, not long coplanar strips of a regular grid.
  auto at = [&](int i, int j) {
    const double jitter = (j > 0 && j < nv) ? 0.3 * std::sin(12.9898 * i + 78.233 * j) : 0.0;
    const double s = len * i / nu, phi = 0.5 * M_PI * (j + jitter) / nv;
    const Vec3 tube{r * std::cos(phi), 0, r * std::sin(phi)};  // cross-section in the x-z plane
    if (R <= 0) return Vec3{tube.x, s, tube.z};
    const double t = s / R;  // sweep about the z axis through (-R, 0, 0)
    const double rho = R + tube.x;
    return Vec3{rho * std::cos(t) - R, rho * std::sin(t), tube.z};
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) B.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), seg);
  return B;
}

// §4 on every face dense (as the §3 split calls a fine export), the area
// share of the faces in regions of the given type.
double areaShareTyped(const Builder& B, SurfaceType t, const SparseParams& p) {
  const Mesh m = normalized(B.mesh);
  const Adjacency adj = buildAdjacency(m);
  const SparseResult r = segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 1), p);
  double in = 0, all = 0;
  for (size_t f = 0; f < m.numFaces(); ++f) {
    const double a = faceArea(m, f);
    all += a;
    if (r.region_of_face[f] >= 0 && r.regions[size_t(r.region_of_face[f])].type == t) in += a;
  }
  return in / all;
}

// The unit square as an n x n grid of quads, its interior vertices moved by
// up to 0.3 of a step (an irregular mesher's triangles, each its own §4.1
// patch), at height z(x, y), on GT segment seg.
template <class Height>
void jitteredSheet(Builder& B, int n, Height&& z, int seg = -1) {
  auto at = [&](int i, int j) {
    const double jitter = (i > 0 && i < n && j > 0 && j < n) ? 0.3 * std::sin(12.9898 * i + 78.233 * j) : 0.0;
    const double x = (i + jitter) / n, y = (j + 0.7 * jitter) / n;
    return Vec3{x, y, z(x, y)};
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), seg);
}

}  // namespace

// A fillet torus of R/r = 100 (the 0.18 mm fillet on an 18 mm arc of a
// real part, meshed at 1M triangles): seeds of 10 patches are single
// triangles there and fit cylinders (half the area, measured 0.51); made
// to span two radii along their axis they do not, except seeds hemmed in
// by failed ones, which cannot grow and are kept as before (0.17 here;
// 7% of that real fillet's faces).
TEST(SparseRecover, FineTorusFilletIsNoChainOfCylinders) {
  const Builder B = quarterTube(100, 1, 150, 0.2);
  SparseParams off;
  off.recover_seed_radii = 0;
  const double without = areaShareTyped(B, SurfaceType::Cylinder, off);
  const double with = areaShareTyped(B, SurfaceType::Cylinder, SparseParams{});
  EXPECT_GT(without, 0.4);
  EXPECT_LT(with, 0.25);
  EXPECT_LT(with, 0.5 * without);
}

// The same grid on a straight fillet is still recovered, as one cylinder.
TEST(SparseRecover, FineCylinderFilletStillRecovered) {
  const Builder B = quarterTube(0, 1, 150, 0.2);
  const Mesh m = normalized(B.mesh);
  const Adjacency adj = buildAdjacency(m);
  const SparseResult r = segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 1), SparseParams{});
  EXPECT_DOUBLE_EQ(segMiou(B.mesh, B.gt, r.region_of_face), 1.0);
  ASSERT_GE(r.region_of_face[0], 0);
  EXPECT_EQ(r.regions[size_t(r.region_of_face[0])].type, SurfaceType::Cylinder);
}


// A finely meshed freeform sheet, every face sparse (as typing re-segments
// a freeform region): each seed fits a cylinder while short, and the seeds
// whose radius is larger than the sheet take all of it. Before the sheet
// was refitted whole for each such seed (recover_whole_retry_share 0): 103
// patches fitted per face on this sheet (0.85 s), 10 now, with the same
// regions (3262, 9 recovered).
TEST(SparseRecover, AChainThatFailedWholeIsNotRefitted) {
  Builder B;
  jitteredSheet(B, 50, [](double x, double y) { return 0.08 * std::sin(3 * x) * std::cos(2.5 * y); });
  const Mesh m = normalized(B.mesh);
  const Adjacency adj = buildAdjacency(m);
  const SparseResult r = segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 0), SparseParams{});
  EXPECT_LT(r.recover_fitted, 20 * m.numFaces());
  EXPECT_GT(r.recovered, 0u);
  // recover_whole_retry_share 0: refitted whole after each failed seed.
  SparseParams every;
  every.recover_whole_retry_share = 0;
  const SparseResult r0 = segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 0), every);
  EXPECT_GT(r0.recover_fitted, 50 * m.numFaces());
}

// A finely meshed bumpy sheet (local radii about a third of its width),
// every face sparse (as typing re-segments a freeform region): each seed
// fits a cylinder while short and fails once grown to span two radii, and
// with only the failed seed itself taken out, the next seed grew almost the
// same span and failed again. recover_drop_failed_span takes the grown set
// out: measured 10.5 -> 4.6 patches fitted per face here. Beside it, apart,
// a fine straight fillet is still recovered whole as one cylinder.
TEST(SparseRecover, AFailedSpanSeedsNoMore) {
  Builder B;
  jitteredSheet(B, 60, [](double x, double y) { return 0.03 * std::sin(11 * x) * std::cos(9 * y); },
                B.segment(SurfaceType::Freeform));
  const Builder tube = quarterTube(0, 0.1, 1, 0.02);
  const int cyl = B.segment(SurfaceType::Cylinder);
  const size_t first_tube_face = B.mesh.numFaces();
  for (const Tri& t : tube.mesh.triangles) {
    const Vec3 o{0, 0, 2};  // well away from the sheet
    B.tri(tube.mesh.positions[t[0]] + o, tube.mesh.positions[t[1]] + o, tube.mesh.positions[t[2]] + o, cyl);
  }
  const Mesh m = normalized(B.mesh);
  const Adjacency adj = buildAdjacency(m);
  const std::vector<uint8_t> sparse(m.numFaces(), 0);
  SparseParams drop;
  drop.recover_drop_failed_span = true;
  const SparseResult keep = segmentSparse(m, adj, sparse, SparseParams{});
  const SparseResult dropped = segmentSparse(m, adj, sparse, drop);
  EXPECT_LT(2 * dropped.recover_fitted, keep.recover_fitted);
  for (const SparseResult* r : {&keep, &dropped}) {
    const int32_t t = r->region_of_face[first_tube_face];
    ASSERT_GE(t, 0);
    EXPECT_EQ(r->regions[size_t(t)].type, SurfaceType::Cylinder);
    for (size_t f = first_tube_face; f < m.numFaces(); ++f) EXPECT_EQ(r->region_of_face[f], t);
  }
}
