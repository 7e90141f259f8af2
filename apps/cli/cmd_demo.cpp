// `cadseg demo`: writes a built-in analytic CAD part (src/synth) as a binary
// STL plus its exact per-triangle ground truth (`.gt.txt`, format of
// ../shared/data/README.md). Issue 2 item 6.
#include <filesystem>
#include <iostream>
#include <map>

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/synth.h"
#include "cli.h"

namespace cadseg::cli {
namespace {

struct DemoOptions {
  std::string out;
  std::string part;
  bool list = false;
};
DemoOptions g_opt;

int runDemo() {
  const auto& cat = fixtureCatalog();
  if (g_opt.list) {
    for (const auto& e : cat) std::cout << e.name << "\t" << e.description << "\n";
    return 0;
  }
  if (g_opt.out.empty()) throw Error("demo: --out DIR is required (or use --list to see the parts)");
  const std::string name = g_opt.part.empty() ? cat.front().name : g_opt.part;
  const Fixture f = makeFixture(name);
  std::error_code ec;
  std::filesystem::create_directories(g_opt.out, ec);
  if (ec) throw Error("demo: cannot create output folder '" + g_opt.out + "': " + ec.message());
  const std::string stl = (std::filesystem::path(g_opt.out) / (name + ".stl")).string();
  const std::string gt = (std::filesystem::path(g_opt.out) / (name + ".gt.txt")).string();
  writeStlBinary(stl, f.mesh);
  writeGroundTruth(gt, f);
  std::map<std::string, int> by_type;
  const char* names[] = {"plane", "cylinder", "cone", "sphere", "torus", "freeform"};
  for (const Primitive& p : f.segment_prim) ++by_type[names[static_cast<int>(p.type)]];
  std::cout << "wrote " << stl << " and " << gt << ": " << f.mesh.numFaces() << " triangles, "
            << f.mesh.numVertices() << " vertices, " << f.numSegments() << " segments (";
  bool first = true;
  for (const auto& [t, c] : by_type) {
    std::cout << (first ? "" : ", ") << c << " " << t;
    first = false;
  }
  std::cout << ")\n";
  return 0;
}

CLI::App* setupDemo(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Write a built-in CAD-like test part: DIR/NAME.stl (binary STL) and DIR/NAME.gt.txt (its exact per-triangle "
      "ground truth, `<segment_id> <type> <brep_face_id>` per line). The parts are triangulated like CAD exports "
      "(long slender triangles on planes, strips on cylinders and cones, small regular triangles on blends).");
  cmd->add_option("--out,-o", g_opt.out, "Output folder (created if missing)");
  cmd->add_option("--part,-p", g_opt.part,
                  "Part to write (default: " + fixtureCatalog().front().name +
                      ", the filleted block with boss, torus fillet and countersunk hole); see --list");
  cmd->add_flag("--list", g_opt.list, "List the built-in parts with a description and exit");
  cmd->footer(
      "Examples:\n  cadseg demo --out demo\n  cadseg demo --out demo --part plate_1000_holes\n  cadseg demo --out demo && cadseg info demo/filleted_block.stl\n  cadseg demo --list");
  return cmd;
}

const CommandRegistrar kDemo{Command{"demo", 90, setupDemo, runDemo}};

}  // namespace
}  // namespace cadseg::cli
