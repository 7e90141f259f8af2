// `cadseg tessellate IN.step -o PREFIX`: mesh a STEP part with Open CASCADE
// and write its ground truth (PREFIX.stl, PREFIX.gt.txt, PREFIX.gt.json).
#include <iostream>
#include <string>

#include "cadseg/error.h"
#include "cli.h"
#ifdef CADSEG_HAVE_OCCT
#include <fmt/format.h>

#include "cadseg/step.h"
#endif

namespace cadseg::cli {
namespace {

struct TessellateOptions {
  std::string input;
  std::string prefix;
  double linear_deflection = 0.0;
  bool relative = false;
  double angular_deflection = 0.5;
  bool quiet = false;
};
TessellateOptions opt;

const char* kDescription =
    "Mesh a STEP part with Open CASCADE's own mesher, the way CAD systems export STL (no remeshing), and\n"
    "write its per-triangle ground truth:\n"
    "  PREFIX.stl      binary STL, faces in B-rep order, outward (reversed faces flipped)\n"
    "  PREFIX.gt.txt   `<segment_id> <type> <brep_face_id>` per triangle\n"
    "  PREFIX.gt.json  segments with surface type, OCCT type, faces, areas and analytic parameters\n"
    "Every face of every shape is read (solids, shells, free faces). Surface type follows the geometry:\n"
    "a B-spline or other freeform face that is exactly flat is a plane. Adjacent faces on the same\n"
    "analytic surface form one segment (within 1e-6 of the bounding-box diagonal, 1e-6 rad).\n"
    "Files are written atomically; on an error (unreadable file, no B-rep faces) nothing is written and\n"
    "the exit code is 2. Faces the mesher leaves empty are reported on stderr and are in no segment.\n"
    "Defaults reproduce the shipped ground truth (data/real). Finer meshes: curved faces refine with\n"
    "both deflections, flat faces only as their edges do.\n"
    "Examples:\n"
    "  cadseg tessellate part.step -o part\n"
    "  cadseg tessellate part.step -o fine --linear-deflection 0.00002 --relative --angular-deflection 0.05";

CLI::App* setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("tessellate", "Mesh a STEP file with OCCT and write STL + ground truth labels");
  cmd->description(kDescription);
  cmd->add_option("STEP", opt.input, "Input STEP file (.step/.stp, AP203/AP214/AP242)")->required();
  cmd->add_option("-o,--output", opt.prefix, "Output prefix: writes PREFIX.stl, PREFIX.gt.txt, PREFIX.gt.json")
      ->required();
  cmd->add_option("--linear-deflection", opt.linear_deflection,
                  "Largest distance between a triangle and its surface, in model units (with --relative: a "
                  "fraction of the bounding-box diagonal). Default: 0.001 of the diagonal")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--relative", opt.relative, "--linear-deflection is a fraction of the bounding-box diagonal");
  cmd->add_option("--angular-deflection", opt.angular_deflection,
                  "Angular deflection (OCCT's Angle), radians: the largest angle between surface normals that one "
                  "triangle or edge segment spans")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", opt.quiet, "Print nothing on success");
  return cmd;
}

int run() {
#ifdef CADSEG_HAVE_OCCT
  TessellateParams p;
  p.linear_deflection = opt.linear_deflection;
  p.relative = opt.relative;
  p.angular_deflection = opt.angular_deflection;
  if (opt.relative && !(opt.linear_deflection > 0))
    throw Error("--relative needs --linear-deflection D (a fraction of the bounding-box diagonal, e.g. 0.0005)");
  const TessellateResult r = tessellateStep(opt.input, p);
  writeTessellation(r, opt.prefix);
  if (!opt.quiet) {
    std::cout << fmt::format("{}: {} B-rep faces, {} solids, {} triangles, {} segments; deflection {:.6g} "
                             "(diagonal {:.6g}), angle {:.6g} rad\n",
                             r.source, r.brep_faces, r.solids, r.mesh.numFaces(), r.segments.size(),
                             r.linear_deflection, r.diagonal, r.angular_deflection);
    std::cout << "wrote " << opt.prefix << ".stl, " << opt.prefix << ".gt.txt, " << opt.prefix << ".gt.json\n";
  }
  for (uint32_t f : r.faces_without_triangles)
    warn("B-rep face " + std::to_string(f) + " got no triangles from the mesher (a hole in the mesh)");
  return 0;
#else
  requireOcct();
#endif
}

const CommandRegistrar reg{Command{"tessellate", 60, setup, run}};

}  // namespace
}  // namespace cadseg::cli
