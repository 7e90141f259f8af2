// Region typing and clean-up (src/typing/typing.cpp) on fixtures with
// known answers.
#include <gtest/gtest.h>

#include <set>

#include "cadseg/adjacency.h"
#include "cadseg/synth.h"
#include "cadseg/typing.h"
#include "test_util.h"
#include "typing/typing_util.h"

using namespace cadseg;

namespace {

// Runs typing with every face in one region; returns the regions.
std::vector<Region> typeAll(const Mesh& mesh, std::vector<int32_t>* rof_out = nullptr) {
  const Mesh s = normalized(mesh);
  const Adjacency adj = buildAdjacency(s);
  std::vector<int32_t> rof(s.numFaces(), 0);
  std::vector<Region> regions(1);
  test::runTyping(s, adj, rof, regions);
  if (rof_out) *rof_out = rof;
  return regions;
}

std::multiset<SurfaceType> types(const std::vector<Region>& rs) {
  std::multiset<SurfaceType> t;
  for (const Region& r : rs) t.insert(r.type);
  return t;
}

}  // namespace

TEST(Typing, OneRegionBoxSplitsIntoSixPlanes) {
  const auto rs = typeAll(box().mesh);
  ASSERT_EQ(rs.size(), 6u);
  for (const Region& r : rs) {
    EXPECT_EQ(r.type, SurfaceType::Plane);
    EXPECT_EQ(r.faces.size(), 2u);
  }
}

TEST(Typing, OneRegionCylinderSplitsIntoCylinderAndCaps) {
  const auto rs = typeAll(cylinder(20, 40, 64).mesh);
  EXPECT_EQ(types(rs), (std::multiset<SurfaceType>{SurfaceType::Plane, SurfaceType::Plane, SurfaceType::Cylinder}));
  for (const Region& r : rs)
    if (r.type == SurfaceType::Cylinder) {
      EXPECT_NEAR(r.fit.radius, 20.0 / 40.0, 1e-6);  // scaled frame: longest edge 40
    }
}

TEST(Typing, KeepsAFittingRegionWhole) {
  // A sphere given as one region stays one sphere (no split into planes).
  const auto rs = typeAll(sphere(10).mesh);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].type, SurfaceType::Sphere);
}

TEST(Typing, DuplicatedBodiesStayApart) {
  // Two identical copies of a box (an assembly with a duplicated part):
  // every edge is shared by four faces; regions must not span the copies.
  Mesh m = box().mesh;
  const size_t nf = m.numFaces();
  for (size_t f = 0; f < nf; ++f) m.triangles.push_back(m.triangles[f]);
  std::vector<int32_t> rof;
  const auto rs = typeAll(m, &rof);
  EXPECT_EQ(rs.size(), 12u);
  for (size_t f = 0; f < nf; ++f) EXPECT_NE(rof[f], rof[f + nf]) << "face " << f;
}

