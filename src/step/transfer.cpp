// `cadseg transfer` (beyond the paper; the evaluation data of §6 from a CAD
// system's own export): each triangle of a mesh gets the B-rep face of the
// STEP part that its centroid lies on, as data/genuine was made.
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <gp_Trsf.hxx>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cadseg/error.h"
#include "cadseg/step.h"
#include "step/align.h"
#include "step/locator.h"
#include "step/tessellate_internal.h"

namespace cadseg {
namespace {

using step_detail::Box;
using step_detail::Locator;
using step_detail::meshBox;
using step_detail::refineTranslation;
using step_detail::shapeBox;

// The reference segment of each B-rep face (UINT32_MAX: a face the
// reference mesh left empty).
std::vector<uint32_t> segmentOfFace(const TessellateResult& ref) {
  std::vector<uint32_t> seg(ref.brep_faces, UINT32_MAX);
  for (size_t t = 0; t < ref.brep_face.size(); ++t) seg[ref.brep_face[t]] = ref.segment[t];
  return seg;
}

struct Labels {
  std::vector<int64_t> face;  // per mesh triangle, reference B-rep face or -1 (far)
  std::vector<double> dist;   // centroid to that face
};

// Labels every triangle; fills the counts of info.
Labels locate(const Mesh& mesh, const TessellateResult& ref, Locator& loc, double max_d, TransferInfo& info) {
  const double slack = 2 * info.ref_linear_deflection + 1e-9 * ref.diagonal;
  const std::vector<uint32_t> seg_of_face = segmentOfFace(ref);
  Labels L{std::vector<int64_t>(mesh.numFaces(), -1), std::vector<double>(mesh.numFaces(), 0.0)};
  for (size_t t = 0; t < mesh.numFaces(); ++t) {
    const Vec3 &a = mesh.corner(t, 0), &b = mesh.corner(t, 1), &c = mesh.corner(t, 2);
    if (!(norm(cross(b - a, c - a)) > 0)) ++info.degenerate_triangles;
    const Vec3 cen = (a + b + c) / 3.0;
    double reach = 2 * max_d + slack;
    auto cand = loc.candidates(cen, reach, slack);
    while (cand.empty() && reach < 0.05 * ref.diagonal) cand = loc.candidates(cen, reach *= 4, slack);
    if (cand.empty()) {
      L.dist[t] = reach;
      continue;
    }
    // Among the faces the centroid projects inside, the one the corners lie
    // on too (a triangle's corners are on its own face's surface; this
    // decides between tangent faces, where the centroid alone cannot).
    double best = std::numeric_limits<double>::infinity(), best_fit = best;
    for (const auto& [d, f] : cand) {
      const double g = loc.onFace(f, cen);
      if (!std::isfinite(g)) continue;
      double fit = g;
      if (cand.size() > 1)
        for (const Vec3* v : {&a, &b, &c}) fit = std::max(fit, loc.toSurface(f, *v));
      if (fit < best_fit) best_fit = fit, best = g, L.face[t] = f;
    }
    if (std::isfinite(best)) {
      ++info.exact_projections;
    } else {  // inside no candidate (a tolerance gap at a trimming edge)
      ++info.ambiguous_triangles;
      best = cand.front().first;
      L.face[t] = cand.front().second;
    }
    L.dist[t] = best;
    // Straddling: an inner point of the triangle (a third of the way from a
    // corner to the centroid) nearest another segment, and not on this face.
    const uint32_t seg = seg_of_face[size_t(L.face[t])];
    for (const Vec3* v : {&a, &b, &c}) {
      const Vec3 q = *v + (cen - *v) * (1.0 / 3.0);
      const auto qc = loc.candidates(q, 2 * max_d + slack, 0.0);
      if (qc.empty() || seg_of_face[qc.front().second] == seg) continue;
      if (!(loc.onFace(uint32_t(L.face[t]), q) <= max_d)) {
        ++info.straddling_triangles;
        break;
      }
    }
  }
  return L;
}

// The mesh's own ground truth: reference segments renumbered by first
// triangle, with the mesh's triangle counts and areas.
TessellateResult compose(const Mesh& mesh, const TessellateResult& ref, const Labels& L) {
  TessellateResult out;
  out.source = ref.source;
  out.mesh = mesh;
  out.brep_faces = ref.brep_faces;
  out.solids = ref.solids;
  out.bbox_min = ref.bbox_min;
  out.bbox_max = ref.bbox_max;
  out.diagonal = ref.diagonal;
  const std::vector<uint32_t> seg_of_face = segmentOfFace(ref);
  std::vector<uint32_t> renum(ref.segments.size(), UINT32_MAX);
  std::vector<uint8_t> face_used(ref.brep_faces, 0);
  for (size_t t = 0; t < mesh.numFaces(); ++t) {
    const uint32_t f = uint32_t(L.face[t]), rs = seg_of_face[f];
    if (renum[rs] == UINT32_MAX) {
      renum[rs] = uint32_t(out.segments.size());
      StepSegment s = ref.segments[rs];
      s.id = renum[rs];
      s.triangles = 0;
      s.area = 0;
      out.segments.push_back(std::move(s));
    }
    StepSegment& s = out.segments[renum[rs]];
    const Vec3 &a = mesh.corner(t, 0), &b = mesh.corner(t, 1), &c = mesh.corner(t, 2);
    ++s.triangles;
    s.area += 0.5 * norm(cross(b - a, c - a));
    out.segment.push_back(renum[rs]);
    out.type.push_back(s.type);
    out.brep_face.push_back(f);
    face_used[f] = 1;
  }
  for (uint32_t f = 0; f < ref.brep_faces; ++f)
    if (!face_used[f]) out.faces_without_triangles.push_back(f);
  step_detail::placeCylinderAxes(out);
  return out;
}

void validate(const TransferParams& p) {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(p.max_centroid_distance) || !positive(p.reference_deflection) || !positive(p.reference_angle))
    throw Error("transfer: --max-distance, --reference-deflection and --reference-angle must be positive numbers");
}

}  // namespace

