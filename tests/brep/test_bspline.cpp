// Freeform regions as B-spline faces (src/brep/bspline.cpp): a block whose
// top is a freeform bump between four side planes becomes a valid closed
// solid with the bump as one B-spline face within the tolerance; a freeform
// region that is no height field stays faceted, with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cadseg/brep.h"
#include "cadseg/synth.h"
#include "mesh_builder.h"
#include "synth/builder.h"

using namespace cadseg;

namespace {

constexpr double kL = 60, kW = 40, kH = 20, kA = 5;
constexpr int kN = 24;  // grid cells per side of the top and bottom

double bump(double x, double y) { return kH + kA * std::sin(M_PI * x / kL) * std::sin(M_PI * y / kW); }

// The block [0,L]x[0,W] from z = 0 to the bump z = H + A sin(pi x/L) sin(pi y/W)
// (z = H on the sides), and its segmentation: five planes (bottom, x = 0,
// x = L, y = 0, y = W) and the freeform top, region 5.
struct BumpBlock {
  Mesh mesh;
  Segmentation seg;
};

BumpBlock bumpBlock() {
  test::MeshBuilder b;
  std::vector<int32_t> region;
  auto X = [](int i) { return kL * i / kN; };
  auto Y = [](int j) { return kW * j / kN; };
  auto quad = [&](const Vec3& a, const Vec3& c, const Vec3& d, const Vec3& e, int32_t r) {
    b.quad(a, c, d, e);
    region.insert(region.end(), {r, r});
  };
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) {
      const double x0 = X(i), x1 = X(i + 1), y0 = Y(j), y1 = Y(j + 1);
      quad({x0, y0, 0}, {x0, y1, 0}, {x1, y1, 0}, {x1, y0, 0}, 0);  // bottom, facing -z
      quad({x0, y0, bump(x0, y0)}, {x1, y0, bump(x1, y0)}, {x1, y1, bump(x1, y1)}, {x0, y1, bump(x0, y1)}, 5);
    }
  for (int k = 0; k < kN; ++k) {
    const double y0 = Y(k), y1 = Y(k + 1), x0 = X(k), x1 = X(k + 1);
    quad({0, y0, 0}, {0, y0, kH}, {0, y1, kH}, {0, y1, 0}, 1);
    quad({kL, y0, 0}, {kL, y1, 0}, {kL, y1, kH}, {kL, y0, kH}, 2);
    quad({x0, 0, 0}, {x1, 0, 0}, {x1, 0, kH}, {x0, 0, kH}, 3);
    quad({x0, kW, 0}, {x0, kW, kH}, {x1, kW, kH}, {x1, kW, 0}, 4);
  }
  BumpBlock out{std::move(b.mesh), {}};
  out.seg.region_of_face = region;
  const Primitive prims[5] = {synth::planePrim({0, 0, -1}, {0, 0, 0}), synth::planePrim({-1, 0, 0}, {0, 0, 0}),
                              synth::planePrim({1, 0, 0}, {kL, 0, 0}), synth::planePrim({0, -1, 0}, {0, 0, 0}),
                              synth::planePrim({0, 1, 0}, {0, kW, 0})};
  out.seg.regions.resize(6);
  for (uint32_t r = 0; r < 6; ++r) {
    out.seg.regions[r].id = r;
    out.seg.regions[r].type = r < 5 ? SurfaceType::Plane : SurfaceType::Freeform;
    if (r < 5) out.seg.regions[r].fit = prims[r];
  }
  for (uint32_t f = 0; f < region.size(); ++f) out.seg.regions[size_t(region[f])].faces.push_back(f);
  return out;
}

}  // namespace

