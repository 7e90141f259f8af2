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
  // typing
  v("typing", "fit_abs_tol", "--fit-abs-tol", p.typing.fit_abs_tol, "typing: absolute RMS tolerance of a primitive fit (scaled mesh)");
  v("typing", "fit_rel_tol", "--fit-rel-tol", p.typing.fit_rel_tol, "typing: RMS tolerance relative to the region's size");
  v("typing", "max_dev_factor", "--fit-max-dev", p.typing.max_dev_factor, "typing: largest deviation allowed, times the tolerance");
  v("typing", "plane_normal_deg", "--plane-normal-deg", p.typing.plane_normal_deg, "typing: a plane's face normals within this many degrees");
  v("typing", "merge_factor", "--merge-factor", p.typing.merge_factor, "typing: same-surface merge tolerance, times the fit tolerance");
  v("typing", "absorb_area", "--absorb-area", p.typing.absorb_area, "typing: freeform fragments below this share of the area are absorbed (0 = off)");
  v("typing", "merge", "--typing-merge", p.typing.merge, "typing: merge adjacent regions on the same surface");
  v("typing", "max_facet_span_deg", "--max-facet-span", p.typing.max_facet_span_deg,
    "typing: a cylinder/cone facet spans at most this angle around the axis (degrees)");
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
  auto* ns = cmd->add_flag("--no-split", po.bound.split.no_split,
                           "Skip §3: Algorithm 1 (§4) on the whole mesh, as the paper's Fig. 10");
  po.entries.push_back({"split", "no_split", ns});
  visitParams(po.bound, [&](const char* s, const char* k, const char* flag, auto& field, const char* help) {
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