TessellateResult transferStep(const std::string& step_path, const Mesh& mesh, const std::string& mesh_name,
                              const TransferParams& params) {
  validate(params);
  if (mesh.numFaces() == 0) throw Error("'" + mesh_name + "' has no triangles; nothing to label");
  const std::string step_name = std::filesystem::path(step_path).filename().string();
  const std::string names = "'" + mesh_name + "' vs '" + step_name + "'";
  TopoDS_Shape shape = step_detail::readShape(step_path);
  TransferInfo info;
  info.mesh_source = mesh_name;
  try {
    // Align: mesh = scale * R * STEP + translate (align.h).
    const Box sb = shapeBox(shape), mb = meshBox(mesh);
    const step_detail::Alignment al = step_detail::alignByBox(mesh, shape, names);
    info.scale = al.scale;
    info.units = al.units;
    info.rotation = al.rotation;
    info.translate = al.translate;
    info.step_bbox_min = sb.lo, info.step_bbox_max = sb.hi, info.mesh_bbox_min = mb.lo, info.mesh_bbox_max = mb.hi;
    if (al.scale != 1 || norm(al.translate) > 0 || al.rotation != step_detail::Alignment{}.rotation)
      shape = BRepBuilderAPI_Transform(shape, al.trsf(), true).Shape();
    Box ab = shapeBox(shape);
    const Vec3 fine = refineTranslation(mesh, shape, ab.diag());
    if (norm(fine) > 0) {
      gp_Trsf nudge;
      nudge.SetTranslation(gp_Vec(fine.x, fine.y, fine.z));
      shape = BRepBuilderAPI_Transform(shape, nudge, true).Shape();
      info.translate = info.translate + fine;
      ab = shapeBox(shape);
    }
    info.bbox_mismatch = std::max(norm(ab.lo - mb.lo), norm(ab.hi - mb.hi)) / ab.diag();
    if (info.bbox_mismatch > 0.01)
      throw Error(fmt::format("{}: after aligning ({}) the bounding boxes still differ by {:.3g} of the diagonal: is "
                              "the mesh an export of this part (same version, whole)?",
                              names, info.units, info.bbox_mismatch));
    // The reference mesh, in the mesh's frame.
    TessellateParams tp;
    tp.linear_deflection = params.reference_deflection * ab.diag();
    tp.angular_deflection = params.reference_angle;
    TessellateResult ref;
    ref.source = step_name;
    ref = step_detail::tessellateShape(shape, tp, std::move(ref));
    info.ref_linear_deflection = ref.linear_deflection;
    info.ref_angular_deflection = ref.angular_deflection;
    info.ref_triangles = ref.mesh.numFaces();
    info.ref_status_flags = ref.status_flags;
    info.ref_faces_without_triangles = ref.faces_without_triangles;
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    const double max_d = params.max_centroid_distance * ref.diagonal;
    Locator loc(ref, faces, 1e-4 * ref.diagonal);
    const Labels L = locate(mesh, ref, loc, max_d, info);
    std::vector<double> d = L.dist;
    for (size_t t = 0; t < d.size(); ++t)
      if (L.face[t] < 0 || d[t] > max_d) ++info.far_triangles;
    if (info.far_triangles > 0 || info.straddling_triangles > 0)
      throw Error(fmt::format("{}: {} of {} triangles have a centroid farther than {:.3g} ({:.3g} of the diagonal) "
                              "from every B-rep face (worst {:.3g}) and {} straddle two faces; the mesh is not an "
                              "export of this STEP part as it stands (alignment: {}, scale {}, translation {:.6g} "
                              "{:.6g} {:.6g})",
                              names, info.far_triangles, mesh.numFaces(), max_d, params.max_centroid_distance,
                              *std::max_element(d.begin(), d.end()), info.straddling_triangles, info.units,
                              info.scale, info.translate.x, info.translate.y, info.translate.z));
    std::sort(d.begin(), d.end());
    info.centroid_dist_max = d.back();
    info.centroid_dist_p99 = d[std::min(d.size() - 1, size_t(0.99 * double(d.size())))];
    double sum = 0;
    for (double x : d) sum += x;
    info.centroid_dist_mean = sum / double(d.size());
    TessellateResult out = compose(mesh, ref, L);
    out.transfer = std::move(info);
    return out;
  } catch (const Standard_Failure& e) {
    throw Error("Open CASCADE failed on '" + step_path + "': " + std::string(e.GetMessageString()) +
                "; the file may be corrupt");
  }
}

}  // namespace cadseg
