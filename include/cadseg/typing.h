// Region typing and clean-up beyond the paper (src/typing): each region is
// fitted as plane, cylinder, cone, sphere or torus when the fit is good,
// otherwise freeform; adjacent regions on the same surface are merged.
//
// All lengths are in the scaled frame of §3 (bounding box's longest edge 1).
// CAD tessellations put their vertices on the exact surface, so a true
// primitive fits to float32 noise and the tolerances can be tight.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"

namespace cadseg {
class ProgressMonitor;  // cadseg/progress.h
}

namespace cadseg {

struct TypingParams {
  // A primitive fits a region when the RMS distance of the region's vertices
  // is at most max(fit_abs_tol, fit_rel_tol x size) and the largest distance
  // at most max_dev_factor times that; size = the diagonal of the region's
  // vertex bounding box.
  double fit_abs_tol = 1e-5;
  // Measured (seg_miou real / synth / genuine): 1e-3 0.924 / 0.938 / 0.991,
  // 3e-4 0.924 / 0.947 / 0.991, 1e-4 0.924 / 0.952 / 0.987: looser lets a
  // plane and its holes' cylinders pass as one wide cylinder.
  double fit_rel_tol = 3e-4;
  double max_dev_factor = 4.0;
  // A plane also needs every face normal within this angle (degrees) of its
  // normal: a one-row strip of a fillet has coplanar vertices but turning
  // normals.
  double plane_normal_deg = 0.5;
  // A region that a curved type fits but whose plane holds its vertices
  // within the tolerance above, with the faces whose normals are off that
  // plane (beyond plane_normal_deg) holding less than this share of its
  // area, is that plane: a plane is every curved type's limit, and at fine
  // densities a plane region keeps a fringe of its fillet's first row,
  // which fails plane_normal_deg and left a cylinder of radius 100x the part
  // fitting as well. 0.5 ("most of the area agrees"): a curved surface
  // spanning more than twice plane_normal_deg has most of its normals off
  // any plane. Unitless, range [0, 1]; 0 disables.
  double plane_fringe_share = 0.5;
  // Adjacent regions merge when every vertex of the smaller lies within
  // merge_factor x tolerance of the larger's primitive (the smaller may be
  // freeform: a fragment of the larger's surface).
  double merge_factor = 2.0;
  bool merge = true;  // false: type only, no merging
  // Same-surface merging repeats over the recomputed region boundaries until
  // a round merges nothing, at most this many rounds (cost bound; 0 = no
  // same-surface merging, facet chains still run). A pair or torus-row run
  // that failed is not tried again until one of its regions changes, so a
  // round costs little more than its boundaries. 16: at ~1M triangles 4
  // rounds stopped with merges pending (bench/README.md, "A fine torus's
  // pieces at ~1M"); on the shared data 4 -> 16 changed 7 models, none lower.
  uint32_t merge_rounds = 16;
  // Chains of smooth coaxial cone neighbours (at least three rows) are tried
  // as one torus or sphere: §4 sees a torus's grid
  // rows as cones (two coaxial circles always lie on a cone, three on a
  // torus). Measured (seg_miou, default parameters otherwise): real 0.9062 ->
  // 0.9068, synth 0.9205 -> 0.9224, genuine unchanged; the §5 fixture's boss
  // fillet becomes one torus (IoU 0.27 -> 1.0).
  bool merge_coaxial_rows = true;
  // ...and only across a boundary whose mean dihedral angle (degrees) is at
  // most this: a torus's rows turn by one chord angle (OCCT: at most 0.5 rad),
  // a countersink's cone meets its hole's cylinder at a crease (45 degrees).
  double row_turn_deg = 30.0;
  // The chain is walked from the merging pair along the profile until each
  // side holds this many pieces, the pair's own included (bounds the work: a
  // torus's rows are seldom more; each run of the chain is tried longest
  // first). 1: the pair alone, so no chain forms.
  uint32_t row_max_chain = 12;
  // A chain run of more faces than this is not tried (cost; the union is
  // refitted as a torus or sphere).
  uint32_t row_max_faces = 20000;
  // Cones and tori are coaxial (one chain) when their axes are within
  // coaxial_deg degrees and the second's axis point lies within coaxial_dist
  // (scaled frame) of the first's axis line. Range: > 0.
  double coaxial_deg = 1.0;
  double coaxial_dist = 1e-3;
  // ...and only when the torus (or sphere) fits the chain's vertices to an
  // RMS of at most max(exact_abs_tol, this times the chain's size): exact up
  // to float noise. The same "exact" tolerance serves blend growing and the
  // own-surface test of the merging.
  double row_fit_rel_tol = 1e-5;
  // Float noise floor of that tolerance (scaled frame: float32 coordinates
  // in the unit box are rounded by about 6e-8).
  double exact_abs_tol = 1e-7;
  // A CAD tessellation's vertices lie on its surface to float noise: a region
  // whose vertices some type fits to an RMS (and largest distance /
  // max_dev_factor) of at most this (scaled frame; 16x float32 rounding, and
  // above a 6-digit ASCII STL's) takes the simplest such type, before the
  // within-fit_rel_tol rule (at fine densities a torus strip fits a cylinder
  // within that, a plane a huge cylinder). A curved type needs minPoints
  // vertices off the region's rims (two rims lie exactly on a cylinder, a cone
  // and a sphere at once). 0 disables.
  double exact_type_tol = 1e-6;
  // Blend growing in freeform regions of at least blend_min_region_faces
  // faces (0 disables): spheres and tori seeded from blend_seed_rings rings
  // around a face, fitted and grown to CAD precision (row_fit_rel_tol), kept
  // with at least blend_min_faces faces; max(blend_max_failures,
  // blend_failure_share x faces) failed seeds in a row end a region's search
  // (bounds the work on a region with no blend in it).
  // Measured (seg_miou; pooled best IoU of GT sphere/torus/freeform
  // segments): real 0.913 -> 0.924 (0.715 -> 0.762), synth 0.924 -> 0.939
  // (0.787 -> 0.851), genuine unchanged; 2 or 4 seed rings do less well.
  uint32_t blend_min_region_faces = 24;
  uint32_t blend_seed_rings = 3;
  uint32_t blend_min_faces = 12;
  uint32_t blend_max_failures = 64;
  double blend_failure_share = 0.125;
  // A seed ring whose face normals' covariance has its smallest eigenvalue at
  // most this times its largest is developable (normals on one Gauss circle:
  // a plane, cylinder or cone strip) and seeds nothing.
  double blend_developable_ratio = 1e-4;
  // The first growth from the seed's fit allows this many times the seed
  // ring's vertex tolerance (the ring is a small part of the blend); the
  // regrowth after the refit uses the grown part's own tolerance.
  double blend_seed_tol_factor = 4.0;
  // Largest sphere radius and torus radii (scaled frame, the part's longest
  // box edge is 1) a blend may have: a huge sphere or torus fits any gentle
  // patch to float noise. A spindle torus's minor radius exceeds its major.
  double blend_max_sphere_radius = 1.0;
  double blend_max_torus_radius = 2.0;
  // Regions of at most this many faces are dissolved face by face into the
  // neighbouring region whose surface holds the face (0 disables). So few
  // faces are planar on any surface (a grid quad): such a region is also
  // never kept apart as lying exactly on its own surface in the merging.
  uint32_t tiny_region_faces = 4;
  // After the merging, what is left of a tiny region that is no evidence of
  // a surface of its own (freeform, sphere or torus, or a plane of one
  // face) joins the freeform region, larger in area, that it shares the
  // longest boundary with (needs tiny_region_faces > 0).
  bool absorb_tiny = true;
  // Last: a plane region that its plane does not fit to CAD precision
  // (exact_type_tol), whose faces fall into pieces of two or more faces each
  // lying on a plane of its own to that precision (neighbours coplanar to
  // max_dev_factor x exact_type_tol), is split into those pieces: planes a
  // tenth of a degree apart pass α_p and the merges' tolerance as one.
  // At most tiny_region_faces lone faces, each joining the piece beside it
  // (more: a gently curved surface with flat quads, left whole). Needs
  // exact_type_tol > 0.
  bool split_planes = true;
  // Last, with split_planes: a cylinder or cone region whose faces fall
  // into exactly two pieces, each on a plane of its own to CAD precision,
  // is those two planes unless a neighbour meets it smoothly (a face beside
  // it turning at most the two planes' angle from it: a blend's facets meet
  // the surfaces beside it at about half their turn, more of the same
  // cylinder continues a facet). Two facets fit a cylinder exactly whatever
  // they are (three parallel lines lie on one), so only that smooth
  // continuation says they are a curve.
  bool split_two_facet_curves = true;
  // Last: a final region whose surface fits it to CAD precision (RMS at most
  // exact_type_tol, every vertex within max_dev_factor x that; more than
  // tiny_region_faces faces; a curved surface determined by its vertices:
  // minPoints deep inside, or twice minPoints in all, or corners covering a
  // quarter turn around a cylinder's or cone's axis) takes, breadth first
  // from its faces, the faces of inexact neighbours in its body whose
  // corners lie that close to its surface, whose normals agree with it
  // (curved_normal_deg; plane_normal_deg for a plane) and whose centroids
  // sag at most twice as deep as its own faces' (a chord flat's corners lie
  // on the cylinder it cuts): at high densities a neighbour fitted only
  // within fit_rel_tol keeps a rim of an exact surface. The exact region
  // keeps its surface; the others that lost faces are refitted. Needs merge
  // and exact_type_tol > 0.
  bool claim_exact = true;
  // Chains of at least facet_chain_min plane regions of at most
  // facet_max_faces faces, joined across boundaries turning less than
  // facet_turn_deg (the paper's α_angle), are one blend region: the planar
  // quads of a coarsely tessellated smooth surface (0 disables).
  // A larger plane region is a facet too when it is a narrow strip (every
  // face has a vertex on its rim: at most two rows wide) whose vertices are off its plane by more than CAD
  // precision (exact_type_tol > 0; exactTolerance): a fine tessellation's
  // chord pieces of a narrow curved band (a chamfer cone six rows wide at
  // 0.019 rad) pass §4's coplanar tests a few columns at a time. Such a
  // strip chains only across a turn of at most twice its own normals'
  // spread (an arc's chord pieces turn by about their span) and with a
  // neighbour of at most facet_strip_area_ratio times the smaller's area
  // (exporters cut an arc into equal strips; a tangent plane is wider).
  uint32_t facet_chain_min = 3;
  uint32_t facet_max_faces = 2;
  double facet_turn_deg = 20.0;
  double facet_strip_area_ratio = 4.0;
  // A cylinder or cone facet spans at most this angle (degrees) around the
  // axis: exporters cap it (OCCT: 0.5 rad). A triangle spanning more is a
  // flat (a chord plane), not part of the curved surface. A corner on the
  // axis (a pointed cone's apex) has no angle around it and is left out.
  double max_facet_span_deg = 40.0;
  // A curved primitive also needs the faces' normals within this mean angle
  // (degrees, area weighted) of its normal at their centroids.
  double curved_normal_deg = 15.0;
  // Regions that fit nothing (freeform) with at least this many faces are
  // re-segmented on their own by §4's Algorithm 1 (the Resegment callback
  // below; none without one); the pieces that fit a primitive are kept (0
  // disables).
  uint32_t split_min_faces = 4;
  // ...by §4 with sparse.recover_drop_failed_span on (the callback's
  // SparseParams): the failed seeds of a finely meshed freeform region
  // would otherwise refit nearly the same span hundreds of times
  // (bench/README.md, "The resegment pass: a failed span seeds no more").
  bool resegment_drop_failed_span = true;
  // ...and a plane piece of that split is kept only when its area exceeds
  // this times the largest neighbouring face of the region (paper §4.3's
  // α_area rule: a blend's grid quads are planar too).
  double plane_area_ratio = 5.0;
  // ...or when at least half its boundary within the region is sharper than
  // this dihedral angle (degrees; the paper's α_angle).
  double plane_sharp_deg = 20.0;
  // ...that share of its boundary length (0..1; "at least half").
  double plane_sharp_share = 0.5;
  // Faces around a non-manifold edge whose angles about it differ by at most
  // this (radians) are coincident (touching bodies of an assembly). Float
  // noise of atan2, not a tuning knob.
  double coincident_rad = 1e-9;
  ProgressMonitor* monitor = nullptr;  // not a parameter: segment() sets it (progress.h)
};

// Re-segments one freeform region on its own with paper §4 (every face
// sparse). src/pipeline.cpp hands it in, so typing calls no stage itself.
// sub: the region's faces as a mesh of their own (sub face i = the region's
// i-th face in ascending id), sub_adj its adjacency. Returns per sub face a
// piece id (-1 = in no piece; ids need not be dense).
using Resegment = std::function<std::vector<int32_t>(const Mesh& sub, const Adjacency& sub_adj)>;

// Wall time (seconds) of one typing pass, in the order the passes ran.
struct TypingPassTime {
  std::string name;
  double seconds = 0;
};

// Refits and types every region (scaled frame), merges same-surface
// neighbours, renumbers regions by first face. region_of_face (per face,
// -1 = none) and regions are replaced. Regions passed in may carry a type
// hint (their `type` and `fit`). Regions never continue across a
// non-manifold edge (touching bodies of an assembly are separate surfaces).
// metrics: faceMetrics(scaled). resegment: §4 for freeform regions (empty:
// none). pass_times (may be null): receives each pass's wall time.
// input_face (may be null: face order): per face, its index in the input
// file, when scaled is in another order (cadseg/canonical.h); it breaks the
// one tie geometry cannot: which copy of exactly coincident bodies a face
// belongs to (the file lists bodies one after another).
void typeAndMergeRegions(const Mesh& scaled, const Adjacency& adj, const FaceMetrics& metrics,
                         std::vector<int32_t>& region_of_face, std::vector<Region>& regions,
                         const TypingParams& params = {}, const Resegment& resegment = {},
                         std::vector<TypingPassTime>* pass_times = nullptr,
                         const std::vector<uint32_t>* input_face = nullptr);

// Types one set of faces: the simplest primitive that fits, or freeform.
// hint: a primitive to try first (type Freeform = none). metrics: faceMetrics(scaled).
Region typeFaces(const Mesh& scaled, const FaceMetrics& metrics, const std::vector<uint32_t>& faces,
                 const TypingParams& params, const Primitive& hint = {});

}  // namespace cadseg
