// Named fixtures for `cadseg demo` and the ground-truth writer (issue 2
// item 6; `.gt.txt` format of ../shared/data/README.md).
#include <cstdio>
#include <string>

#include "cadseg/segmentation.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/synth.h"

namespace cadseg {

namespace {


PlateParams platePreset(int csk, int cbore, int boss) {
  PlateParams p;
  p.countersinks = csk;
  p.counterbores = cbore;
  p.bosses = boss;
  return p;
}

}  // namespace

const std::vector<FixtureEntry>& fixtureCatalog() {
  static const std::vector<FixtureEntry> cat = [] {
    std::vector<FixtureEntry> c;
    c.push_back({"filleted_block",
                 "100x60x40 block, all edges filleted R5 (cylinders, sphere corners), boss R15 H20 with R3 torus "
                 "fillet, a 90 deg countersunk through hole (the default demo part; 31 segments)",
                 [] {
                   FilletBlockParams p;
                   p.countersunk_hole = true;
                   return filletedBlock(p);
                 }});
    c.push_back({"filleted_block_s5", "the section 5 fixture exactly: 100x60x40, fillets R5, boss R15 H20, torus R3 (29 segments)",
                 [] { return filletedBlock(); }});
    c.push_back({"filleted_block_plain", "100x60x40 block with all twelve edges filleted R5 (26 segments)", [] {
                   FilletBlockParams p;
                   p.boss = false;
                   return filletedBlock(p);
                 }});
    c.push_back({"filleted_block_rotated", "the default part rotated 30 deg about (1,2,3) and moved: no axis-aligned faces",
                 [] {
                   FilletBlockParams p;
                   p.countersunk_hole = true;
                   return transformed(filletedBlock(p), {1, 2, 3}, 30 * 3.14159265358979323846 / 180, {7, -3, 11});
                 }});
    c.push_back({"box", "40x30x20 box (6 planes, 12 triangles)", [] { return box(); }});
    c.push_back({"prism8", "8-facet prism (10 planes)", [] { return prism(8); }});
    c.push_back({"cylinder256", "256-facet closed cylinder (1 cylinder + 2 planes)", [] { return cylinder(); }});
    c.push_back({"cone", "cone frustum R20/R8 H15, 64 facets (1 cone + 2 planes)", [] { return coneFrustum(); }});
    c.push_back({"cone_shallow", "cone frustum with a 1.43 deg half-angle (a draft; R10/R9.5 H20, 96 facets)",
                 [] { return coneFrustum(10, 9.5, 20, 96); }});
    c.push_back({"stepped_shaft", "coaxial cylinders R20 and R12 joined by an annular step (5 segments)",
                 [] { return steppedShaft(); }});
    c.push_back({"plate_holes", "120x90x10 plate with 12 through holes of 32 facets (12 cylinders + 6 planes)",
                 [] { return plateWithHoles(); }});
    c.push_back({"plate_countersinks", "plate with 12 countersunk through holes (12 cones + 12 cylinders + 6 planes)",
                 [] { return plateWithHoles(platePreset(12, 0, 0)); }});
    c.push_back({"plate_counterbores", "plate with 12 counterbored holes (24 coaxial cylinders, 12 annular planes)",
                 [] { return plateWithHoles(platePreset(0, 12, 0)); }});
    c.push_back({"plate_bosses", "plate with 12 cylindrical bosses (12 cylinders, 12 top planes)",
                 [] { return plateWithHoles(platePreset(0, 0, 12)); }});
    c.push_back({"plate_mixed", "plate with 3 countersinks, 3 counterbores, 3 bosses, 3 through holes",
                 [] { return plateWithHoles(platePreset(3, 3, 3)); }});
    c.push_back({"countersink", "plate with one 90 deg countersunk through hole (cone + cylinder)", [] {
                   PlateParams p;
                   p.holes_x = p.holes_y = 1;
                   p.size_x = p.size_y = 30;
                   p.countersinks = 1;
                   p.hole_facets = 48;
                   return plateWithHoles(p);
                 }});
    c.push_back({"twin_holes", "plate with two overlapping parallel holes that touch (2 cylinders)",
                 [] { return twinHoles(); }});
    c.push_back({"plate_1000_holes", "320x200 plate with 1,000 parallel holes, 200 countersunk (section 4 scale)",
                 [] { return plateWithHoles(scalePlateParams()); }});
    c.push_back({"radial_holes_300", "300-facet ring prism with a blind hole on each facet (300 axes)",
                 [] { return radialHoles(); }});
    c.push_back({"sphere", "sphere R10, edge 0.1 R (1 sphere)", [] { return sphere(); }});
    c.push_back({"sphere_concave", "sphere R10 oriented inwards (a cavity; negative volume)",
                 [] { return sphere(10, 0, true); }});
    c.push_back({"capsule", "cylinder R10 L30 with hemispherical ends (1 cylinder + 2 sphere patches, tangent)",
                 [] { return capsule(); }});
    c.push_back({"torus", "torus R30 r10, edge 0.1 r (1 torus)", [] { return torus(); }});
    c.push_back({"torus_concave", "torus R30 r10 oriented inwards (negative volume)",
                 [] { return torus(30, 10, 0, true); }});
    c.push_back({"cylinder_fine", "cylinder R10 H30 with small regular triangles (edge ~0.1 R) for curvature tests",
                 [] { return cylinder(10, 30, 63, 30); }});
    c.push_back({"cylinder_fine_concave", "the same, oriented inwards (a bore; negative volume)",
                 [] { return cylinder(10, 30, 63, 30, true); }});
    c.push_back({"plate_1m", "640x400 plate, 4,000 holes of 64 facets, 200 countersunk (~1M triangles, benchmarks)",
                 [] { return plateWithHoles(largePlateParams()); }});
    return c;
  }();
  return cat;
}

Fixture makeFixture(const std::string& name) {
  std::string known;
  for (const auto& e : fixtureCatalog()) {
    if (e.name == name) {
      Fixture f = e.make();
      f.name = name;
      return f;
    }
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw Error("unknown fixture '" + name + "'; known parts: " + known + " (see `cadseg demo --list`)");
}

std::string encodeGroundTruth(const Fixture& f) {
  std::string out;
  out.reserve(f.segment.size() * 16);
  char buf[64];
  for (size_t i = 0; i < f.segment.size(); ++i) {
    const int n = std::snprintf(buf, sizeof buf, "%d %s %u\n", f.segment[i], toString(f.type[i]), f.brep_face[i]);
    out.append(buf, static_cast<size_t>(n));
  }
  return out;
}

void writeGroundTruth(const std::string& path, const Fixture& f) { writeFileAtomic(path, encodeGroundTruth(f)); }

}  // namespace cadseg
