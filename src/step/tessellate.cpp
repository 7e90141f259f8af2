// STEP -> labelled triangle mesh with Open CASCADE (issue 7; data/README.md
// "How the ground truth was made"). Not part of the paper: this makes the
// ground truth the paper's evaluation needs from any user's own parts.
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "cadseg/error.h"
#include "cadseg/step.h"
#include "face_surface.h"
#include "step/tessellate_internal.h"
#include "mesh/union_find.h"

namespace cadseg {
namespace {

using step_detail::FaceInfo;

// OCCT writes progress and transfer reports to the default messenger's
// console printer; the library must stay silent.
void silenceOcct() {
  static std::once_flag once;
  std::call_once(once, [] { Message::DefaultMessenger()->ChangePrinters().Clear(); });
}

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// Reads the file with the given product mode; a null shape when the
// transfer gives nothing.
TopoDS_Shape readStep(const std::string& path, int product_mode) {
  STEPControl_Reader reader;  // defines the read.step.* statics
  Interface_Static::SetIVal("read.step.product.mode", product_mode);
  const IFSelect_ReturnStatus st = reader.ReadFile(path.c_str());
  if (st != IFSelect_RetDone)
    throw Error("'" + path + "' is not a STEP file Open CASCADE can read (status " + std::to_string(int(st)) +
                "); export the part as STEP AP203/AP214/AP242 and try again");
  reader.TransferRoots();
  return reader.OneShape();
}

int countFaces(const TopoDS_Shape& s) {
  if (s.IsNull()) return 0;
  TopTools_IndexedMapOfShape m;
  TopExp::MapShapes(s, TopAbs_FACE, m);
  return m.Extent();
}

// Bounding box, deflections and OCCT's mesher on the whole shape; fills the
// bbox, diagonal, deflection and status fields of r.
void meshShape(const TopoDS_Shape& shape, const TessellateParams& params, TessellateResult& r) {
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, Standard_False, Standard_False);
  if (box.IsVoid()) throw Error("the shape in '" + r.source + "' has no extent; nothing to mesh");
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  r.bbox_min = {x0, y0, z0};
  r.bbox_max = {x1, y1, z1};
  r.diagonal = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
  if (!(r.diagonal > 0) || !std::isfinite(r.diagonal))
    throw Error("the shape in '" + r.source + "' has a degenerate bounding box; nothing to mesh");

  double defl = 0.001 * r.diagonal;
  if (params.linear_deflection > 0) defl = params.relative ? params.linear_deflection * r.diagonal : params.linear_deflection;
  r.linear_deflection = defl;
  r.angular_deflection = params.angular_deflection;
  r.occt_relative = false;

  IMeshTools_Parameters mp;
  mp.Deflection = defl;
  mp.Angle = params.angular_deflection;
  mp.Relative = Standard_False;
  mp.InParallel = params.in_parallel ? Standard_True : Standard_False;
  BRepMesh_IncrementalMesh mesher(shape, mp);
  r.status_flags = mesher.GetStatusFlags();
}

// The face's surface facts and its triangles (float32 positions, as the STL
// holds them; zero-area triangles skipped), appended to r.mesh / r.brep_face.
std::vector<FaceInfo> collectTriangles(const TopTools_IndexedMapOfShape& faceMap, TessellateResult& r) {
  const int nf = faceMap.Extent();
  std::vector<FaceInfo> info(nf);
  for (int i = 0; i < nf; ++i) {
    const TopoDS_Face& face = TopoDS::Face(faceMap(i + 1));
    try {
      info[i] = step_detail::describeFace(face, r.diagonal);
    } catch (const Standard_Failure&) {
      info[i] = FaceInfo{};  // no usable surface: freeform, never merged
      info[i].occt_type = "GeomAbs_OtherSurface";
    }
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) continue;
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    const gp_Trsf trsf = loc.Transformation();
    const bool moved = !loc.IsIdentity();
    const uint32_t base = uint32_t(r.mesh.positions.size());
    for (int k = 1; k <= tri->NbNodes(); ++k) {
      gp_Pnt p = tri->Node(k);
      if (moved) p.Transform(trsf);
      // What the STL holds: float32.
      r.mesh.positions.push_back({double(float(p.X())), double(float(p.Y())), double(float(p.Z()))});
    }
    for (int k = 1; k <= tri->NbTriangles(); ++k) {
      int n1, n2, n3;
      tri->Triangle(k).Get(n1, n2, n3);
      if (std::min({n1, n2, n3}) < 1 || std::max({n1, n2, n3}) > tri->NbNodes()) {
        ++r.degenerate_skipped;  // never from BRepMesh; guards a foreign triangulation
        continue;
      }
      if (reversed) std::swap(n2, n3);
      const Tri t{base + uint32_t(n1 - 1), base + uint32_t(n2 - 1), base + uint32_t(n3 - 1)};
      const Vec3& a = r.mesh.positions[t[0]];
      const Vec3 c = cross(r.mesh.positions[t[1]] - a, r.mesh.positions[t[2]] - a);
      const double area2 = norm(c);
      if (!(area2 > 0)) {
        ++r.degenerate_skipped;
        continue;
      }
      r.mesh.triangles.push_back(t);
      r.brep_face.push_back(uint32_t(i));
      info[i].mesh_area += 0.5 * area2;
      ++info[i].triangles;
    }
  }
  return info;
}

