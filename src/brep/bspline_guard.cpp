// B-rep export, beyond the paper: B-spline faces never make the B-rep
// worse. A face that fails still leaves its shape healing on the edges it
// shares (pcurves, tolerances, SameParameter), so a B-spline face, or a
// B-spline try that failed, can cost an analytic neighbour its face, where
// without it the neighbour's edges were polylines or untouched. So when an
// analytic region beside a B-spline label was faceted, that label gets no
// B-spline face and the construction goes on without it (each pass drops
// at least one label, so this ends; a pass rebuilds only the faces the drops
// touch). A face that fails in the assembled B-rep has its region faceted
// (labelsOfInvalidFaces, src/brep/repair.cpp) and the construction goes on.
// When the result is not valid while the B-rep without any B-spline face is,
// that one is kept.
#include <BRepCheck_Analyzer.hxx>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

bool isFreeform(const Context& c, size_t l) { return c.prim[l].type == SurfaceType::Freeform; }

// Labels with a B-spline face or try in this construction (faceted0: the
// faceting it started from) that border an analytic label faceted by it.
std::vector<uint32_t> bsplinesBesideFailures(const Context& c, const std::vector<uint8_t>& faceted,
                                             const std::vector<uint8_t>& faceted0, const Round& r) {
  auto tried = [&](int32_t k) {
    if (k < 0 || (*c.no_bspline)[size_t(k)] || faceted0[size_t(k)]) return false;
    if (isFreeform(c, size_t(k))) return true;
    return !r.bspline[size_t(k)].surf.IsNull() || faceted[size_t(k)];  // a fallback face, or a failed try
  };
  auto failed = [&](int32_t l) {
    return l >= 0 && !isFreeform(c, size_t(l)) && faceted[size_t(l)] && !faceted0[size_t(l)];
  };
  std::vector<uint8_t> drop(faceted.size(), 0);
  for (const Chain& ch : c.topo.chains) {
    if (failed(ch.left) && tried(ch.right)) drop[size_t(ch.right)] = 1;
    if (failed(ch.right) && tried(ch.left)) drop[size_t(ch.left)] = 1;
  }
  std::vector<uint32_t> out;
  for (size_t l = 0; l < drop.size(); ++l)
    if (drop[l]) out.push_back(uint32_t(l));
  return out;
}

bool anyBspline(const Round& r, const std::vector<uint8_t>& faceted) {
  for (size_t l = 0; l < r.bspline.size(); ++l)
    if (!faceted[l] && !r.bspline[l].surf.IsNull()) return true;
  return false;
}

TopoDS_Shape guarded(const Context& ctx, const Segmentation& seg, std::vector<uint8_t>* faceted, Round* round,
                     std::vector<std::string>* warnings, TopTools_DataMapOfShapeInteger* label_of_face,
                     Construction* build) {
  std::vector<uint8_t> faceted0 = *faceted;
  const std::vector<std::string> warnings0 = *warnings;
  std::vector<std::string> dropped;
  for (;;) {  // each pass goes on from the last: it rebuilds what the drops touch
    const TopoDS_Shape shape = construct(ctx, seg, faceted, round, warnings, label_of_face, build);
    const std::vector<uint32_t> drop = bsplinesBesideFailures(ctx, *faceted, faceted0, *round);
    if (drop.empty()) {
      warnings->insert(warnings->end(), dropped.begin(), dropped.end());
      return shape;
    }
    for (uint32_t k : drop) {
      (*ctx.no_bspline)[k] = 1;
      build->redo(k);
      if (!isFreeform(ctx, k)) continue;  // an analytic one fails (or not) on its own again, and says why
      faceted0[k] = 1;
      dropped.push_back("region " + std::to_string(k) +
                        " (freeform) kept faceted: its B-spline face was dropped, as an analytic neighbour's face "
                        "failed beside it");
    }
    *faceted = faceted0;
    *warnings = warnings0;
  }
}

// Passes of faceting the regions whose faces fail in the assembled B-rep.
constexpr int kRepairPasses = 3;

}  // namespace

TopoDS_Shape constructBsplines(const Context& ctx, const Segmentation& seg, std::vector<uint8_t>* faceted, Round* round,
                               std::vector<std::string>* warnings, TopTools_DataMapOfShapeInteger* label_of_face,
                               bool* valid) {
  const std::vector<uint8_t> faceted0 = *faceted, no0 = *ctx.no_bspline;
  const std::vector<std::string> warnings0 = *warnings;
  Construction build(ctx);
  TopoDS_Shape shape = guarded(ctx, seg, faceted, round, warnings, label_of_face, &build);
  // A face that checked when it was built can fail in the assembled B-rep
  // (its edges healed by the neighbours built after it, or sewn): its
  // region is faceted and the construction goes on, while that helps.
  for (int pass = 0;; ++pass) {
    const BRepCheck_Analyzer check(shape);
    *valid = check.IsValid();
    if (*valid || pass == kRepairPasses) break;
    const std::vector<uint32_t> bad = labelsOfInvalidFaces(shape, check, *label_of_face, *round, *faceted);
    if (bad.empty()) break;
    for (uint32_t l : bad) {
      (*faceted)[l] = 1;
      warnings->push_back("region " + std::to_string(l) + " (" + toString(seg.regions[l].type) +
                          ") kept faceted: its face fails BRepCheck in the assembled B-rep");
    }
    shape = guarded(ctx, seg, faceted, round, warnings, label_of_face, &build);
  }
  if (*valid || !anyBspline(*round, *faceted)) return shape;
  // Not valid: the construction with no B-spline face, kept if valid.
  std::vector<uint8_t> faceted1 = faceted0;
  for (size_t l = 0; l < faceted1.size(); ++l)
    if (isFreeform(ctx, l)) faceted1[l] = 1;
  const std::vector<uint8_t> no_with = *ctx.no_bspline;
  ctx.no_bspline->assign(no0.size(), 1);
  Round round1;
  std::vector<std::string> warnings1 = warnings0;
  TopTools_DataMapOfShapeInteger label1;
  const TopoDS_Shape plain = construct(ctx, seg, &faceted1, &round1, &warnings1, &label1);
  if (!BRepCheck_Analyzer(plain).IsValid()) {
    *ctx.no_bspline = no_with;
    return shape;
  }
  *faceted = faceted1;
  *round = round1;
  *warnings = warnings1;
  warnings->push_back("the B-rep with B-spline faces is not valid and the one without is: freeform regions kept faceted");
  *label_of_face = label1;
  *valid = true;
  return plain;
}

}  // namespace cadseg::brep