TEST(BrepBspline, FreeformTopIsOneBsplineFaceOfAValidClosedSolid) {
  const BumpBlock bb = bumpBlock();
  const BrepResult r = buildBrep(bb.mesh, bb.seg);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.solids, 1u);
  EXPECT_EQ(r.shells, 1u);
  EXPECT_EQ(r.faces, 6u);
  EXPECT_EQ(r.faceted_faces, 0u);
  EXPECT_EQ(r.bspline_faces, 1u);
  ASSERT_EQ(r.regions.size(), 6u);
  const BrepFaceReport& top = r.regions[5];
  EXPECT_TRUE(top.bspline);
  EXPECT_FALSE(top.faceted);
  EXPECT_EQ(top.brep_faces, 1u);
  EXPECT_GT(top.max_deviation, 0.0);
  EXPECT_LE(top.max_deviation, r.curve_tolerance);
  for (int p = 0; p < 5; ++p) EXPECT_FALSE(r.regions[size_t(p)].bspline) << p;
  // The exact volume: L W H + A (2L/pi)(2W/pi); the mesh's chords lie below the bump.
  const double exact = kL * kW * kH + kA * (2 * kL / M_PI) * (2 * kW / M_PI);
  EXPECT_NEAR(r.brep_volume, exact, exact * 2e-4);
  EXPECT_GT(r.brep_volume, r.mesh_volume);
  for (const std::string& w : r.warnings) ADD_FAILURE() << "warning: " << w;
  // The round trip labels the top's triangles with the B-spline face.
  ASSERT_EQ(r.face_of_triangle.size(), bb.mesh.numFaces());
  for (uint32_t f = 0; f < bb.mesh.numFaces(); ++f) {
    if (bb.seg.region_of_face[f] == 5) {
      EXPECT_EQ(r.face_of_triangle[f], 5) << "triangle " << f;
    }
  }
}

TEST(BrepBspline, JsonAndStepSayBspline) {
  const BumpBlock bb = bumpBlock();
  const BrepResult r = buildBrep(bb.mesh, bb.seg);
  const nlohmann::json j = nlohmann::json::parse(encodeBrepJson(r));
  EXPECT_EQ(j["faces_by_type"]["bspline"], 1);
  EXPECT_EQ(j["faces_by_type"]["plane"], 5);
  EXPECT_EQ(j["faces_by_type"]["faceted"], 0);
  EXPECT_DOUBLE_EQ(j["area_on_surfaces"].get<double>(), 1.0);
  const nlohmann::json& top = j["regions"][5];
  EXPECT_EQ(top["type"], "bspline");
  EXPECT_EQ(top["region_type"], "freeform");
  EXPECT_LE(top["max_deviation"].get<double>(), r.curve_tolerance);
  EXPECT_GE(top["params"]["poles_u"].get<int>(), 4);
  const std::string p =
      (std::filesystem::temp_directory_path() / ("cadseg_bspline_" + std::to_string(::getpid()) + ".step")).string();
  writeBrepStep(r, p);
  const std::vector<StepFaceInfo> faces = readStepFaces(p);
  const StepSolidInfo solid = readStepSolids(p);
  std::filesystem::remove(p);
  int bspline = 0, planes = 0;
  for (const StepFaceInfo& f : faces) {
    bspline += f.surface == "bspline";
    planes += f.surface == "plane";
  }
  EXPECT_EQ(bspline, 1);
  EXPECT_EQ(planes, 5);
  EXPECT_EQ(solid.solids, 1u);
  EXPECT_TRUE(solid.valid);
  EXPECT_NEAR(solid.volume, r.brep_volume, std::fabs(r.brep_volume) * 1e-6);
}

TEST(BrepBspline, FreeformThatIsNoHeightFieldStaysFacetedWithTheReason) {
  // A closed cylinder whose side is called freeform: it turns all the way
  // round its axis, so no plane sees it as a height field.
  const Fixture fx = cylinder(20, 40, 64);
  Segmentation seg;
  seg.region_of_face.assign(fx.mesh.numFaces(), 0);
  seg.regions.resize(3);
  for (uint32_t f = 0; f < fx.mesh.numFaces(); ++f) {
    const int32_t r = fx.type[f] == SurfaceType::Cylinder ? 0 : (fx.mesh.corner(f, 0).z < 20 ? 1 : 2);
    seg.region_of_face[f] = r;
    seg.regions[size_t(r)].faces.push_back(f);
  }
  seg.regions[0].type = SurfaceType::Freeform;
  seg.regions[1].type = seg.regions[2].type = SurfaceType::Plane;
  seg.regions[1].fit = synth::planePrim({0, 0, -1}, {0, 0, 0});
  seg.regions[2].fit = synth::planePrim({0, 0, 1}, {0, 0, 40});
  const BrepResult r = buildBrep(fx.mesh, seg);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.solids, 1u);
  EXPECT_EQ(r.bspline_faces, 0u);
  EXPECT_TRUE(r.regions[0].faceted);
  EXPECT_FALSE(r.regions[0].bspline);
  bool said = false;
  for (const std::string& w : r.warnings) said |= w.find("region 0 (freeform) kept faceted: B-spline: not a height field") == 0;
  EXPECT_TRUE(said);
}
