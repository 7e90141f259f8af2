// `cadseg brep MESH -o PREFIX`: segment, then rebuild a B-rep on the fitted
// surfaces (include/cadseg/brep.h). Writes PREFIX.step and PREFIX.brep.json.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

#include "cadseg/brep.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/pipeline.h"
#include "cadseg/step.h"
#include "cli.h"
#include "params.h"
#include "progress.h"

namespace cadseg::cli {
namespace {

struct BrepOptions {
  MeshInputOptions in;
  std::string prefix;
  ParamOptions params;
  BrepParams brep;
  std::string compare_step;
  bool check = false;
  int threads = 0;
  bool quiet = false;
} g;

// The code that needs Open CASCADE: in the cadseg-occt helper (common.cpp,
// requireOcct); `cadseg` itself parses the options and hands over.
#ifdef CADSEG_HAVE_OCCT
nlohmann::ordered_json stepJson(const StepSolidInfo& s) {
  return {{"solids", s.solids}, {"faces", s.faces}, {"valid", s.valid}, {"volume", s.volume}};
}

int runBrep() {
  const auto t0 = std::chrono::steady_clock::now();
  PipelineParams params = resolveParams(g.params);
  params.threads = g.threads;
  requireOutputFolder(g.prefix);
  const LoadedMesh lm = loadMesh(g.in);
  ProgressBar bar(!g.quiet && lm.mesh.numFaces() > 20000);
  const Segmentation seg = segment(lm.mesh, params, [&](std::string_view s, double f) { return bar.update(s, f); });
  bar.finish();
  const double t_seg = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const BrepResult r = buildBrep(lm.mesh, seg, g.brep);
  // The JSON is composed before the STEP is written: a failure leaves neither.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(encodeBrepJson(r));
  const StepSolidInfo source = g.compare_step.empty() ? StepSolidInfo{} : readStepSolids(g.compare_step);
  writeBrepStep(r, g.prefix + ".step");
  if (g.check || !g.compare_step.empty()) {
    j["step_readback"] = stepJson(readStepSolids(g.prefix + ".step"));
    uint32_t named = 0, coloured = 0;
    for (const StepFaceInfo& f : readStepFaces(g.prefix + ".step")) {
      named += !f.name.empty();
      coloured += f.has_color;
    }
    j["step_readback"]["named_faces"] = named;
    j["step_readback"]["coloured_faces"] = coloured;
  }
  if (!g.compare_step.empty()) {
    j["source_step"] = stepJson(source);
    // The B-rep written against the source's surfaces (points on its faces).
    const SourceComparison c = compareToSource(g.prefix + ".step", lm.mesh, g.compare_step);
    for (const auto& [key, x] : {std::pair{"brep_to_source", c.part}, std::pair{"mesh_to_source", c.mesh}})
      j["source_step"][key] = {{"max", x.max}, {"mean", x.mean},   {"p99", x.p99},
                               {"points", x.points}, {"far", x.far}, {"reference_deflection", x.reference_deflection}};
  }
  writeFileAtomic(g.prefix + ".brep.json", j.dump(2) + "\n");
  // Round trip: each triangle labelled by the B-rep face its centroid lies on.
  std::string rt;
  for (int32_t l : r.face_of_triangle)
    rt += fmt::format("{} {}\n", l, l >= 0 ? toString(seg.regions[l].type) : "freeform");
  writeFileAtomic(g.prefix + ".roundtrip.txt", rt);
  if (!g.quiet) {
    for (const std::string& w : r.warnings) warn(w);
    std::cout << fmt::format(
        "{}: {} regions -> {} faces ({} faceted from {} regions, {} B-spline), {} solid(s), {} shell(s), {}; volume {:.6g} "
        "(mesh {:.6g}); mesh->B-rep max {:.3g}\n",
        g.in.path, seg.regions.size(), r.faces, r.faceted_faces, r.faceted_regions, r.bspline_faces, r.solids, r.shells,
        r.valid ? "valid" : "NOT valid", r.brep_volume, r.mesh_volume, r.mesh_to_brep_max);
    std::cout << fmt::format("  wrote {0}.step {0}.brep.json {0}.roundtrip.txt  (segment {1:.3f} s, B-rep {2:.3f} s)\n",
                             g.prefix, t_seg, r.seconds);
  }
  return 0;
}
#else
int runBrep() { requireOcct(); }
#endif

CommandRegistrar reg{
    {"brep", 35,
     [](CLI::App& app) {
       CLI::App* c = app.add_subcommand(
           "brep",
           "Rebuild a B-rep solid from a CAD mesh: segment it (as `cadseg segment`), put each region's face on its "
           "fitted plane, cylinder, cone, sphere or torus, bounded by the region's boundary projected onto its "
           "neighbours' surfaces (edges: exact lines and circles where the points lie on one, else B-splines); "
           "a freeform region (or an analytic one whose face fails) on a B-spline surface fitted to its vertices within "
           "the curve tolerance when it is a height field over its mean plane; regions and faces that cannot be "
           "built are kept as their triangles (faceted, named in the warnings with the reason). A solid where the mesh is closed, else a shell. Writes PREFIX.step (AP214; each face named region_<id>_<type>, "
           "region_<id>_<type>_faceted for a faceted region's triangles, and coloured by type as `cadseg view` "
           "colours types, faceted faces grey) and "
           "PREFIX.roundtrip.txt ('<region> <type>' per triangle: the B-rep face its centroid lies on, for `cadseg eval`) and PREFIX.brep.json: valid (BRepCheck_Analyzer), closed, solids, shells, faces by type (bspline, faceted among them), faceted regions, "
           "edge curve counts, B-rep and mesh volume, mesh->B-rep max/mean distance (mesh vertices to their "
           "region's surface), the largest boundary-vertex shift, area_on_surfaces (share of the mesh area not faceted), "
           "per region its faces, type ('bspline' for a B-spline face, its region_type beside), surface parameters "
           "(a B-spline's poles), max deviation and area, and warnings. Bad input: exit 2, one message, no STEP written");
       addMeshInput(c, g.in);
       c->add_option("-o,--output", g.prefix, "Output prefix (its folder must exist)")->required();
       c->add_option("--curve-tolerance", g.brep.curve_tolerance,
                     "Input units: points within this of a line/circle make that exact edge, else the B-spline "
                     "approximation tolerance (0 = 1e-4 of the bounding-box diagonal)")
           ->capture_default_str()
           ->check(CLI::NonNegativeNumber);
       c->add_option("--projection-iterations", g.brep.projection_iterations,
                     "Gauss-Newton iterations moving boundary vertices onto their surfaces (1..200)")
           ->capture_default_str()
           ->check(CLI::Range(1, 200));
       c->add_option("--projection-damping", g.brep.projection_damping,
                     "Relative damping of that projection, for tangent joins (0..1)")
           ->capture_default_str()
           ->check(CLI::Range(0.0, 1.0));
       c->add_flag("--snap", g.brep.snap,
                   "Snap fitted parameters to design intent: each radius (cylinder, sphere, torus major/minor) and "
                   "cone half-angle to the roundest value (nearest multiple of the coarsest 5, 2.5 or 1 x 10^k step, "
                   "at least 1e-3 of the value) within the precision the mesh carries for it, and cylinders whose "
                   "axes agree within it onto one axis. A region's precision: the fit's residual, the largest "
                   "distance of its vertices to its fitted surface (plus their float32 rounding); for a "
                   "half-angle, that over the region's length along the cone. A snap is kept only where the RMS "
                   "distance of the region's vertices to the snapped surface stays within twice the fit's, and a "
                   "region whose snapped face fails gets its fitted surface back; if the snapped B-rep is not valid "
                   "and the fitted one is, the fitted one is written and the snaps dropped (a warning). Every "
                   "snap is listed in "
                   "PREFIX.brep.json (snaps: region, parameter, before, after, tolerance, axis_of)");
       c->add_flag("--check", g.check,
                   "Read PREFIX.step back with OCCT and record its solids, faces, validity, volume and the faces "
                   "that carry a name and a colour in the JSON (step_readback)");
       c->add_option("--compare-step", g.compare_step,
                     "A source STEP of the same part: its solids, faces, validity and volume go in the JSON "
                     "(source_step), next to step_readback, and the distance from the written B-rep's faces to the "
                     "source's (source_step.brep_to_source: max, mean, p99 over the nodes of an OCCT mesh of "
                     "PREFIX.step at 2e-4 of the diagonal, to the source's OCCT mesh at 2e-5, whose deflection is "
                     "given; points beyond 1% of the diagonal count as far), and the input mesh's own (mesh_to_source: its vertices, "
                     "edge midpoints and centroids against the same source mesh)")
           ->check(CLI::ExistingFile);
       c->add_option("--threads", g.threads, "Worker threads of the segmentation (0 = all cores)")
           ->capture_default_str()
           ->check(CLI::NonNegativeNumber);
       c->add_flag("--quiet", g.quiet, "No summary and no warnings on stdout/stderr, no progress bar");
       addParamOptions(c, g.params);
       return c;
     },
     runBrep}};

}  // namespace
}  // namespace cadseg::cli
