// Shared CLI helpers: the verb registry and mesh loading.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#ifdef CADSEG_OCCT_HELPER
#include <unistd.h>
#endif

#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/weld.h"
#include "cli.h"

namespace cadseg::cli {

std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}

void addMeshInput(CLI::App* cmd, MeshInputOptions& opt) {
  cmd->add_option("MESH", opt.path, "Input mesh: STL (binary or ASCII), OBJ, PLY or OFF")->required();
  cmd->add_option("--weld-tolerance", opt.weld_tolerance,
                  "Weld vertices closer than this fraction of the bounding box's longest edge "
                  "(default 0: exact position match, as CAD exporters write shared vertices)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-triangles", opt.max_triangles, "Refuse inputs with more triangles than this")
      ->capture_default_str();
}

LoadedMesh loadMesh(const MeshInputOptions& opt) {
  ReadOptions ro;
  ro.max_triangles = opt.max_triangles;
  ReadResult r = readMesh(opt.path, ro);
  WeldParams wp;
  wp.tolerance = opt.weld_tolerance;
  LoadedMesh out;
  out.mesh = weld(r.mesh, wp).mesh;
  out.warnings = std::move(r.warnings);
  out.format = toString(r.format);
  for (const auto& w : out.warnings) warn(w);
  return out;
}

void requireOutputFolder(const std::string& prefix) {
  const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw Error("output folder '" + dir.string() + "' does not exist; create it or choose another -o PREFIX");
}

namespace {
char** g_argv = nullptr;
}  // namespace

void setCommandLine(char** argv) { g_argv = argv; }

void requireOcct() {
#ifdef CADSEG_OCCT_HELPER
  // The verb was parsed here; cadseg-occt, which has Open CASCADE, parses
  // the same command line again and runs it (apps/cli/CMakeLists.txt).
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
  const std::filesystem::path beside = dir / CADSEG_OCCT_HELPER, installed = dir / CADSEG_OCCT_HELPER_INSTALLED;
  for (const std::filesystem::path& p : {beside, installed}) {
    if (ec || !g_argv || ::access(p.c_str(), X_OK) != 0) continue;
    std::cout.flush();
    std::cerr.flush();
    ::execv(p.c_str(), g_argv);
    throw Error("cannot run cadseg's STEP helper " + p.string() + ": " + std::strerror(errno));
  }
  throw Error("cadseg's STEP verbs run in its helper program cadseg-occt, which is missing (looked for " +
              beside.string() + " and " + installed.lexically_normal().string() +
              "); rebuild or reinstall cadseg (cmake --install)");
#else
  throw Error("this cadseg was built without Open CASCADE, so it cannot read STEP files; rebuild with "
              "-DCADSEG_OCCT=ON after installing OCCT's development packages (scripts/install-deps.sh)");
#endif
}

void warn(const std::string& msg) { std::cerr << "cadseg: warning: " << msg << "\n"; }

}  // namespace cadseg::cli
