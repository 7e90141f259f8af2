// Beyond the paper: the distance from one STEP part's faces to another's,
// for `cadseg brep --compare-step` (issue 16: the rebuilt B-rep must stay
// within the source mesh's chordal deflection of the source surfaces).
// Points are the nodes of an OCCT mesh of the first part, so they lie on
// its faces (edges and vertices included), or a mesh's vertices, edge
// midpoints and centroids (its own chordal deviation, for comparison); the
// second part is meshed finely and the distance taken to its triangles,
// which are within that mesh's deflection of the true surfaces (reported
// with the result).
#include <algorithm>
#include <cmath>

#include "cadseg/error.h"
#include "cadseg/step.h"
#include "dense/bvh.h"
#include "step/locator.h"

namespace cadseg {

namespace {

void check(const StepDistanceParams& p) {
  for (double x : {p.point_deflection, p.point_angle, p.reference_deflection, p.reference_angle, p.reach})
    if (!(x > 0) || !std::isfinite(x))
      throw Error("stepDistance: deflections, angles and reach must be > 0 (defaults 2e-4, 0.2, 2e-5, 0.1, 0.01)");
}

TessellateResult reference(const std::string& to_path, const StepDistanceParams& p) {
  TessellateParams rp;
  rp.relative = true;
  rp.linear_deflection = p.reference_deflection;
  rp.angular_deflection = p.reference_angle;
  return tessellateStep(to_path, rp);
}

// Distances from pts to ref's triangles, summarised.
StepDistance distances(const std::vector<Vec3>& pts, const TessellateResult& ref, const StepDistanceParams& p) {
  StepDistance out;
  out.reference_deflection = ref.linear_deflection;
  const double reach = p.reach * ref.diagonal;
  const dense::TriangleBvh bvh(ref.mesh);
  std::vector<uint32_t> hits;
  std::vector<double> d;
  d.reserve(pts.size());
  for (const Vec3& q : pts) {
    hits.clear();
    bvh.queryBall(q, reach, hits);
    double best = reach * reach;
    for (uint32_t t : hits)
      best = std::min(best, step_detail::distance2ToTriangle(q, ref.mesh.corner(t, 0), ref.mesh.corner(t, 1),
                                                             ref.mesh.corner(t, 2)));
    const double x = std::sqrt(best);
    out.far += x >= reach;
    d.push_back(x);
  }
  out.points = d.size();
  if (d.empty()) return out;
  double sum = 0;
  for (double x : d) sum += x;
  out.mean = sum / double(d.size());
  std::sort(d.begin(), d.end());
  out.max = d.back();
  out.p99 = d[std::min(d.size() - 1, size_t(0.99 * double(d.size())))];
  return out;
}

// The nodes of an OCCT mesh of from_path, at the points' deflection of the
// reference's diagonal.
std::vector<Vec3> nodes(const std::string& from_path, const TessellateResult& ref, const StepDistanceParams& p) {
  TessellateParams pp;
  pp.linear_deflection = p.point_deflection * ref.diagonal;  // absolute: the same scale for both parts
  pp.angular_deflection = p.point_angle;
  return tessellateStep(from_path, pp).mesh.positions;
}

}  // namespace

StepDistance stepDistance(const std::string& from_path, const std::string& to_path, const StepDistanceParams& p) {
  check(p);
  const TessellateResult ref = reference(to_path, p);
  return distances(nodes(from_path, ref, p), ref, p);
}

SourceComparison compareToSource(const std::string& part_path, const Mesh& mesh, const std::string& source_path,
                                 const StepDistanceParams& p) {
  check(p);
  const TessellateResult ref = reference(source_path, p);
  SourceComparison out;
  out.part = distances(nodes(part_path, ref, p), ref, p);
  std::vector<Vec3> pts = mesh.positions;
  pts.reserve(pts.size() + 4 * mesh.numFaces());
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const Vec3 a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
    pts.insert(pts.end(), {(a + b) / 2.0, (b + c) / 2.0, (c + a) / 2.0, (a + b + c) / 3.0});
  }
  out.mesh = distances(pts, ref, p);
  return out;
}

}  // namespace cadseg
