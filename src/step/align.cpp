// Aligning a mesh export with its STEP part (beyond the paper; used by
// `cadseg transfer`, which makes §6-style evaluation data from exports).
#include "step/align.h"

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cadseg/error.h"
#include "step/locator.h"
#include "step/tessellate_internal.h"

namespace cadseg::step_detail {
namespace {

// The unit scale mesh/STEP closest to the diagonals' ratio (within 1%), and
// its words; throws when none is.
struct Units {
  double scale;
  const char* words;
};
Units unitScale(double ratio, const std::string& names) {
  static const Units kUnits[] = {{1, "same units"},
                                 {25.4, "STEP in inches, mesh in mm"},
                                 {1 / 25.4, "STEP in mm, mesh in inches"},
                                 {1000, "STEP in m, mesh in mm"},
                                 {1e-3, "STEP in mm, mesh in m"},
                                 {10, "STEP in cm, mesh in mm"},
                                 {0.1, "STEP in mm, mesh in cm"},
                                 {304.8, "STEP in feet, mesh in mm"},
                                 {1 / 304.8, "STEP in mm, mesh in feet"}};
  for (const Units& u : kUnits)
    if (std::abs(std::log(ratio / u.scale)) < 0.01) return u;
  throw Error(fmt::format("{}: the bounding boxes do not match (mesh diagonal / STEP diagonal = {:.6g}, not a unit "
                          "scale): is the mesh an export of this STEP part, whole and unscaled?",
                          names, ratio));
}


// The 24 rotations that permute the axes, identity first.
std::vector<std::array<int, 9>> axisRotations() {
  std::vector<std::array<int, 9>> out;
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      std::array<int, 9> r{};
      for (int row = 0; row < 3; ++row) r[3 * row + p[row]] = (signs >> row & 1) ? -1 : 1;
      const int det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                      r[2] * (r[3] * r[7] - r[4] * r[6]);
      if (det == 1) out.push_back(r);
    }
  return out;
}

Vec3 rotate(const std::array<int, 9>& r, const Vec3& v) {
  return {r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z,
          r[6] * v.x + r[7] * v.y + r[8] * v.z};
}
Vec3 rotateBack(const std::array<int, 9>& r, const Vec3& v) {  // R^T v
  return {r[0] * v.x + r[3] * v.y + r[6] * v.z, r[1] * v.x + r[4] * v.y + r[7] * v.z,
          r[2] * v.x + r[5] * v.y + r[8] * v.z};
}
Vec3 absVec(const Vec3& v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }

}  // namespace

Box shapeBox(const TopoDS_Shape& s) {
  Bnd_Box b;
  BRepBndLib::AddOptimal(s, b, Standard_False, Standard_False);
  if (b.IsVoid()) throw Error("the STEP part has no extent; nothing to transfer");
  double x0, y0, z0, x1, y1, z1;
  b.Get(x0, y0, z0, x1, y1, z1);
  return {{x0, y0, z0}, {x1, y1, z1}};
}