// Unites adjacent faces on the same analytic surface (within tol).
void mergeFaces(const TopoDS_Shape& shape, const TopTools_IndexedMapOfShape& faceMap,
                const std::vector<FaceInfo>& info, double tol, UnionFind& uf) {
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  for (int e = 1; e <= edgeFaces.Extent(); ++e) {
    std::vector<int> ids;
    for (TopTools_ListOfShape::Iterator it(edgeFaces(e)); it.More(); it.Next()) {
      const int id = faceMap.FindIndex(it.Value()) - 1;
      if (id >= 0 && info[id].triangles > 0 && info[id].type != SurfaceType::Freeform) ids.push_back(id);
    }
    for (size_t a = 0; a < ids.size(); ++a)
      for (size_t b = a + 1; b < ids.size(); ++b)
        if (ids[a] != ids[b] && step_detail::sameSurface(info[ids[a]].prim, info[ids[b]].prim, tol))
          uf.unite(uint32_t(ids[a]), uint32_t(ids[b]));
  }
}

// Segments numbered by first triangle (faces are in order, so by first
// face); per-triangle segment and type; faces whose mesh area is off.
void numberSegments(const std::vector<FaceInfo>& info, UnionFind& uf, TessellateResult& r) {
  const int nf = int(info.size());
  std::vector<int64_t> segOfRoot(nf, -1);
  double totalBrepArea = 0;
  for (const FaceInfo& fi : info) totalBrepArea += fi.brep_area;
  for (int i = 0; i < nf; ++i) {
    const FaceInfo& fi = info[i];
    if (fi.triangles == 0) {
      r.faces_without_triangles.push_back(uint32_t(i));
    } else {
      const uint32_t root = uf.find(uint32_t(i));
      if (segOfRoot[root] < 0) {
        segOfRoot[root] = int64_t(r.segments.size());
        StepSegment s;
        s.id = uint32_t(r.segments.size());
        s.type = fi.type;
        s.occt_type = fi.occt_type;
        s.params = fi.prim;
        r.segments.push_back(std::move(s));
      }
      StepSegment& s = r.segments[size_t(segOfRoot[root])];
      s.faces.push_back(uint32_t(i));
      s.recognized = s.recognized || fi.recognized;
      s.triangles += fi.triangles;
      s.area += fi.mesh_area;
      s.brep_area += fi.brep_area;
    }
    // Faces under 1e-5 of the part's B-rep area are left out (inferred from
    // the shipped ground truth, which lists no such slivers).
    if (fi.brep_area >= 1e-5 * totalBrepArea && std::abs(fi.mesh_area - fi.brep_area) > 0.05 * std::abs(fi.brep_area))
      r.mesh_area_mismatch.push_back({uint32_t(i), fi.mesh_area, fi.brep_area});
  }
  r.segment.resize(r.brep_face.size());
  r.type.resize(r.brep_face.size());
  for (size_t t = 0; t < r.brep_face.size(); ++t) {
    const uint32_t f = r.brep_face[t];
    r.segment[t] = uint32_t(segOfRoot[uf.find(f)]);
    r.type[t] = info[f].type;
  }
}

}  // namespace

