// Pipeline parameters <-> JSON <-> command line (see params.h).
#include "params.h"

#include <fstream>
#include <sstream>

#include "cadseg/error.h"

namespace cadseg::cli {

namespace {

// v(section, key, flag, field, help): every parameter once. The help names
// the paper symbol, the unit and the paper's value where there is one.
template <class P, class V>
void visitParams(P& p, V&& v) {
  // §3
  v("split", "tiny_area", "--tiny-area", p.split.tiny_area,
    "§3: faces with area below this (scaled mesh, bounding box longest edge 1) stay out of the clustering (paper 1e-5)");
  v("split", "tiny_by_neighbours", "--tiny-by-neighbours", p.split.tiny_by_neighbours,
    "§3: left-out faces take their neighbours' side instead of their own log m's");
  v("split", "flat_deg", "--flat-deg", p.split.flat_deg,
    "§3, robust rule: faces whose neighbourhood normals all lie within this angle are planes, sparse, and the line is "
    "drawn among the others (degrees; 0 = off)");
  v("split", "flat_rings", nullptr, p.split.flat_rings, "§3, robust rule: the flat test's neighbourhood in edge rings");
  v("split", "flat_smooth_deg", nullptr, p.split.flat_smooth_deg,
    "§3, robust rule: the flat test's neighbourhood stops at edges with a dihedral angle of at least this (degrees)");
  v("split", "doubly_curved_ratio", "--doubly-curved", p.split.doubly_curved_ratio,
    "§3, robust rule: a curved face above the line is dense when its neighbours' normals there are off one Gauss "
    "circle: smallest over middle eigenvalue of their covariance above this (0 = off)");
  v("split", "doubly_curved_rings", nullptr, p.split.doubly_curved_rings,
    "§3, robust rule: the doubly-curved test's neighbourhood in edge rings");
  v("split", "doubly_curved_min_deg", nullptr, p.split.doubly_curved_min_deg,
    "§3, robust rule: the doubly-curved test also needs the normals' RMS distance from their best circle's plane above "
    "this (degrees)");
  v("split", "doubly_curved_smooth_deg", nullptr, p.split.doubly_curved_smooth_deg,
    "§3, robust rule: the doubly-curved test's neighbourhood stops at edges with a dihedral angle of at least this "
    "(degrees)");
  v("split", "doubly_curved_plane_faces", nullptr, p.split.doubly_curved_plane_faces,
    "§3, robust rule: a face connected to at least this many faces (itself included) within doubly_curved_plane_deg "
    "of its normal is a plane facet and skips the doubly-curved test (0 = off)");
  v("split", "doubly_curved_plane_deg", nullptr, p.split.doubly_curved_plane_deg,
    "§3, robust rule: the plane-facet exemption's normal tolerance (degrees)");
  v("pipeline", "doubly_curved_to_dense", nullptr, p.doubly_curved_to_dense,
    "§3 -> §5: faces the doubly-curved test made dense go to §5 (default: to §4, as their m says)");
  // §4
  v("sparse", "alpha_p", "--alpha-p", p.sparse.alpha_p, "§4.1 α_p: n·n_patch above this joins a planar patch (paper 1 − 1e-5)");
  v("sparse", "needle_ratio", "--needle-ratio", p.sparse.needle_ratio, "§4.1: needle triangle edge ratio (paper 15)");
  v("sparse", "merge_angle_deg", "--hough-angle", p.sparse.merge_angle_deg, "§4.2: accumulator normals within this many degrees merge (paper 1°)");
  v("sparse", "merge_rho", "--hough-rho", p.sparse.merge_rho, "§4.2: accumulator |Δρ| below this merge (paper 0.01)");
  v("sparse", "accept_votes", "--hough-votes", p.sparse.accept_votes, "§4.2: samples merged into a plane to accept it (paper 1000)");
  v("sparse", "on_plane_dist", "--gauss-dist", p.sparse.on_plane_dist, "§4.2: Gauss points within this distance lie on the plane (paper 0.035)");
  v("sparse", "min_points", "--hough-min-points", p.sparse.min_points, "§4.2: stop below this many points (paper 6)");
  v("sparse", "great_circle_rho", "--great-circle-rho", p.sparse.great_circle_rho, "§4.2: |ρ| below this is a great circle (cylinder), else a cone (open in the paper)");
  v("sparse", "max_samples_per_plane", "--hough-max-samples", p.sparse.max_samples_per_plane, "§4.2: sample cap per plane (open in the paper)");
  v("sparse", "alpha_angle_deg", "--alpha-angle", p.sparse.alpha_angle_deg, "§4.3 α_angle, degrees (paper 20)");
  v("sparse", "alpha_area", "--alpha-area", p.sparse.alpha_area, "§4.3 α_area (paper 5)");
  v("sparse", "seed", "--seed", p.sparse.seed, "seed of the randomized Hough transform; same seed, same output");
  // §5
  v("curvature", "beta_r", "--beta-r", p.curvature.beta_r, "§5.1 β_r: sphere radius r = β_r · l_r (paper 1.0–2.0)");
  v("curvature", "refine_depth", "--refine-depth", p.curvature.refine_depth, "§5.1: refinements of the 80 spherical triangles crossing the surface (paper 3)");
  v("meanshift", "beta_g", "--beta-g", p.meanshift.beta_g, "§5.2 β_g: h_g = β_g · l_m (paper 0.3)");
  v("meanshift", "beta_c", "--beta-c", p.meanshift.beta_c, "§5.2 β_c: h_c = β_c / l_m (paper 3–4)");
  v("meanshift", "tolerance", "--ms-tolerance", p.meanshift.tolerance, "§5.2: convergence, shift below this fraction of the bandwidths");
  v("meanshift", "max_iterations", "--ms-max-iterations", p.meanshift.max_iterations, "§5.2: iteration cap per trajectory");
  v("meanshift", "mode_merge", "--ms-mode-merge", p.meanshift.mode_merge, "§5.2: modes closer than this fraction of the bandwidths coincide");
  // beyond the paper: in --params files and `cadseg params` only
  v("sparse", "local_rings", nullptr, p.sparse.local_rings, "cadseg §4.2: 2nd and 3rd RHT points come from patches within this many rings of the first (0 = uniform, the paper)");
  v("sparse", "local_burst", nullptr, p.sparse.local_burst, "cadseg §4.2: samples per local burst");
  v("sparse", "local_focus", nullptr, p.sparse.local_focus, "cadseg §4.2: repeats of a burst that found a circle");
  v("sparse", "seedless_samples", nullptr, p.sparse.seedless_samples, "cadseg §4.2: the sample cap once no burst seed is left");
  v("sparse", "refine_plane", nullptr, p.sparse.refine_plane, "cadseg §4.2: refine an accepted Gauss-sphere plane by least squares");
  v("sparse", "local_max_patches", nullptr, p.sparse.local_max_patches, "cadseg §4.2: patches collected around a burst seed");
  v("sparse", "local_max_degree", nullptr, p.sparse.local_max_degree, "cadseg §4.2: patches with more neighbours are not expanded through");
  v("sparse", "paper_leftover_rules", nullptr, p.sparse.paper_leftover_rules, "§4.3: the three rules for patches left alone");
  v("sparse", "type_by_fit", nullptr, p.sparse.type_by_fit, "cadseg §4: choose plane/cylinder/cone by 3-D fits rather than |ρ| alone");
  v("sparse", "cone_rms_gain", nullptr, p.sparse.cone_rms_gain, "cadseg §4: a cone needs RMS below this times the cylinder RMS");
  v("sparse", "min_cone_rho", nullptr, p.sparse.min_cone_rho, "cadseg §4: circles with |ρ| below this are no cone");
  v("sparse", "verify_curved", nullptr, p.sparse.verify_curved, "cadseg §4: patches off a curved region's fitted surface leave it");
  v("sparse", "axis_agree_deg", nullptr, p.sparse.axis_agree_deg, "cadseg §4: fitted axis within this of the circle normal (degrees)");
  v("sparse", "release_unclaimed", nullptr, p.sparse.release_unclaimed, "cadseg §4.2: a circle's points leave sampling only if it claimed them");
  v("sparse", "recover_curved", nullptr, p.sparse.recover_curved, "cadseg §4: recover curved surfaces the transform misses");
  v("sparse", "recover_min_patches", nullptr, p.sparse.recover_min_patches, "cadseg §4: patches a recovered chain needs");
  v("sparse", "recover_seed_patches", nullptr, p.sparse.recover_seed_patches, "cadseg §4: seed patches for recovery growth");
  v("sparse", "min_fit_vertices", nullptr, p.sparse.min_fit_vertices, "cadseg §4: vertices a curved fit needs");
  v("sparse", "dense_patches", nullptr, p.sparse.dense_patches, "cadseg §4.1: dense faces form patches of their own");
  v("sparse", "dense_plane_min_faces", nullptr, p.sparse.dense_plane_min_faces, "cadseg §4.1: faces a dense patch needs to be a plane");
  v("sparse", "merge_coplanar", nullptr, p.sparse.merge_coplanar, "cadseg §4: adjacent coplanar plane patches merge");
  v("sparse", "coplanar_angle_deg", nullptr, p.sparse.coplanar_angle_deg, "cadseg §4: coplanar merge normal tolerance (degrees)");
  v("sparse", "grow_regions", nullptr, p.sparse.grow_regions, "cadseg §4: regions grow into free faces on their surface");
  v("sparse", "grow_angle_deg", nullptr, p.sparse.grow_angle_deg, "cadseg §4: growth normal tolerance (degrees)");
  v("sparse", "fit_abs_tol", nullptr, p.sparse.fit_abs_tol, "cadseg §4: on-surface tolerance, absolute (scaled mesh)");
  v("sparse", "fit_rel_tol", nullptr, p.sparse.fit_rel_tol, "cadseg §4: on-surface tolerance relative to the face or patch size");
  v("sparse", "focus_min_share", nullptr, p.sparse.focus_min_share, "cadseg §4.2: a burst is repeated when its top point gained this share of it");
  v("sparse", "focus_gain", nullptr, p.sparse.focus_gain, "cadseg §4.2: ... and this many times the mean gain per triple");
  v("sparse", "refine_band", nullptr, p.sparse.refine_band, "cadseg §4.2: second refinement band, times on_plane_dist");
  v("sparse", "gauss_plane_min_spread", nullptr, p.sparse.gauss_plane_min_spread, "cadseg §4: least-squares Gauss plane needs this spread per normal");
  v("sparse", "recover_max_failed", nullptr, p.sparse.recover_max_failed, "cadseg §4: failed seed sets before a chain is given up (at least)");
  v("sparse", "recover_failed_share", nullptr, p.sparse.recover_failed_share, "cadseg §4: ... or chain patches divided by this");
  v("sparse", "check_rounds", nullptr, p.sparse.check_rounds, "cadseg §4: fits per curved-group check");
  v("sparse", "keep_share", nullptr, p.sparse.keep_share, "cadseg §4: share of a group's patches that must lie on its fit");
  v("sparse", "type_tol_scale", nullptr, p.sparse.type_tol_scale, "cadseg §4: typing tolerance, times fit_rel_tol times the box diagonal");
  v("sparse", "fit_max_points", nullptr, p.sparse.fit_max_points, "cadseg §4: points the cylinder/cone refinement runs on (stride subsample)");
  v("curvature", "lift_centroid", nullptr, p.curvature.lift_centroid, "cadseg §5.1: evaluate H slightly above the centroid (removes the faceting bias)");
  v("meanshift", "max_seeds", nullptr, p.meanshift.max_seeds, "cadseg §5.2: above this many points, seeds are 4-D bin means (the cap)");
  v("meanshift", "seed_cell", nullptr, p.meanshift.seed_cell, "cadseg §5.2: bin size in bandwidths");
  v("meanshift", "merge_curvature", nullptr, p.meanshift.merge_curvature, "cadseg §5: touching regions whose mean H differ by at most this × h_c merge");
  v("meanshift", "crease_angle_deg", nullptr, p.meanshift.crease_angle_deg, "cadseg §5: dense groups do not connect across creases sharper than this (degrees)");
  v("meanshift", "neck_erosion", nullptr, p.meanshift.neck_erosion, "cadseg §5: regions are cut at necks this many faces wide");
  v("meanshift", "neck_min_core", nullptr, p.meanshift.neck_min_core, "cadseg §5: faces a region core needs to survive a neck cut");
  v("meanshift", "relative_bandwidth", nullptr, p.meanshift.relative_bandwidth, "cadseg §5.2: relative curvature bandwidth (0 = the paper's h_c)");
  // typing
  v("typing", "fit_abs_tol", "--fit-abs-tol", p.typing.fit_abs_tol, "typing: absolute RMS tolerance of a primitive fit (scaled mesh)");
  v("typing", "fit_rel_tol", "--fit-rel-tol", p.typing.fit_rel_tol, "typing: RMS tolerance relative to the region's size");
  v("typing", "max_dev_factor", "--fit-max-dev", p.typing.max_dev_factor, "typing: largest deviation allowed, times the tolerance");
  v("typing", "plane_normal_deg", "--plane-normal-deg", p.typing.plane_normal_deg, "typing: a plane's face normals within this many degrees");
  v("typing", "merge_factor", "--merge-factor", p.typing.merge_factor, "typing: same-surface merge tolerance, times the fit tolerance");
  v("typing", "absorb_area", "--absorb-area", p.typing.absorb_area, "typing: freeform fragments below this share of the area are absorbed (0 = off)");
  v("typing", "merge", "--typing-merge", p.typing.merge, "typing: merge adjacent regions on the same surface");
  v("typing", "merge_refit", "--merge-refit", p.typing.merge_refit,
    "typing: merge adjacent curved regions when one primitive fits their union");
  v("typing", "merge_refit_max_faces", "--merge-refit-max-faces", p.typing.merge_refit_max_faces,
    "typing: largest union tried by --merge-refit");
  v("typing", "merge_refit_blends_only", nullptr, p.typing.merge_refit_blends_only,
    "typing: union refits only accept a torus or a sphere");
  v("typing", "merge_coaxial_rows", "--merge-coaxial-rows", p.typing.merge_coaxial_rows,
    "typing: chains of at least three smooth coaxial cone rows that one torus fits exactly become that torus");
  v("typing", "row_turn_deg", "--row-turn-deg", p.typing.row_turn_deg,
    "typing: coaxial rows merge only across a boundary turning at most this (degrees)");
  v("typing", "row_max_chain", nullptr, p.typing.row_max_chain,
    "typing: the torus-row chain walk stops when each side of the merging pair holds this many pieces");
  v("typing", "row_fit_rel_tol", nullptr, p.typing.row_fit_rel_tol,
    "typing: coaxial rows merge only when the torus fits to this RMS relative to their size");
  v("typing", "exact_abs_tol", nullptr, p.typing.exact_abs_tol,
    "typing: float noise floor of the exact-fit tolerance (scaled frame)");
  v("typing", "blend_min_region_faces", "--blend-min-region-faces", p.typing.blend_min_region_faces,
    "typing: freeform regions with at least this many faces are searched for spheres and tori (0 = off)");
  v("typing", "blend_seed_rings", nullptr, p.typing.blend_seed_rings,
    "typing: a blend seed is fitted on this many face rings around it");
  v("typing", "blend_min_faces", nullptr, p.typing.blend_min_faces,
    "typing: a grown sphere or torus is kept with at least this many faces");
  v("typing", "blend_max_failures", nullptr, p.typing.blend_max_failures,
    "typing: failed blend seeds in a row that end a region's search (at least; see blend_failure_share)");
  v("typing", "blend_failure_share", nullptr, p.typing.blend_failure_share,
    "typing: ...or this share of the region's faces, when more");
  v("typing", "blend_developable_ratio", nullptr, p.typing.blend_developable_ratio,
    "typing: a seed ring whose normal covariance's smallest/largest eigenvalue is at most this is developable");
  v("typing", "blend_seed_tol_factor", nullptr, p.typing.blend_seed_tol_factor,
    "typing: the first blend growth allows this many times the seed ring's tolerance");
  v("typing", "blend_max_sphere_radius", nullptr, p.typing.blend_max_sphere_radius,
    "typing: largest radius of a grown sphere (scaled frame)");
  v("typing", "blend_max_torus_radius", nullptr, p.typing.blend_max_torus_radius,
    "typing: largest major and minor radius of a grown torus (scaled frame)");
  v("typing", "tiny_region_faces", nullptr, p.typing.tiny_region_faces,
    "typing: regions of at most this many faces are dissolved into neighbours whose surface holds their faces (0 = off)");
  v("typing", "facet_chain_min", "--facet-chain-min", p.typing.facet_chain_min,
    "typing: chains of at least this many tiny smooth-joined planes become one blend region (0 = off)");
  v("typing", "facet_max_faces", nullptr, p.typing.facet_max_faces,
    "typing: a plane region of at most this many faces counts as a facet");
  v("typing", "facet_curved_max_faces", nullptr, p.typing.facet_curved_max_faces,
    "typing: a cylinder or cone region of at most this many faces counts as a facet too (0 = none)");
  v("typing", "facet_turn_deg", nullptr, p.typing.facet_turn_deg,
    "typing: facets chain across boundaries turning less than this (degrees; the paper's alpha_angle)");
  v("typing", "max_facet_span_deg", "--max-facet-span", p.typing.max_facet_span_deg,
    "typing: a cylinder/cone facet spans at most this angle around the axis (degrees)");
  v("typing", "curved_normal_deg", "--curved-normal-deg", p.typing.curved_normal_deg,
    "typing: a curved fit needs the face normals within this mean angle of its normals (degrees)");
  v("typing", "plane_sharp_deg", "--plane-sharp-deg", p.typing.plane_sharp_deg,
    "typing: ...or a plane piece with half its boundary sharper than this (degrees)");
  v("typing", "split_min_faces", "--split-min-faces", p.typing.split_min_faces,
    "typing: freeform regions with at least this many faces are re-segmented by §4 (0 = off)");
  v("typing", "plane_area_ratio", "--plane-area-ratio", p.typing.plane_area_ratio,
    "typing: a plane found in that re-segmentation must be this many times larger than its neighbouring faces");
}

template <class T>
void put(nlohmann::ordered_json& j, const char* s, const char* k, const T& v) {
  j[s][k] = v;
}

}  // namespace

nlohmann::ordered_json paramsToJson(const PipelineParams& p0) {
  PipelineParams p = p0;
  nlohmann::ordered_json j;
  j["split"]["rule"] = p.split.rule == SplitRule::Paper ? "paper" : "robust";
  j["split"]["log_m_threshold"] = p.split.log_m_threshold ? nlohmann::json(*p.split.log_m_threshold) : nlohmann::json();
  j["split"]["no_split"] = p.split.no_split;
  j["curvature"]["method"] = p.curvature.method == CurvatureMethod::PaperSphere ? "paper" : "exact";
  visitParams(p, [&](const char* s, const char* k, const char*, auto& field, const char*) { put(j, s, k, field); });
  return j;
}

void paramsFromJson(const nlohmann::json& j, PipelineParams& p, const std::string& src) {
  if (!j.is_object()) throw Error(src + ": parameters must be a JSON object of sections (see `cadseg params`)");
  const nlohmann::ordered_json known = paramsToJson(PipelineParams{});
  for (auto& [s, sec] : j.items()) {
    if (!known.contains(s)) throw Error(src + ": unknown parameter section '" + s + "' (see `cadseg params`)");
    if (!sec.is_object()) throw Error(src + ": section '" + s + "' must be an object");
    for (auto& [k, v] : sec.items()) {
      (void)v;
      if (!known[s].contains(k)) throw Error(src + ": unknown parameter '" + s + "." + k + "' (see `cadseg params`)");
    }
  }
  try {
    if (j.contains("split")) {
      const auto& s = j["split"];
      if (s.contains("rule")) {
        const std::string r = s["rule"].get<std::string>();
        if (r == "paper") p.split.rule = SplitRule::Paper;
        else if (r == "robust") p.split.rule = SplitRule::Robust;
        else throw Error(src + ": split.rule must be \"paper\" or \"robust\"");
      }
      if (s.contains("log_m_threshold"))
        p.split.log_m_threshold = s["log_m_threshold"].is_null() ? std::nullopt
                                                                 : std::optional<double>(s["log_m_threshold"].get<double>());
      if (s.contains("no_split")) p.split.no_split = s["no_split"].get<bool>();
    }
    if (j.contains("curvature") && j["curvature"].contains("method")) {
      const std::string mth = j["curvature"]["method"].get<std::string>();
      if (mth == "paper") p.curvature.method = CurvatureMethod::PaperSphere;
      else if (mth == "exact") p.curvature.method = CurvatureMethod::Exact;
      else throw Error(src + ": curvature.method must be \"exact\" or \"paper\"");
    }
    visitParams(p, [&](const char* s, const char* k, const char*, auto& field, const char*) {
      if (j.contains(s) && j[s].contains(k)) field = j[s][k].get<std::decay_t<decltype(field)>>();
    });
  } catch (const nlohmann::json::exception& e) {
    throw Error(src + ": a parameter has the wrong type (" + e.what() + "); see `cadseg params` for the format");
  }
}

void addParamOptions(CLI::App* cmd, ParamOptions& po) {
  cmd->add_option("--params", po.params_file, "JSON file of parameters (format: `cadseg params`); options given here override it")
      ->check(CLI::ExistingFile);
  po.entries.clear();
  auto* rule = cmd->add_option_function<std::string>(
                      "--split-rule",
                      [&po](const std::string& r) { po.bound.split.rule = r == "paper" ? SplitRule::Paper : SplitRule::Robust; },
                      "§3 dividing rule: robust (default, cadseg) or paper (agglomerative clustering exactly as §3)")
                   ->check(CLI::IsMember({"paper", "robust"}));
  po.entries.push_back({"split", "rule", rule});
  auto* logm = cmd->add_option_function<double>(
      "--split-log-m", [&po](double v) { po.bound.split.log_m_threshold = v; },
      "§3 manual dividing line (paper Fig. 9): natural log of m in the scaled mesh; faces below it are dense");
  po.entries.push_back({"split", "log_m_threshold", logm});
  auto* cm = cmd->add_option_function<std::string>(
                    "--curvature-method",
                    [&po](const std::string& v) {
                      po.bound.curvature.method = v == "paper" ? CurvatureMethod::PaperSphere : CurvatureMethod::Exact;
                    },
                    "§5.1 A_in: exact (default: solid angle of the clipped mesh) or paper (80 spherical triangles refined)")
                 ->check(CLI::IsMember({"exact", "paper"}));
  po.entries.push_back({"curvature", "method", cm});
  auto* ns = cmd->add_flag("--no-split", po.bound.split.no_split,
                           "Skip §3: Algorithm 1 (§4) on the whole mesh, as the paper's Fig. 10");
  po.entries.push_back({"split", "no_split", ns});
  visitParams(po.bound, [&](const char* s, const char* k, const char* flag, auto& field, const char* help) {
    if (!flag) return;  // set through --params only
    CLI::Option* o;
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, bool>)
      o = cmd->add_option(flag, field, help)->capture_default_str()->type_name("BOOL");
    else
      o = cmd->add_option(flag, field, help)->capture_default_str();
    po.entries.push_back({s, k, o});
  });
}

PipelineParams resolveParams(const ParamOptions& po) {
  PipelineParams p;
  if (!po.params_file.empty()) {
    std::ifstream in(po.params_file);
    std::stringstream ss;
    ss << in.rdbuf();
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(ss.str());
    } catch (const nlohmann::json::exception& e) {
      throw Error(po.params_file + ": not valid JSON (" + e.what() + ")");
    }
    paramsFromJson(j, p, po.params_file);
  }
  // Options given on the command line win.
  const nlohmann::ordered_json given = paramsToJson(po.bound);
  nlohmann::json over;
  for (const auto& e : po.entries)
    if (e.opt->count() > 0) over[e.section][e.key] = given[e.section][e.key];
  if (!over.is_null()) paramsFromJson(over, p, "command line");
  return p;
}

}  // namespace cadseg::cli
