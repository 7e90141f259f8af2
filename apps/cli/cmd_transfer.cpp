// `cadseg transfer IN.step MESH -o PREFIX`: ground truth for a CAD system's
// own mesh export, from the part's STEP file (as data/genuine was made).
#include <filesystem>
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

struct TransferOptions {
  std::string step;
  MeshInputOptions in;
  std::string prefix;
  double max_distance = 3e-4;
  double reference_deflection = 2e-5;
  double reference_angle = 0.1;
  bool quiet = false;
} opt;

const char* kDescription =
    "Label each triangle of a mesh exported by a CAD system with the B-rep face of the part's STEP file\n"
    "that it lies on, and write ground truth in the shared data's format:\n"
    "  PREFIX.gt.txt   `<segment_id> <type> <brep_face_id>` per triangle, in the mesh's order\n"
    "  PREFIX.gt.json  segments (surface type, faces, areas, parameters in the mesh's frame) and the\n"
    "                  transfer's facts (alignment, centroid distances, reference mesh)\n"
    "The mesh is aligned to the STEP by its bounding box: a unit scale (1, 10, 25.4, 304.8, 1000 or an\n"
    "inverse) and a translation (exporters often move parts into the positive octant). Open CASCADE\n"
    "meshes the STEP finely to propose candidate faces; each centroid is then projected exactly on the\n"
    "candidates' surfaces and classified inside their trimming loops. Refused, with the counts and the\n"
    "worst case, when the boxes do not match, or when any centroid is farther than --max-distance from\n"
    "every face, or any triangle straddles two segments: then the mesh is not an export of this part.\n"
    "Segments, types and parameters follow `cadseg tessellate` (adjacent faces on one analytic surface\n"
    "are one segment). Nothing is written on an error (exit 2).\n"
    "Example:\n"
    "  cadseg transfer part.step part_export.stl -o part_export";

CLI::App* setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("transfer", "Label a CAD system's mesh export with the faces of its STEP part");
  cmd->description(kDescription);
  cmd->add_option("STEP", opt.step, "The part's STEP file (.step/.stp)")->required();
  addMeshInput(cmd, opt.in);
  cmd->add_option("-o,--output", opt.prefix, "Output prefix: writes PREFIX.gt.txt, PREFIX.gt.json")->required();
  cmd->add_option("--max-distance", opt.max_distance,
                  "Largest distance from a triangle's centroid to its face, as a fraction of the bounding-box "
                  "diagonal")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--reference-deflection", opt.reference_deflection,
                  "Linear deflection of the reference mesh that proposes candidate faces, as a fraction of the "
                  "diagonal")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--reference-angle", opt.reference_angle, "Angular deflection of the reference mesh, radians")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", opt.quiet, "Print nothing on success");
  return cmd;
}

int run() {
#ifdef CADSEG_HAVE_OCCT
  requireOutputFolder(opt.prefix);
  MeshInputOptions in = opt.in;
  const LoadedMesh lm = loadMesh(in);
  TransferParams p;
  p.max_centroid_distance = opt.max_distance;
  p.reference_deflection = opt.reference_deflection;
  p.reference_angle = opt.reference_angle;
  const std::string name = std::filesystem::path(opt.in.path).filename().string();
  const TessellateResult r = transferStep(opt.step, lm.mesh, name, p);
  writeGroundTruth(r, opt.prefix);
  if (!opt.quiet) {
    const TransferInfo& t = *r.transfer;
    std::cout << fmt::format("{} -> {}: {} triangles on {} segments ({} B-rep faces), {}; centroid distance max "
                             "{:.3g} ({:.2g} of the diagonal), mean {:.3g}\n",
                             name, r.source, r.mesh.numFaces(), r.segments.size(), r.brep_faces, t.units,
                             t.centroid_dist_max, t.centroid_dist_max / r.diagonal, t.centroid_dist_mean);
    std::cout << "wrote " << opt.prefix << ".gt.txt, " << opt.prefix << ".gt.json\n";
  }
  return 0;
#else
  requireOcct();
#endif
}

const CommandRegistrar reg{Command{"transfer", 62, setup, run}};

}  // namespace
}  // namespace cadseg::cli