TEST(Typing, TouchingBoxesKeepTheirOwnFaces) {
  // Two boxes side by side sharing one face (coincident, opposite normals).
  Mesh a = box(10, 10, 10).mesh, b = a;
  for (Vec3& p : b.positions) p.x += 10;
  Mesh m = a;
  const uint32_t off = uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (Tri t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  // Weld the shared face's vertices exactly.
  Mesh w;
  {
    std::vector<uint32_t> map(m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) {
      size_t j = 0;
      while (j < w.positions.size() && !(w.positions[j] == m.positions[i])) ++j;
      if (j == w.positions.size()) w.positions.push_back(m.positions[i]);
      map[i] = uint32_t(j);
    }
    for (Tri t : m.triangles) w.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  }
  std::vector<int32_t> rof;
  const auto rs = typeAll(w, &rof);
  // Each box keeps its six planes; coplanar sides of the two boxes are not
  // merged across the seam.
  EXPECT_EQ(rs.size(), 12u);
  for (size_t f = 0; f < a.numFaces(); ++f)
    for (size_t g = a.numFaces(); g < w.numFaces(); ++g) EXPECT_NE(rof[f], rof[g]);
}

// Blend growing: the §5 block's fillets and corners as one region (one
// curvature, one mean-shift group) fit no single primitive. With §4's
// re-segmentation off, only growBlends can carve it: every spherical corner
// grows as a sphere, and the fillet strips left between them are cylinders.
TEST(Typing, BlendGrowingCarvesSpheresFromAFilletNetwork) {
  const Fixture fx = filletedBlock();
  const Mesh s = normalized(fx.mesh);
  const Adjacency adj = buildAdjacency(s);
  auto run = [&](uint32_t blend_min_region_faces) {
    std::vector<int32_t> rof(s.numFaces(), -1);
    for (size_t f = 0; f < s.numFaces(); ++f) {
      const Primitive& g = fx.segment_prim[fx.segment[f]];
      const bool corner_or_fillet =
          g.type == SurfaceType::Sphere || (g.type == SurfaceType::Cylinder && std::abs(g.radius - 5.0) < 1e-9);
      if (corner_or_fillet) rof[f] = 0;
    }
    std::vector<Region> regions(1);
    TypingParams p;
    p.split_min_faces = 0;  // no §4 re-segmentation
    p.blend_min_region_faces = blend_min_region_faces;
    test::runTyping(s, adj, rof, regions, p);
    // Per GT segment in the region: does one region hold exactly its faces
    // with its type?
    size_t exact = 0;
    std::set<int32_t> segs;
    for (size_t f = 0; f < s.numFaces(); ++f)
      if (rof[f] >= 0) segs.insert(fx.segment[f]);
    for (int32_t g : segs) {
      std::set<int32_t> regs;
      size_t count = 0;
      for (size_t f = 0; f < s.numFaces(); ++f)
        if (fx.segment[f] == g) regs.insert(rof[f]), ++count;
      if (regs.size() != 1 || *regs.begin() < 0) continue;
      const Region& r = regions[*regs.begin()];
      if (r.faces.size() == count && r.type == fx.segment_prim[g].type) ++exact;
    }
    return std::pair{exact, segs.size()};
  };
  const auto [exact, total] = run(TypingParams{}.blend_min_region_faces);
  EXPECT_EQ(total, 20u);  // 12 fillets, 8 corners
  EXPECT_EQ(exact, 20u);
  EXPECT_EQ(run(0).first, 0u);  // without it: one freeform region
}

// Tiny regions dissolve face by face: a 2-face region straddling a rim of a
// closed cylinder (one strip triangle, one cap triangle) gives each face
// back to the surface that holds it, so all three are whole again. Off, the
// pair stays together (and goes whole to one side).
TEST(Typing, TinyStraddlingRegionDissolves) {
  const Fixture fx = cylinder(20, 40, 64);
  const Mesh s = normalized(fx.mesh);
  const Adjacency adj = buildAdjacency(s);
  // One region per GT plane, except a straddling pair across an edge.
  uint32_t fa = 0, fb = kNone;
  for (uint32_t g = 1; g < s.numFaces() && fb == kNone; ++g)
    if (fx.segment[g] != fx.segment[fa]) {
      bool adjacent = false;
      adj.forEachNeighbour(fa, [&](uint32_t h, uint32_t, uint32_t) { adjacent |= h == g; });
      if (adjacent) fb = g;
    }
  ASSERT_NE(fb, kNone);
  auto run = [&](uint32_t tiny) {
    std::vector<int32_t> rof(s.numFaces());
    for (size_t f = 0; f < s.numFaces(); ++f) rof[f] = fx.segment[f];
    rof[fa] = rof[fb] = int32_t(fx.numSegments());
    std::vector<Region> regions(fx.numSegments() + 1);
    TypingParams p;
    p.tiny_region_faces = tiny;
    test::runTyping(s, adj, rof, regions, p);
    return std::pair{regions, rof};
  };
  const auto [rs, rof] = run(TypingParams{}.tiny_region_faces);
  ASSERT_EQ(rs.size(), 3u);
  EXPECT_EQ(types(rs), (std::multiset<SurfaceType>{SurfaceType::Plane, SurfaceType::Plane, SurfaceType::Cylinder}));
  for (size_t f = 0; f < s.numFaces(); ++f)
    for (size_t g = f + 1; g < s.numFaces(); ++g) ASSERT_EQ(rof[f] == rof[g], fx.segment[f] == fx.segment[g]);
  const auto [rs0, rof0] = run(0);
  bool same = true;
  for (size_t f = 0; f < s.numFaces(); ++f)
    for (size_t g = f + 1; g < s.numFaces(); ++g) same &= (rof0[f] == rof0[g]) == (fx.segment[f] == fx.segment[g]);
  EXPECT_FALSE(same);  // without it the pair goes whole to one side
}

// Per-pass wall times come back in pass order, one per pass that ran.
TEST(Typing, PassTimesListThePassesInOrder) {
  const Mesh s = normalized(box().mesh);
  const Adjacency adj = buildAdjacency(s);
  std::vector<int32_t> rof(s.numFaces(), 0);
  std::vector<Region> regions(1);
  std::vector<TypingPassTime> times;
  test::runTyping(s, adj, rof, regions, {}, &times);
  std::vector<std::string> names;
  for (const auto& t : times) {
    names.push_back(t.name);
    EXPECT_GE(t.seconds, 0.0);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"bodies", "type", "resegment", "blends", "tiny", "graph",
                                             "merge_surfaces", "facet_chains", "absorb_tiny", "refit",
                                             "split_planes", "claim_exact"}));
  TypingParams p;
  p.merge = false;
  times.clear();
  rof.assign(s.numFaces(), 0);
  regions.assign(1, Region{});
  test::runTyping(s, adj, rof, regions, p, &times);
  EXPECT_EQ(times.size(), 7u);  // no tiny, merge_surfaces, facet_chains, absorb_tiny, claim_exact
}