Box meshBox(const Mesh& m) {
  Box b{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (const Tri& t : m.triangles)
    for (uint32_t v : t) {
      const Vec3& p = m.positions[v];
      b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
      b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
    }
  return b;
}

gp_Trsf Alignment::trsf() const {
  gp_Trsf t;
  const auto& r = rotation;
  t.SetValues(scale * r[0], scale * r[1], scale * r[2], translate.x, scale * r[3], scale * r[4], scale * r[5],
              translate.y, scale * r[6], scale * r[7], scale * r[8], translate.z);
  return t;
}

Alignment alignByBox(const Mesh& mesh, const TopoDS_Shape& shape, const std::string& names) {
  const Box sb = shapeBox(shape), mb = meshBox(mesh);
  const Units u = unitScale(mb.diag() / sb.diag(), names);
  Alignment best;
  best.scale = u.scale;
  best.units = u.words;
  // A coarse mesh of the part scores each rotation whose box matches: the
  // mean distance of sampled corners to it (clamped).
  TessellateParams tp;
  tp.linear_deflection = 2e-3 * sb.diag();
  const TessellateResult ref = tessellateShape(shape, tp, TessellateResult{});
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  Locator loc(ref, faces, 1e-4 * sb.diag());
  const double clamp = 0.02 * sb.diag();
  const size_t stride = std::max<size_t>(1, mesh.numVertices() / 500);
  // The first rotation (identity first) whose corners lie on the coarse
  // mesh as closely as it can show (twice its deflection) is taken: a
  // symmetric part fits several, and its own axes are the exporter's most
  // likely. Else the best fit.
  const double good = 2 * tp.linear_deflection;
  double best_score = std::numeric_limits<double>::infinity();
  for (const auto& r : axisRotations()) {
    if (best_score <= good) break;
    const Vec3 ext = absVec(rotate(r, sb.hi - sb.lo)) * u.scale, mext = mb.hi - mb.lo;
    if (norm(ext - mext) > 0.01 * mb.diag()) continue;
    const Vec3 t = mb.centre() - rotate(r, sb.centre()) * u.scale;
    double score = 0;
    size_t n = 0;
    for (size_t v = 0; v < mesh.numVertices(); v += stride, ++n) {
      const auto c = loc.candidates(rotateBack(r, mesh.positions[v] - t) / u.scale, clamp, 0.0);
      score += c.empty() ? clamp : c.front().first;
    }
    score /= double(std::max<size_t>(n, 1));
    if (score < best_score) best_score = score, best.rotation = r, best.translate = t;
  }
  if (!std::isfinite(best_score))
    throw Error(fmt::format("{}: the bounding boxes do not match in any axis order (mesh {:.6g} x {:.6g} x {:.6g}, "
                            "STEP {:.6g} x {:.6g} x {:.6g} in mesh units): is the mesh an export of this STEP part, "
                            "whole?",
                            names, mb.hi.x - mb.lo.x, mb.hi.y - mb.lo.y, mb.hi.z - mb.lo.z,
                            (sb.hi.x - sb.lo.x) * u.scale, (sb.hi.y - sb.lo.y) * u.scale,
                            (sb.hi.z - sb.lo.z) * u.scale));
  return best;
}

// The translation that puts the mesh's corners on the part's surfaces
// (least squares along the surface normals, three Gauss-Newton steps): the
// bounding boxes only align to within the mesh's chordal deviation, since a
// chord does not reach a curved face's extreme. Corners of an export lie on
// its surfaces (to float precision), so they pin the translation down.
Vec3 refineTranslation(const Mesh& mesh, const TopoDS_Shape& shape, double diag) {
  TessellateParams tp;
  tp.linear_deflection = 5e-4 * diag;
  tp.angular_deflection = 0.3;
  const TessellateResult ref = step_detail::tessellateShape(shape, tp, TessellateResult{});
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  Locator loc(ref, faces, 1e-4 * diag);
  const size_t stride = std::max<size_t>(1, mesh.numVertices() / 4000);
  Vec3 delta{};
  for (int iter = 0; iter < 3; ++iter) {
    std::vector<std::pair<double, Vec3>> gaps;  // signed gap along the normal, normal
    for (size_t v = 0; v < mesh.numVertices(); v += stride) {
      const Vec3 p = mesh.positions[v] - delta;
      const auto cand = loc.candidates(p, 0.01 * diag, 0.0);
      Vec3 at, n;
      if (!cand.empty() && loc.foot(cand.front().second, p, &at, &n)) gaps.push_back({dot(n, p - at), n});
    }
    if (gaps.empty()) break;
    // Corners far off every surface (a damaged or different part) do not
    // pull the translation: beyond 5 times the median gap they are left out.
    std::vector<double> mag;
    for (const auto& g : gaps) mag.push_back(std::abs(g.first));
    std::nth_element(mag.begin(), mag.begin() + mag.size() / 2, mag.end());
    const double cutoff = std::max(5 * mag[mag.size() / 2], 1e-7 * diag);
    double A[3][3] = {}, rhs[3] = {};
    for (const auto& [r, n] : gaps) {
      if (std::abs(r) > cutoff) continue;
      const double nn[3] = {n.x, n.y, n.z};
      for (int i = 0; i < 3; ++i) {
        rhs[i] += nn[i] * r;
        for (int j = 0; j < 3; ++j) A[i][j] += nn[i] * nn[j];
      }
    }
    // Solve A step = rhs (Cramer); a direction no normal constrains (an
    // extrusion with no cap) keeps the box's alignment.
    const double tr = A[0][0] + A[1][1] + A[2][2];
    for (int i = 0; i < 3; ++i) A[i][i] += 1e-9 * tr + 1e-300;
    auto det3 = [](const double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double det = det3(A);
    if (!(std::abs(det) > 0)) break;
    double step[3];
    for (int k = 0; k < 3; ++k) {
      double M[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M[i][j] = j == k ? rhs[i] : A[i][j];
      step[k] = det3(M) / det;
    }
    delta = delta + Vec3{step[0], step[1], step[2]};
  }
  return delta;
}

}  // namespace cadseg::step_detail
