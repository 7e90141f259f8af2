// A fillet torus as OCCT meshes it finely (issue 14's 1M-triangle part has
// a 0.18 mm fillet on an 18 mm arc): §4 (src/sparse/recover.cpp) must not
// claim it as a chain of short cylinders; it recovers it as a torus.
#include <gtest/gtest.h>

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

// A 20° sector of a torus of major radius 18, minor 0.18 (its whole tube;
// two disc ends), meshed with OCCT at linear deflection `lin` (model
// units) and angular deflection `ang` (rad).
TessellateResult fineTorus(double lin, double ang) {
  const std::string p =
      (fs::temp_directory_path() / ("cadseg_fine_torus_" + std::to_string(::getpid()) + ".step")).string();
  Message::DefaultMessenger()->ChangePrinters().Clear();
  const TopoDS_Shape torus = BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 18, 0.18, 0.35).Shape();
  STEPControl_Writer w;
  w.Transfer(torus, STEPControl_AsIs);
  w.Write(p.c_str());
  TessellateParams tp;
  tp.linear_deflection = lin;
  tp.angular_deflection = ang;
  TessellateResult r = tessellateStep(p, tp);
  fs::remove(p);
  return r;
}

// Area shares of the torus face's triangles by the type of their §4 region.
std::array<double, 6> sharesByType(const TessellateResult& t, const SparseParams& p) {
  const Mesh m = normalized(t.mesh);
  const Adjacency adj = buildAdjacency(m);
  const SparseResult r = segmentSparse(m, adj, std::vector<uint8_t>(m.numFaces(), 1), p);
  std::array<double, 6> share{};
  double torus = 0;
  for (size_t f = 0; f < m.numFaces(); ++f) {
    if (t.type[f] != SurfaceType::Torus) continue;
    const double a = faceArea(m, f);
    torus += a;
    if (r.region_of_face[f] >= 0) share[size_t(r.regions[size_t(r.region_of_face[f])].type)] += a;
  }
  for (double& s : share) s /= torus;
  return share;
}

}  // namespace

// 38,300 triangles at 1e-4 / 0.05: with the seed span rule off, 91% of
// the torus is claimed as cylinder pieces (534 regions in all); with the
// defaults, all of it is one torus of the right radii.
TEST(FineTorus, RecoveredAsOneTorusNotCylinderPieces) {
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
