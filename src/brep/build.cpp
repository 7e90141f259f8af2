// B-rep export, beyond the paper: the construction of include/cadseg/brep.h
// (projection, edges, faces with faceted fallback, shell or solid, check).
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepGProp.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <ShapeFix_Shell.hxx>
#include <ShapeFix_Solid.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopTools_MapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>

#include "brep/internal.h"
#include "cadseg/error.h"

namespace cadseg {
namespace brep {
namespace {

// Shell(s) from the faces; a solid per closed shell when the mesh is closed.
// Edges are shared by construction; where ShapeFix_Face replaced one (a seam
// split), sewing at sew_tol joins the copies again. *open_shells: shells
// left with free edges; *suspects: the input faces left with free edges after sewing.
TopoDS_Shape assemble(const std::vector<TopoDS_Face>& faces, bool make_solid, double sew_tol, size_t* open_shells,
                      std::vector<TopoDS_Face>* suspects, std::vector<TopoDS_Shape>* images) {
  BRep_Builder b;
  TopoDS_Shell shell;
  b.MakeShell(shell);
  for (const TopoDS_Face& f : faces) b.Add(shell, f);
  TopoDS_Shape joined = shell;
  *open_shells = 0;
  suspects->clear();
  images->assign(faces.begin(), faces.end());
  const EdgeFaces m = edgeFaces(shell);
  if (!facesWithFreeEdges(m).empty()) {
    TopTools_MapOfShape still;
    joined = sewFree(faces, m, sew_tol, images, &still);
    for (size_t i = 0; i < faces.size(); ++i)
      if (still.Contains((*images)[i])) suspects->push_back(faces[i]);
  }
  TopoDS_Shape shells = joined;
  if (joined.ShapeType() == TopAbs_SHELL) {
    ShapeFix_Shell fs(TopoDS::Shell(joined));
    fs.FixFaceOrientation(TopoDS::Shell(joined));
    shells = fs.Shape();
  }
  if (!make_solid) return shells;
  TopoDS_Compound out;
  b.MakeCompound(out);
  for (TopExp_Explorer ex(shells, TopAbs_SHELL); ex.More(); ex.Next()) {
    const TopoDS_Shell s = TopoDS::Shell(ex.Current());
    if (!BRep_Tool::IsClosed(s)) {
      ++*open_shells;
      b.Add(out, s);
      continue;
    }
    BRepBuilderAPI_MakeSolid ms(s);
    ShapeFix_Solid sfs(ms.Solid());
    sfs.Perform();
    b.Add(out, sfs.Solid());
  }
  return out;
}

void facet(int32_t l, const Segmentation& seg, const std::string& why, std::vector<uint8_t>* faceted,
           std::vector<std::string>* warnings) {
  (*faceted)[l] = 1;
  warnings->push_back("region " + std::to_string(l) + " (" + toString(seg.regions[l].type) + ") kept faceted: " + why);
}

}  // namespace

// Rounds until every analytic face builds and, on a closed mesh, every shell
// closes; each round facets at least one more region, so this ends.
TopoDS_Shape construct(const Context& ctx, const Segmentation& seg, std::vector<uint8_t>* faceted, Round* round,
                       std::vector<std::string>* warnings, TopTools_DataMapOfShapeInteger* label_of_face,
                       Construction* build) {
  std::optional<Construction> own;
  if (!build) build = &own.emplace(ctx);
  for (;;) {
    *round = build->update(*faceted);
    for (size_t i = 0; i < round->failed.size(); ++i) facet(round->failed[i], seg, round->why[i], faceted, warnings);
    if (!round->failed.empty()) continue;
    size_t open = 0;
    std::vector<TopoDS_Face> suspects;
    std::vector<TopoDS_Shape> images;
    TopoDS_Shape shape;
    try {
      shape = assemble(round->faces, ctx.topo.closed, 10 * ctx.tol, &open, &suspects, &images);
    } catch (const Standard_Failure& e) {
      throw Error(std::string("brep: OCCT failed to assemble the faces: ") + e.GetMessageString());
    }
    bool more = false;
    if (open && ctx.topo.closed) {
      TopTools_MapOfShape suspect;
      for (const TopoDS_Face& f : suspects) suspect.Add(f);
      for (size_t l = 0; l < round->region_face.size(); ++l)
        if (!round->region_face[l].IsNull() && suspect.Contains(round->region_face[l])) {
          facet(int32_t(l), seg, "its edges stay free after sewing", faceted, warnings);
          more = true;
        }
    }
    if (more) continue;
    if (open) warnings->push_back(std::to_string(open) + " shell(s) of the B-rep not closed (free edges), kept as shells");
    label_of_face->Clear();
    for (size_t i = 0; i < images.size(); ++i) label_of_face->Bind(images[i], round->face_label[i]);
    return shape;
  }
}

// construct() after --snap: a snapped region whose face fails (faceted)
// gets its fitted surface back and the construction is made again without
// that snap, so a snap never costs a region its analytic face. Last, when
// the snapped B-rep is not valid (BRepCheck_Analyzer, *valid) and the one on
// the fitted surfaces is, that one is kept and the snaps dropped (warned).
TopoDS_Shape constructSnapped(const Context& ctx, const Segmentation& seg, const std::vector<Primitive>& fitted,
                              std::vector<Primitive>* prim, std::vector<BrepSnap>* snaps, std::vector<uint8_t>* faceted,
                              Round* round, std::vector<std::string>* warnings,
                              TopTools_DataMapOfShapeInteger* label_of_face, bool* valid) {
  const std::vector<uint8_t> faceted0 = *faceted;
  const std::vector<std::string> warnings0 = *warnings;
  TopoDS_Shape shape;
  for (;;) {
    shape = constructBsplines(ctx, seg, faceted, round, warnings, label_of_face, valid);
    std::vector<uint8_t> undo(prim->size(), 0);
    bool any = false;
    for (const BrepSnap& s : *snaps)
      if ((*faceted)[size_t(s.region)] && !faceted0[size_t(s.region)]) {
        undo[size_t(s.region)] = 1;
        any = true;
      }
    if (!any) break;
    for (size_t l = 0; l < undo.size(); ++l)
      if (undo[l]) (*prim)[l] = fitted[l];
    snaps->erase(std::remove_if(snaps->begin(), snaps->end(), [&](const BrepSnap& s) { return undo[size_t(s.region)]; }),
                 snaps->end());
    *faceted = faceted0;
    *warnings = warnings0;
  }
  if (*valid || snaps->empty()) return shape;
  const std::vector<Primitive> snapped = *prim;
  *prim = fitted;  // ctx.prim is *prim
  std::vector<uint8_t> faceted1 = faceted0;
  Round round1;
  std::vector<std::string> warnings1 = warnings0;
  TopTools_DataMapOfShapeInteger label1;
  bool plain_valid = false;
  const TopoDS_Shape plain = constructBsplines(ctx, seg, &faceted1, &round1, &warnings1, &label1, &plain_valid);
  if (!plain_valid) {
    *prim = snapped;
    return shape;
  }
  *faceted = faceted1;
  *round = round1;
  *warnings = warnings1;
  warnings->push_back("--snap: the B-rep on the snapped surfaces is not valid and the one on the fitted surfaces is: " +
                      std::to_string(snaps->size()) + " snap(s) dropped");
  *label_of_face = label1;
  snaps->clear();
  *valid = true;
  return plain;
}

}  // namespace brep

namespace {

void validate(const Mesh& mesh, const Segmentation& seg, const BrepParams& p) {
  if (seg.region_of_face.size() != mesh.numFaces())
    throw Error("brep: the segmentation has " + std::to_string(seg.region_of_face.size()) + " face labels for a mesh of " +
                std::to_string(mesh.numFaces()) + " triangles; segment this mesh first");
  for (int32_t r : seg.region_of_face)
    if (r >= int32_t(seg.regions.size()))
      throw Error("brep: a face names region " + std::to_string(r) + " of " + std::to_string(seg.regions.size()) +
                  "; the segmentation is inconsistent");
  if (!(p.curve_tolerance >= 0) || !std::isfinite(p.curve_tolerance))
    throw Error("brep: curve_tolerance must be >= 0 (0 = 1e-4 of the bounding-box diagonal)");
  if (p.projection_iterations < 1 || p.projection_iterations > 200)
    throw Error("brep: projection_iterations must be in 1..200");
  if (!(p.projection_damping >= 0 && p.projection_damping <= 1))
    throw Error("brep: projection_damping must be in 0..1");
  if (mesh.numFaces() == 0) throw Error("brep: the mesh has no triangles");
}

// The report of label l (deviations of its mesh vertices: to its surface,
// or their shift for a faceted one); adds to res's totals.
BrepFaceReport regionReport(const Mesh& mesh, const Segmentation& seg, const std::vector<std::vector<uint32_t>>& faces_of,
                            const std::vector<Primitive>& prim, const std::vector<uint8_t>& faceted, const brep::Round& round,
                            size_t l, double area, BrepResult* res, double* dev_sum, size_t* dev_n) {
  const size_t nr = seg.regions.size();
  BrepFaceReport fr;
  fr.region = l < nr ? int32_t(l) : -1;
  fr.type = l < nr ? seg.regions[l].type : SurfaceType::Freeform;
  fr.faceted = faceted[l];
  fr.area = area;
  fr.brep_faces = round.faces_per_region[l];
  fr.surface = faceted[l] ? Primitive{} : prim[l];
  const brep::FreeformFit& bs = round.bspline[l];
  fr.bspline = !faceted[l] && !bs.surf.IsNull();
  if (fr.bspline) {
    fr.surface = Primitive{};
    fr.poles_u = uint32_t(bs.poles_u), fr.poles_v = uint32_t(bs.poles_v);
    res->bspline_faces++;
  }
  std::set<uint32_t> verts;
  for (uint32_t f : faces_of[l]) verts.insert(mesh.triangles[f].begin(), mesh.triangles[f].end());
  for (uint32_t v : verts) {
    // A B-spline face: its fit's largest vertex distance (and mean).
    const double d = faceted[l]   ? norm(round.pos[v] - mesh.positions[v])
                     : fr.bspline ? bs.mean_dev
                                  : distanceTo(prim[l], mesh.positions[v]);
    fr.max_deviation = std::max(fr.max_deviation, fr.bspline ? bs.max_dev : d);
    *dev_sum += d;
    ++*dev_n;
    res->vertex_shift_max = std::max(res->vertex_shift_max, norm(round.pos[v] - mesh.positions[v]));
  }
  res->mesh_to_brep_max = std::max(res->mesh_to_brep_max, fr.max_deviation);
  if (fr.faceted) {
    res->faceted_regions++;
    res->faceted_faces += fr.brep_faces;
  }
  return fr;
}

double meshVolume(const Mesh& m) {
  double v = 0;
  for (size_t f = 0; f < m.numFaces(); ++f) v += dot(m.corner(f, 0), cross(m.corner(f, 1), m.corner(f, 2)));
  return v / 6;
}

}  // namespace

BrepResult buildBrep(const Mesh& mesh, const Segmentation& seg, const BrepParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(mesh, seg, params);
  brep::quietOcct();
  BrepResult res;
  const int32_t nr = int32_t(seg.regions.size());
  const brep::Topology topo = brep::buildTopology(mesh, seg.region_of_face, nr);
  const size_t nl = size_t(nr) + 1;
  std::vector<std::vector<uint32_t>> faces_of(nl);
  for (uint32_t f = 0; f < mesh.numFaces(); ++f) faces_of[topo.label[f]].push_back(f);
  std::vector<double> area_of(nl, 0.0);
  for (size_t l = 0; l < nl; ++l)
    for (uint32_t f : faces_of[l]) area_of[l] += faceArea(mesh, f);
  std::vector<Primitive> prim(nl);
  std::vector<uint8_t> faceted(nl, 1);
  std::vector<uint8_t> freeform(nl, 0);
  for (int32_t r = 0; r < nr; ++r) {
    prim[r] = seg.regions[r].fit;
    faceted[r] = seg.regions[r].type == SurfaceType::Freeform || prim[r].type == SurfaceType::Freeform;
    freeform[r] = faceted[r];
    if (freeform[r]) prim[r] = Primitive{};  // type Freeform: on a B-spline surface or faceted
  }
  const std::vector<Primitive> fitted = prim;
  res.snap = params.snap;
  if (params.snap) res.snaps = brep::snapPrimitives(mesh, faces_of, faceted, &prim);
  res.curve_tolerance = params.curve_tolerance > 0 ? params.curve_tolerance : 1e-4 * bounds(mesh).diagonal();
  // Freeform regions: a B-spline surface within the tolerance the other
  // faces are built to, or faceted (the reason in warnings).
  std::vector<brep::FreeformFit> fits(nl);
  for (int32_t r = 0; r < nr; ++r) {
    if (!freeform[r] || faces_of[r].empty()) continue;
    fits[r] = brep::fitFreeform(mesh, faces_of[r], res.curve_tolerance);
    if (!fits[r].surf.IsNull()) faceted[r] = 0;
    else res.warnings.push_back("region " + std::to_string(r) + " (freeform) kept faceted: " + fits[r].why);
  }
  std::vector<uint8_t> no_bspline(nl, 0);
  const brep::Context ctx{mesh, topo, faces_of, area_of, prim, params, res.curve_tolerance, fits, &no_bspline};
  brep::Round round;
  res.closed = topo.closed;
  if (!topo.closed)
    res.warnings.push_back("the mesh is not closed (border or non-manifold edges): the B-rep is a shell, not a solid");
  auto data = std::make_shared<BrepShapeData>();
  const TopoDS_Shape shape =
      params.snap ? brep::constructSnapped(ctx, seg, fitted, &prim, &res.snaps, &faceted, &round, &res.warnings,
                                           &data->label_of_face, &res.valid)
                  : brep::constructBsplines(ctx, seg, &faceted, &round, &res.warnings, &data->label_of_face, &res.valid);
  if (round.skipped) res.warnings.push_back(std::to_string(round.skipped) + " degenerate triangles left out of faceted faces");
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) res.solids++;
  for (TopExp_Explorer ex(shape, TopAbs_SHELL); ex.More(); ex.Next()) res.shells++;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) res.faces++;
  if (res.solids) {
    GProp_GProps props;
    BRepGProp::VolumeProperties(shape, props);
    res.brep_volume = props.Mass();
  }
  res.mesh_volume = meshVolume(mesh);
  res.edges_line = round.counts.line;
  res.edges_circle = round.counts.circle;
  res.edges_bspline = round.counts.bspline;
  res.edges_polyline = round.counts.polyline;
  // Per region: its surface, faces and the deviation of its mesh vertices.
  double dev_sum = 0;
  size_t dev_n = 0;
  for (size_t l = 0; l < nl; ++l) {
    if (l == size_t(nr) && faces_of[l].empty()) break;
    res.regions.push_back(regionReport(mesh, seg, faces_of, prim, faceted, round, l, area_of[l], &res, &dev_sum, &dev_n));
  }
  res.mesh_to_brep_mean = dev_n ? dev_sum / double(dev_n) : 0;
  if (params.label_triangles) brep::labelTriangles(mesh, topo, round.region_face, prim, res.curve_tolerance, &res.face_of_triangle);
  for (int32_t& l : res.face_of_triangle)
    if (l == nr) l = -1;
  data->shape = shape;
  res.shape = std::move(data);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace cadseg