namespace step_detail {

// A cylinder's axis point is the foot of the segment's area centroid on
// the axis (the stored location is arbitrary along the axis).
void placeCylinderAxes(TessellateResult& r) {
  std::vector<Vec3> moment(r.segments.size());
  std::vector<double> segArea(r.segments.size(), 0.0);
  for (size_t t = 0; t < r.segment.size(); ++t) {
    const uint32_t s = r.segment[t];
    if (r.segments[s].type != SurfaceType::Cylinder) continue;
    const Vec3 &a = r.mesh.corner(t, 0), &b = r.mesh.corner(t, 1), &c = r.mesh.corner(t, 2);
    const double ar = 0.5 * norm(cross(b - a, c - a));
    moment[s] += ((a + b + c) / 3.0) * ar;
    segArea[s] += ar;
  }
  for (size_t s = 0; s < r.segments.size(); ++s) {
    Primitive& p = r.segments[s].params;
    if (p.type != SurfaceType::Cylinder || !(segArea[s] > 0)) continue;
    const Vec3 centroid = moment[s] / segArea[s];
    p.point = p.point + p.axis * dot(centroid - p.point, p.axis);
  }
}

TessellateResult tessellateShape(const TopoDS_Shape& shape, const TessellateParams& params, TessellateResult r) {
  TopTools_IndexedMapOfShape faceMap, solidMap;
  TopExp::MapShapes(shape, TopAbs_FACE, faceMap);
  TopExp::MapShapes(shape, TopAbs_SOLID, solidMap);
  const int nf = faceMap.Extent();
  r.brep_faces = uint32_t(nf);
  r.solids = uint32_t(solidMap.Extent());
  meshShape(shape, params, r);
  const std::vector<FaceInfo> info = collectTriangles(faceMap, r);
  UnionFind uf(nf);
  mergeFaces(shape, faceMap, info, step_detail::kRelTol * r.diagonal, uf);
  numberSegments(info, uf, r);
  placeCylinderAxes(r);
  return r;
}

TopoDS_Shape readShape(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error("cannot open '" + path + "': no such file");
  if (std::filesystem::file_size(path, ec) == 0) throw Error("'" + path + "' is empty; expected a STEP file");
  silenceOcct();
  // OCCT's STEP settings (Interface_Static) are process-wide.
  static std::mutex readMutex;
  std::lock_guard<std::mutex> lock(readMutex);
  try {
    TopoDS_Shape shape = readStep(path, 1);
    if (countFaces(shape) == 0) shape = readStep(path, 0);
    if (countFaces(shape) == 0)
      throw Error("'" + path + "' holds no B-rep faces (only wireframe, points or assembly structure?); "
                  "nothing to tessellate");
    BRepTools::Clean(shape);
    return shape;
  } catch (const Standard_Failure& e) {
    throw Error("Open CASCADE failed on '" + path + "': " + std::string(e.GetMessageString()) +
                "; the file may be corrupt");
  }
}

}  // namespace step_detail

TessellateResult tessellateStep(const std::string& path, const TessellateParams& params) {
  if (!(params.angular_deflection > 0) || !std::isfinite(params.angular_deflection))
    throw Error("angular deflection must be a positive number of radians (default 0.5)");
  if (std::isnan(params.linear_deflection) || !std::isfinite(params.linear_deflection))
    throw Error("linear deflection must be a finite number (<= 0 for the default, 0.001 of the diagonal)");
  const TopoDS_Shape shape = step_detail::readShape(path);
  TessellateResult r;
  r.source = fileName(path);
  try {
    return step_detail::tessellateShape(shape, params, std::move(r));
  } catch (const Standard_Failure& e) {
    throw Error("Open CASCADE failed on '" + path + "': " + std::string(e.GetMessageString()) +
                "; the file may be corrupt");
  }
}

}  // namespace cadseg
