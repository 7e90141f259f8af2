// Shared pieces of the `cadseg` command-line tool. apps/cli is the only
// place that prints or exits. Each verb lives in its own cmd_<verb>.cpp and
// registers itself with a static CommandRegistrar, so adding a verb never
// touches main.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg::cli {

// setup(app) adds the subcommand and its options to app and returns the
// subcommand; run() is called when that subcommand was chosen and returns
// the exit code. Errors: throw cadseg::Error (printed once, exit 2).
struct Command {
  std::string name;
  int order = 100;  // position in `cadseg --help`
  std::function<CLI::App*(CLI::App&)> setup;
  std::function<int()> run;
};

std::vector<Command>& registry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command c) { registry().push_back(std::move(c)); }
};

// Options every verb that reads a mesh shares.
struct MeshInputOptions {
  std::string path;
  double weld_tolerance = 0.0;
  uint64_t max_triangles = 100'000'000;
};
// Adds MESH (positional, required), --weld-tolerance, --max-triangles.
void addMeshInput(CLI::App* cmd, MeshInputOptions& opt);

struct LoadedMesh {
  Mesh mesh;                         // welded, input units, input face order
  std::vector<std::string> warnings;
  std::string format;
};
// Reads and welds; throws cadseg::Error with a clear message on bad input.
LoadedMesh loadMesh(const MeshInputOptions& opt);

// Throws cadseg::Error when the folder of an output PREFIX does not exist.
void requireOutputFolder(const std::string& prefix);

// The command line (main's argv), kept for requireOcct.
void setCommandLine(char** argv);

// Called by a STEP verb's run() in a `cadseg` compiled without
// CADSEG_HAVE_OCCT: execs the cadseg-occt helper on the same command line
// where the build has one, else throws the cadseg::Error of a build without
// Open CASCADE.
[[noreturn]] void requireOcct();

// Prints a warning line on stderr ("cadseg: warning: ...").
void warn(const std::string& msg);

}  // namespace cadseg::cli
