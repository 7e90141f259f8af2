// Beyond the paper: the list of every PipelineParams field (params.h). The
// help names the paper section, symbol and value where there is one; the
// ranges are what each stage can work with (validate() enforces them).
#include <cmath>
#include <limits>
#include <optional>

#include "cadseg/params.h"

namespace cadseg {

namespace {

using Get = double (*)(const PipelineParams&);
using Set = void (*)(PipelineParams&, double);
struct Field {
  std::string_view section, name;
  Get get;
  Set set;
};

double num(bool b) { return b ? 1 : 0; }
double num(double d) { return d; }
double num(const std::optional<double>& o) { return o ? *o : std::nan(""); }
double num(SplitRule r) { return r == SplitRule::Paper ? 0 : 1; }
double num(CurvatureMethod m) { return m == CurvatureMethod::Exact ? 0 : 1; }
template <class T>
double num(T i) requires std::is_integral_v<T> { return double(i); }

void put(bool& b, double v) { b = v != 0; }
void put(double& d, double v) { d = v; }
void put(std::optional<double>& o, double v) { o = std::isnan(v) ? std::nullopt : std::optional<double>(v); }
void put(SplitRule& r, double v) { r = v == 0 ? SplitRule::Paper : SplitRule::Robust; }
void put(CurvatureMethod& m, double v) { m = v == 0 ? CurvatureMethod::Exact : CurvatureMethod::PaperSphere; }
template <class T>
void put(T& i, double v) requires std::is_integral_v<T> {
  // Saturating: an out-of-range value stays out of range for validate().
  const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
  i = !(v >= lo) ? std::numeric_limits<T>::lowest() : v >= hi ? std::numeric_limits<T>::max() : T(v);
}

#define CADSEG_FIELD(sec, path, key)                                    \
  Field {                                                               \
    sec, key, [](const PipelineParams& p) { return num(p.path); },      \
        [](PipelineParams& p, double v) { put(p.path, v); }             \
  }
#define F(sec, name) CADSEG_FIELD(#sec, sec.name, #name)
#define TOP(name) CADSEG_FIELD("pipeline", name, #name)

constexpr double kCount = 1e9;  // upper bound of face, sample and point counts
constexpr double kRings = 100;  // upper bound of ring counts

struct List {
  std::vector<ParamInfo> v;
  ParamInfo& add(const Field& f, ParamType t, std::string_view flag, std::string_view sym, double lo, double hi,
                 std::string_view unit, std::string_view help) {
    ParamInfo i;
    i.section = f.section, i.name = f.name, i.flag = flag, i.symbol = sym, i.type = t;
    i.min = lo, i.max = hi, i.unit = unit, i.help = help, i.get = f.get, i.set = f.set;
    return v.emplace_back(std::move(i));
  }
  void real(const Field& f, std::string_view flag, std::string_view sym, double lo, double hi, std::string_view unit,
            std::string_view help) {
    add(f, ParamType::Real, flag, sym, lo, hi, unit, help);
  }
  // (0, hi]: a size, tolerance or factor that must be positive.
  void pos(const Field& f, std::string_view flag, std::string_view sym, double hi, std::string_view unit,
           std::string_view help) {
    add(f, ParamType::Real, flag, sym, 0, hi, unit, help).min_open = true;
  }
  void deg(const Field& f, std::string_view flag, std::string_view help, double hi = 180) {
    add(f, ParamType::Real, flag, {}, 0, hi, "degrees", help);
  }
  void count(const Field& f, std::string_view flag, double lo, double hi, std::string_view unit, std::string_view help) {
    add(f, ParamType::Int, flag, {}, lo, hi, unit, help);
  }
  void boolean(const Field& f, std::string_view flag, std::string_view help) {
    add(f, ParamType::Bool, flag, {}, 0, 1, {}, help);
  }
  void choice(const Field& f, std::string_view flag, std::vector<std::string_view> words, std::string_view help) {
    add(f, ParamType::Choice, flag, {}, 0, double(words.size() - 1), {}, help).choices = std::move(words);
  }
  void threads(const Field& f, std::string_view help) {
    add(f, ParamType::Int, {}, {}, 0, 65536, "threads", help).in_files = false;
  }
};

void splitParams(List& l) {
  l.choice(F(split, rule), "--split-rule", {"paper", "robust"},
           "§3 dividing rule: robust (default, cadseg) or paper (agglomerative clustering exactly as §3)");
  l.add(F(split, log_m_threshold), ParamType::OptionalReal, "--split-log-m", {}, std::numeric_limits<double>::lowest(),
        std::numeric_limits<double>::max(), {},
        "§3 manual dividing line (paper Fig. 9): natural log of m in the scaled mesh; faces below it are dense "
        "(none = the rule decides; a value replaces the rule's line only, the robust rule's flat and doubly-curved "
        "tests still apply)");
  l.boolean(F(split, no_split), "--no-split", "Skip §3: Algorithm 1 (§4) on the whole mesh, as the paper's Fig. 10");
  l.choice(F(curvature, method), "--curvature-method", {"exact", "paper"},
           "§5.1 A_in: exact (default: solid angle of the clipped mesh) or paper (80 spherical triangles refined)");
  l.real(F(split, tiny_area), "--tiny-area", {}, 0, 1, "scaled area",
         "§3: faces with area below this (scaled mesh, bounding box longest edge 1) stay out of the clustering "
         "(paper 1e-5)");
  l.boolean(F(split, tiny_by_neighbours), "--tiny-by-neighbours",
            "§3: left-out faces take their neighbours' side instead of their own log m's");
  l.deg(F(split, flat_deg), "--flat-deg",
        "§3, robust rule: faces whose neighbourhood normals all lie within this angle are planes, sparse, and the "
        "line is drawn among the others (0 = off)");
  l.count(F(split, flat_rings), {}, 1, kRings, "rings", "§3, robust rule: the flat test's neighbourhood in edge rings");
  l.deg(F(split, flat_smooth_deg), {},
        "§3, robust rule: the flat test's neighbourhood stops at edges with a dihedral angle of at least this");
  l.real(F(split, doubly_curved_ratio), "--doubly-curved", {}, 0, 1, {},
         "§3, robust rule: a curved face above the line is dense when its neighbours' normals there are off one "
         "Gauss circle: smallest over middle eigenvalue of their covariance above this (0 = off)");
  l.count(F(split, doubly_curved_rings), {}, 1, kRings, "rings",
          "§3, robust rule: the doubly-curved test's neighbourhood in edge rings");
  l.deg(F(split, doubly_curved_min_deg), {},
        "§3, robust rule: the doubly-curved test also needs the normals' RMS distance from their best circle's "
        "plane above this");
  l.deg(F(split, doubly_curved_smooth_deg), {},
        "§3, robust rule: the doubly-curved test's neighbourhood stops at edges with a dihedral angle of at least "
        "this");
  l.count(F(split, doubly_curved_plane_faces), {}, 0, kCount, "faces",
          "§3, robust rule: a face connected to at least this many faces (itself included) within "
          "doubly_curved_plane_deg of its normal is a plane facet and skips the doubly-curved test (0 = off)");
  l.deg(F(split, doubly_curved_plane_deg), {}, "§3, robust rule: the plane-facet exemption's normal tolerance");
  l.boolean(TOP(canonical_order), {},
            "every stage runs on the faces sorted by geometry and the result is mapped back: the same partition "
            "whatever the input's face, corner and vertex order");
  l.boolean(TOP(doubly_curved_to_dense), {},
            "§3 -> §5: faces the doubly-curved test made dense go to §5 (default: to §4, as their m says)");
}

void sparseParams(List& l) {
  l.real(F(sparse, alpha_p), "--alpha-p", "α_p", 0, 1, {}, "§4.1 α_p: n·n_patch above this joins a planar patch (paper 1 − 1e-5)");
  l.real(F(sparse, needle_ratio), "--needle-ratio", {}, 1, 1e6, {}, "§4.1: needle triangle edge ratio (paper 15)");
  l.deg(F(sparse, merge_angle_deg), "--hough-angle", "§4.2: accumulator normals within this angle merge (paper 1°)");
  l.real(F(sparse, merge_rho), "--hough-rho", "Δρ", 0, 2, {}, "§4.2: accumulator |Δρ| below this merge (paper 0.01)");
  l.count(F(sparse, accept_votes), "--hough-votes", 1, kCount, "samples",
          "§4.2: samples merged into a plane to accept it (paper 1000)");
  l.real(F(sparse, on_plane_dist), "--gauss-dist", {}, 0, 2, "Gauss sphere length",
         "§4.2: Gauss points within this distance lie on the plane (paper 0.035)");
  l.count(F(sparse, min_points), "--hough-min-points", 1, kCount, "points", "§4.2: stop below this many points (paper 6)");
  l.real(F(sparse, great_circle_rho), "--great-circle-rho", "ρ", 0, 1, {},
         "§4.2: |ρ| below this is a great circle (cylinder), else a cone (open in the paper)");
  l.count(F(sparse, max_samples_per_plane), "--hough-max-samples", 1, kCount, "samples",
          "§4.2: sample cap per plane (open in the paper)");
  l.deg(F(sparse, alpha_angle_deg), "--alpha-angle", "§4.3 α_angle (paper 20)");
  l.v.back().symbol = "α_angle";
  l.real(F(sparse, alpha_area), "--alpha-area", "α_area", 0, 1e6, {}, "§4.3 α_area (paper 5)");
  l.real(F(sparse, facet_step_factor), "--facet-step-factor", {}, 0, 10, {},
         "cadseg §4.3: α_angle used is at least this times the mesh's facet step (equal turns along runs of "
         "patches: an exporter's strips of one arc), at most alpha_angle_max_deg (0 = the paper's α_angle alone)");
  l.deg(F(sparse, alpha_angle_max_deg), {}, "cadseg §4.3: facet steps and the α_angle they raise stop at this");
  l.count(F(sparse, seed), "--seed", 0, 9007199254740992.0, {},
          "seed of the randomized Hough transform; same seed, same output (at most 2^53, exact in any JSON reader)");
  l.count(F(sparse, local_rings), {}, 0, kRings, "rings",
          "cadseg §4.2: 2nd and 3rd RHT points come from patches within this many rings of the first (0 = uniform, "
          "the paper)");
  l.count(F(sparse, local_burst), {}, 1, kCount, "samples", "cadseg §4.2: samples per local burst");
  l.count(F(sparse, local_focus), {}, 0, kCount, {}, "cadseg §4.2: repeats of a burst that found a circle");
  l.count(F(sparse, seedless_samples), {}, 1, kCount, "samples", "cadseg §4.2: the sample cap once no burst seed is left");
  l.boolean(F(sparse, refine_plane), {}, "cadseg §4.2: refine an accepted Gauss-sphere plane by least squares");
  l.count(F(sparse, local_max_patches), {}, 1, kCount, "patches", "cadseg §4.2: patches collected around a burst seed");
  l.count(F(sparse, local_max_degree), {}, 0, kCount, "patches",
          "cadseg §4.2: patches with more neighbours are not expanded through");
  l.boolean(F(sparse, paper_leftover_rules), {}, "§4.3: the three rules for patches left alone");
  l.boolean(F(sparse, type_by_fit), {}, "cadseg §4: choose plane/cylinder/cone by 3-D fits rather than |ρ| alone");
  l.real(F(sparse, cone_rms_gain), {}, {}, 0, 10, {}, "cadseg §4: a cone needs RMS below this times the cylinder RMS");
  l.real(F(sparse, min_cone_rho), {}, {}, 0, 1, {}, "cadseg §4: circles with |ρ| below this are no cone");
  l.boolean(F(sparse, verify_curved), {}, "cadseg §4: patches off a curved region's fitted surface leave it");
  l.deg(F(sparse, axis_agree_deg), {}, "cadseg §4: fitted axis within this of the circle normal");
  l.boolean(F(sparse, release_unclaimed), {}, "cadseg §4.2: a circle's points leave sampling only if it claimed them");
  l.boolean(F(sparse, recover_curved), {}, "cadseg §4: recover curved surfaces the transform misses");
  l.count(F(sparse, recover_min_patches), {}, 1, kCount, "patches", "cadseg §4: patches a recovered chain needs");
  l.count(F(sparse, recover_seed_patches), {}, 1, kCount, "patches", "cadseg §4: seed patches for recovery growth");
  l.real(F(sparse, recover_seed_radii), {}, {}, 0, 1000, "radii",
        "cadseg §4: a recovered seed spans this many of its fitted radii along its axis, or its whole chain (0 = off)");
  l.boolean(F(sparse, recover_blends), {},
            "cadseg §4: a seed that fits a cylinder only while short is tried as a sphere or torus");
  l.count(F(sparse, blend_refit_points), {}, 6, kCount, "points",
          "cadseg §4: a growing blend's refits use a stride subsample of at least this many of its vertices");
  l.count(F(sparse, min_fit_vertices), {}, 1, kCount, "vertices", "cadseg §4: vertices a curved fit needs");
  l.boolean(F(sparse, dense_patches), {}, "cadseg §4.1: dense faces form patches of their own");
  l.count(F(sparse, dense_plane_min_faces), {}, 1, kCount, "faces", "cadseg §4.1: faces a dense patch needs to be a plane");
  l.boolean(F(sparse, merge_coplanar), {}, "cadseg §4: adjacent coplanar plane patches merge");
  l.deg(F(sparse, coplanar_angle_deg), {}, "cadseg §4: coplanar merge normal tolerance");
  l.deg(F(sparse, coplanar_facet_deg), {},
        "cadseg §4: planes grow from their largest patch first, face normals within this of it (0 = pairwise chain only)");
  l.real(F(sparse, coplanar_strip_ratio), {}, {}, 1, 1e12, {},
         "cadseg §4: patches further apart than coplanar_facet_deg chain only within this area ratio (strips of one arc)");
  l.boolean(F(sparse, grow_regions), {}, "cadseg §4: regions grow into free faces on their surface");
  l.deg(F(sparse, grow_angle_deg), {}, "cadseg §4: growth normal tolerance");
  l.real(F(sparse, fit_abs_tol), {}, {}, 0, 1, "scaled length", "cadseg §4: on-surface tolerance, absolute (scaled mesh)");
  l.real(F(sparse, fit_rel_tol), {}, {}, 0, 1, {}, "cadseg §4: on-surface tolerance relative to the face or patch size");
  l.real(F(sparse, focus_min_share), {}, {}, 0, 1, {},
         "cadseg §4.2: a burst is repeated when its top point gained this share of it");
  l.pos(F(sparse, focus_gain), {}, {}, 1e6, {}, "cadseg §4.2: ... and this many times the mean gain per triple");
  l.pos(F(sparse, refine_band), {}, {}, 1, "on_plane_dist", "cadseg §4.2: second refinement band, times on_plane_dist");
  l.real(F(sparse, gauss_plane_min_spread), {}, {}, 0, 1, {},
         "cadseg §4: least-squares Gauss plane needs this spread per normal");
  l.count(F(sparse, recover_max_failed), {}, 0, kCount, "seed sets",
          "cadseg §4: failed seed sets before a chain is given up (at least)");
  l.count(F(sparse, recover_failed_share), {}, 1, kCount, {}, "cadseg §4: ... or chain patches divided by this");
  l.real(F(sparse, recover_whole_retry_share), {}, {}, 0, 1, {},
         "cadseg §4: a chain part that failed whole is refitted whole once failed seeds took this share of it (0 = each time)");
  l.boolean(F(sparse, recover_drop_failed_span), {},
            "cadseg §4: a seed grown to span its radii that fits nothing takes all its patches out of seeding");
  l.count(F(sparse, check_rounds), {}, 1, 1000, "fits", "cadseg §4: fits per curved-group check");
  l.pos(F(sparse, keep_share), {}, {}, 1, {}, "cadseg §4: share of a group's patches that must lie on its fit");
  l.pos(F(sparse, type_tol_scale), {}, {}, 1e6, {},
        "cadseg §4: typing tolerance, times fit_rel_tol times the box diagonal");
  l.count(F(sparse, fit_max_points), {}, 8, kCount, "points",
          "cadseg §4: points the cylinder/cone refinement runs on (stride subsample)");
}

void denseParams(List& l) {
  l.pos(F(curvature, beta_r), "--beta-r", "β_r", 100, {}, "§5.1 β_r: sphere radius r = β_r · l_r (paper 1.0–2.0)");
  l.count(F(curvature, refine_depth), "--refine-depth", 0, 8, {},
          "§5.1: refinements of the 80 spherical triangles crossing the surface (paper 3)");
  l.pos(F(meanshift, beta_g), "--beta-g", "β_g", 100, {}, "§5.2 β_g: h_g = β_g · l_m (paper 0.3)");
  l.pos(F(meanshift, beta_c), "--beta-c", "β_c", 1e4, {}, "§5.2 β_c: h_c = β_c / l_m (paper 3–4)");
  l.pos(F(meanshift, tolerance), "--ms-tolerance", {}, 1, {},
        "§5.2: convergence, shift below this fraction of the bandwidths");
  l.count(F(meanshift, max_iterations), "--ms-max-iterations", 1, kCount, "iterations",
          "§5.2: iteration cap per trajectory");
  l.pos(F(meanshift, mode_merge), "--ms-mode-merge", {}, 100, {},
        "§5.2: modes closer than this fraction of the bandwidths coincide");
  l.boolean(F(curvature, lift_centroid), {},
            "cadseg §5.1: evaluate H slightly above the centroid (removes the faceting bias)");
  l.real(F(curvature, max_lift), {}, {}, 0, 0.999999, "r",
         "cadseg §5.1: the largest centroid lift, as a share of the sphere radius r (below 1)");
  l.real(F(curvature, linear_lift), {}, {}, 0, 0.999999, "r",
         "cadseg §5.1: centroid lifts up to this share of r are taken to first order (0 = a second pass for each)");
  l.count(F(curvature, max_ball_faces), {}, 0, kCount, "faces",
          "cadseg §5.1: more triangles than this in a face's sphere shrink its r by sqrt 2 steps (0 = no cap)");
  l.count(F(curvature, sample_min_ball_faces), {}, 0, kCount, "faces",
          "cadseg §5.1: where a sphere holds about more triangles than this, H is computed on a grid of faces "
          "and interpolated where smooth (0 = every face exactly)");
  l.real(F(curvature, sample_spacing), {}, {}, 0.01, 1, "r", "cadseg §5.1: the sampling grid's cell, as a share of r");
  l.real(F(curvature, sample_tolerance), {}, {}, 0, 10, "1/r",
         "cadseg §5.1: the exact samples around a face may differ by this (times 1/r) for it to take their mean");
  l.count(F(curvature, sample_min_group_faces), {}, 0, kCount, "faces",
          "cadseg §5.1: dense groups of fewer faces than this are not sampled (every face exactly)");
  l.count(F(meanshift, max_seeds), {}, 1, kCount, "seeds",
          "cadseg §5.2: above this many points, seeds are 4-D bin means (the cap)");
  l.pos(F(meanshift, seed_cell), {}, {}, 100, "bandwidths", "cadseg §5.2: bin size in bandwidths");
  l.real(F(meanshift, merge_curvature), {}, {}, 0, 100, "h_c",
         "cadseg §5: touching regions whose mean H differ by at most this × h_c merge");
  l.deg(F(meanshift, crease_angle_deg), {}, "cadseg §5: dense groups do not connect across creases sharper than this");
  l.count(F(meanshift, neck_erosion), {}, 0, kRings, "rings", "cadseg §5: regions are cut at necks this many faces wide");
  l.count(F(meanshift, neck_min_core), {}, 1, kCount, "faces", "cadseg §5: faces a region core needs to survive a neck cut");
}

void typingParams(List& l) {
  l.pos(F(typing, fit_abs_tol), "--fit-abs-tol", {}, 1, "scaled length",
        "typing: absolute RMS tolerance of a primitive fit (scaled mesh)");
  l.pos(F(typing, fit_rel_tol), "--fit-rel-tol", {}, 1, {}, "typing: RMS tolerance relative to the region's size");
  l.pos(F(typing, max_dev_factor), "--fit-max-dev", {}, 1e3, {}, "typing: largest deviation allowed, times the tolerance");
  l.deg(F(typing, plane_normal_deg), "--plane-normal-deg", "typing: a plane's face normals within this angle");
  l.real(F(typing, plane_fringe_share), {}, {}, 0, 1, {},
         "typing: a region its plane holds within tolerance, with less than this share of its area facing off that "
         "plane, is that plane, whatever curved type fits (0 = off)");
  l.pos(F(typing, merge_factor), "--merge-factor", {}, 1e3, {},
        "typing: same-surface merge tolerance, times the fit tolerance");
  l.boolean(F(typing, merge), "--typing-merge", "typing: merge adjacent regions on the same surface");
  l.count(F(typing, merge_rounds), {}, 0, 1000, "rounds",
          "typing: same-surface merging rounds at most (each over the recomputed boundaries)");
  l.count(F(typing, row_max_faces), {}, 0, kCount, "faces",
          "typing: a torus-row chain run of more faces than this is not tried");
  l.deg(F(typing, coaxial_deg), {}, "typing: rows are coaxial when their axes are within this angle");
  l.real(F(typing, coaxial_dist), {}, {}, 0, 1, "scaled length",
         "typing: ...and their axis lines within this distance (scaled frame)");
  l.boolean(F(typing, merge_coaxial_rows), "--merge-coaxial-rows",
            "typing: chains of at least three smooth coaxial cone rows that one torus fits exactly become that torus");
  l.deg(F(typing, row_turn_deg), "--row-turn-deg", "typing: coaxial rows merge only across a boundary turning at most this");
  l.count(F(typing, row_max_chain), {}, 1, 1000, "regions",
          "typing: the torus-row chain walk stops when each side of the merging pair holds this many pieces");
  l.real(F(typing, row_fit_rel_tol), {}, {}, 0, 1, {},
         "typing: coaxial rows merge only when the torus fits to this RMS relative to their size");
  l.real(F(typing, exact_abs_tol), {}, {}, 0, 1, "scaled length",
         "typing: float noise floor of the exact-fit tolerance (scaled frame)");
  l.real(F(typing, exact_type_tol), {}, {}, 0, 1, "scaled length",
         "typing: a region takes the simplest type fitting its vertices to this RMS, if any (0 = off)");
  l.count(F(typing, blend_min_region_faces), "--blend-min-region-faces", 0, kCount, "faces",
          "typing: freeform regions with at least this many faces are searched for spheres and tori (0 = off)");
  l.count(F(typing, blend_seed_rings), {}, 1, kRings, "rings", "typing: a blend seed is fitted on this many face rings around it");
  l.count(F(typing, blend_min_faces), {}, 1, kCount, "faces", "typing: a grown sphere or torus is kept with at least this many faces");
  l.count(F(typing, blend_max_failures), {}, 0, kCount, "seeds",
          "typing: failed blend seeds in a row that end a region's search (at least; see blend_failure_share)");
  l.real(F(typing, blend_failure_share), {}, {}, 0, 1, {}, "typing: ...or this share of the region's faces, when more");
  l.real(F(typing, blend_developable_ratio), {}, {}, 0, 1, {},
         "typing: a seed ring whose normal covariance's smallest/largest eigenvalue is at most this is developable");
  l.pos(F(typing, blend_seed_tol_factor), {}, {}, 1e3, {},
        "typing: the first blend growth allows this many times the seed ring's tolerance");
  l.pos(F(typing, blend_max_sphere_radius), {}, {}, 1e6, "scaled length",
        "typing: largest radius of a grown sphere (scaled frame)");
  l.pos(F(typing, blend_max_torus_radius), {}, {}, 1e6, "scaled length",
        "typing: largest major and minor radius of a grown torus (scaled frame)");
  l.count(F(typing, tiny_region_faces), {}, 0, kCount, "faces",
          "typing: regions of at most this many faces are dissolved into neighbours whose surface holds their faces "
          "(0 = off)");
  l.boolean(F(typing, absorb_tiny), {},
            "typing: after the merging, tiny freeform, sphere, torus and one-face plane regions join the larger "
            "freeform region beside them");
  l.boolean(F(typing, split_planes), {},
            "typing: near last, a plane region that falls into pieces each exactly planar (exact_type_tol) but is not "
            "one exact plane is split into them (planes a fraction of a degree apart)");
  l.boolean(F(typing, split_two_facet_curves), {},
            "cadseg typing: a cylinder or cone of exactly two exact planes that no neighbour meets smoothly is those planes");
  l.boolean(F(typing, claim_exact), {},
            "typing: last, a region exact to CAD precision takes the faces of inexact neighbours that lie on its "
            "surface (a hole's rim left in a loosely fitted neighbour at high density)");
  l.count(F(typing, facet_chain_min), "--facet-chain-min", 0, kCount, "regions",
          "typing: chains of at least this many tiny smooth-joined planes become one blend region (0 = off)");
  l.count(F(typing, facet_max_faces), {}, 0, kCount, "faces", "typing: a plane region of at most this many faces counts as a facet");
  l.deg(F(typing, facet_turn_deg), {},
        "typing: facets chain across boundaries turning less than this (the paper's alpha_angle)");
  l.real(F(typing, facet_strip_area_ratio), {}, {}, 1, 1e9, {},
         "typing: a narrow inexact plane strip chains with a neighbour of at most this many times the smaller's area");
  l.deg(F(typing, max_facet_span_deg), "--max-facet-span",
        "typing: a cylinder/cone facet spans at most this angle around the axis", 360);
  l.deg(F(typing, curved_normal_deg), "--curved-normal-deg",
        "typing: a curved fit needs the face normals within this mean angle of its normals");
  l.deg(F(typing, plane_sharp_deg), "--plane-sharp-deg",
        "typing: ...or a plane piece with half its boundary sharper than this");
  l.real(F(typing, plane_sharp_share), {}, {}, 0, 1, {},
         "typing: ...that share of its boundary in the region at least (0..1)");
  l.real(F(typing, coincident_rad), {}, {}, 0, 0.1, "radians",
         "typing: faces about a non-manifold edge within this angle are coincident (float noise)");
  l.count(F(typing, split_min_faces), "--split-min-faces", 0, kCount, "faces",
          "typing: freeform regions with at least this many faces are re-segmented by §4 (0 = off)");
  l.boolean(F(typing, resegment_drop_failed_span), {},
            "typing: that re-segmentation runs §4 with sparse.recover_drop_failed_span on");
  l.real(F(typing, plane_area_ratio), "--plane-area-ratio", {}, 0, 1e6, {},
         "typing: a plane found in that re-segmentation must be this many times larger than its neighbouring faces");
}

std::vector<ParamInfo> build() {
  List l;
  splitParams(l);
  sparseParams(l);
  denseParams(l);
  typingParams(l);
  l.threads(TOP(threads), "worker threads, 0 = all cores (the verbs' --threads); output identical for any count");
  l.threads(F(curvature, threads), "§5.1 worker threads (0 = all cores); pipeline.threads overrides when set");
  l.threads(F(meanshift, threads), "§5.2 worker threads (0 = all cores); pipeline.threads overrides when set");
  return std::move(l.v);
}

}  // namespace

const std::vector<ParamInfo>& paramRegistry() {
  static const std::vector<ParamInfo> list = build();
  return list;
}

}  // namespace cadseg
