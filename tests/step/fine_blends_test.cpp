// Blends as OCCT meshes them finely (issue 14's 1M-triangle parts: a
// 0.18 mm fillet on an 18 mm arc, 1 mm balls): §4 (src/sparse/recover.cpp)
// must not claim them as chains of short cylinders; it recovers them as a
// torus and a sphere.
#include <gtest/gtest.h>

#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Writer.hxx>
#include <gp_Ax2.hxx>

#include <filesystem>
#include <unistd.h>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"
#include "cadseg/sparse.h"
#include "cadseg/step.h"

namespace fs = std::filesystem;
using namespace cadseg;

namespace {

// shape written as STEP and meshed by tessellateStep at linear deflection
// `lin` (model units) and angular deflection `ang` (rad).
TessellateResult tessellateShape(const TopoDS_Shape& shape, double lin, double ang) {
  const std::string p =
      (fs::temp_directory_path() / ("cadseg_fine_blend_" + std::to_string(::getpid()) + ".step")).string();
  Message::DefaultMessenger()->ChangePrinters().Clear();
  STEPControl_Writer w;
  w.Transfer(shape, STEPControl_AsIs);
  w.Write(p.c_str());
  TessellateParams tp;
  tp.linear_deflection = lin;
  tp.angular_deflection = ang;
  TessellateResult r = tessellateStep(p, tp);
  fs::remove(p);
  return r;
}

// A 20° sector of a torus of major radius 18, minor 0.18 (its whole tube;
// two disc ends).
TessellateResult fineTorus(double lin, double ang) {
  return tessellateShape(BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 18, 0.18, 0.35).Shape(), lin, ang);
}

// Area shares of the triangles of GT type `of` by the type of their §4
// region.
std::array<double, 6> sharesByType(const TessellateResult& t, const SparseParams& p,
                                   SurfaceType of = SurfaceType::Torus) {
  const Mesh m = normalized(t.mesh);
  const Adjacency adj = buildAdjacency(m);
  const SparseResult r = segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 1), p);
  std::array<double, 6> share{};
  double all = 0;
  for (size_t f = 0; f < m.numFaces(); ++f) {
    if (t.type[f] != of) continue;
    const double a = faceArea(m, f);
    all += a;
    if (r.region_of_face[f] >= 0) share[size_t(r.regions[size_t(r.region_of_face[f])].type)] += a;
  }
  for (double& s : share) s /= all;
  return share;
}

}  // namespace

// 38,300 triangles at 1e-4 / 0.05: with the seed span rule off, 91% of
// the torus is claimed as cylinder pieces (534 regions in all); with the
// defaults, all of it is one torus of the right radii.
TEST(FineBlends, RecoveredAsOneTorusNotCylinderPieces) {
  const TessellateResult t = fineTorus(1e-4, 0.05);
  ASSERT_GT(t.mesh.numFaces(), 20000u);
  SparseParams off;
  off.recover_seed_radii = 0;
  EXPECT_GT(sharesByType(t, off)[size_t(SurfaceType::Cylinder)], 0.5);  // the failure this guards against

  const Mesh m = normalized(t.mesh);
  const Adjacency adj = buildAdjacency(m);
  const SparseResult r = segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 1), SparseParams{});
  const auto share = sharesByType(t, SparseParams{});
  EXPECT_GT(share[size_t(SurfaceType::Torus)], 0.99);
  EXPECT_EQ(share[size_t(SurfaceType::Cylinder)], 0.0);
  size_t tori = 0;
  for (const Region& g : r.regions) {
    if (g.type != SurfaceType::Torus) continue;
    ++tori;
    EXPECT_NEAR(g.fit.radius / g.fit.radius2, 100.0, 0.1);  // 18 / 0.18, in any frame
  }
  EXPECT_EQ(tori, 1u);
}

// A capsule end as OCCT meshes it finely (fsr's 1 mm balls at 1M
// triangles): the sphere's chain runs on into the tangent cylinder of the
// same radius, so the seed grown to two radii holds both; the cylinder's
// patches are dropped from the sphere fit as checkGroup drops them, and
// the sphere is recovered in §4 (not left to §5).
TEST(FineBlends, CapsuleEndSphereRecoveredBesideItsCylinder) {
  const TopoDS_Shape cyl = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 1, 3).Shape();
  const TopoDS_Shape ball = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 3), 1).Shape();
  const TessellateResult t = tessellateShape(BRepAlgoAPI_Fuse(cyl, ball).Shape(), 2e-4, 0.1);  // 26,144 triangles
  ASSERT_GT(t.mesh.numFaces(), 20000u);
  const size_t sphere = size_t(SurfaceType::Sphere);
  SparseParams no_blends;
  no_blends.recover_blends = false;
  EXPECT_LT(sharesByType(t, no_blends, SurfaceType::Sphere)[sphere], 0.1);
  // One fit, no patch dropped (check_rounds 1): the seed that holds part of
  // the cylinder fits no sphere.
  SparseParams one_round;
  one_round.check_rounds = 1;
  EXPECT_LT(sharesByType(t, one_round, SurfaceType::Sphere)[sphere], 0.1);
  const auto share = sharesByType(t, SparseParams{}, SurfaceType::Sphere);
  EXPECT_GT(share[sphere], 0.99);
  EXPECT_EQ(share[size_t(SurfaceType::Cylinder)], 0.0);
}
