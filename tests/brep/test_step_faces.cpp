// The STEP's face names and colours read back by OCCT's XCAF reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <unistd.h>

#include "cadseg/brep.h"
#include "cadseg/pipeline.h"
#include "cadseg/synth.h"

using namespace cadseg;

TEST(BrepStepFaces, FilletedBlockFacesAreNamedByRegionAndColouredByType) {
  const Fixture fx = filletedBlock();
  const Segmentation seg = segment(fx.mesh);
  const BrepResult r = buildBrep(fx.mesh, seg);
  ASSERT_TRUE(r.valid);
  ASSERT_EQ(r.faceted_faces, 0u);
  const std::string p =
      (std::filesystem::temp_directory_path() / ("cadseg_brep_names_" + std::to_string(::getpid()) + ".step")).string();
  writeBrepStep(r, p);
  const std::vector<StepFaceInfo> faces = readStepFaces(p);
  std::filesystem::remove(p);
  ASSERT_EQ(faces.size(), r.faces);
  std::set<int> ids;
  std::set<std::string> kinds;
  for (const StepFaceInfo& f : faces) {
    ASSERT_EQ(f.name.rfind("region_", 0), 0u) << f.name;
    const size_t us = f.name.find('_', 7);
    ASSERT_NE(us, std::string::npos) << f.name;
    const int id = std::stoi(f.name.substr(7, us - 7));
    ASSERT_GE(id, 0);
    ASSERT_LT(size_t(id), seg.regions.size());
    const SurfaceType t = seg.regions[size_t(id)].type;
    EXPECT_EQ(f.name, brepFaceName(id, t, false));
    EXPECT_EQ(f.surface, toString(t)) << f.name;  // the face lies on its region's kind of surface
    ASSERT_TRUE(f.has_color) << f.name;
    EXPECT_EQ(f.rgb, brepFaceColor(t, false)) << f.name;
    EXPECT_TRUE(ids.insert(id).second) << "two faces named " << f.name;
    kinds.insert(f.surface);
  }
  EXPECT_EQ(ids.size(), seg.regions.size());  // every region named once
  EXPECT_GE(kinds.size(), 4u);                // several types, so several colours checked
  EXPECT_NE(brepFaceColor(SurfaceType::Plane, false), brepFaceColor(SurfaceType::Cylinder, false));
  EXPECT_EQ(brepFaceName(7, SurfaceType::Plane, true), "region_7_plane_faceted");
  EXPECT_EQ(brepFaceName(-1, SurfaceType::Freeform, true), "unassigned");
}
