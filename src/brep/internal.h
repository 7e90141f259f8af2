// Internals of the B-rep export (beyond the paper), shared by src/brep/*.cpp.
#pragma once
#include <BRepCheck_Analyzer.hxx>
#include <Geom_Surface.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_MapOfShape.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "cadseg/brep.h"
#include "cadseg/mesh.h"
#include "cadseg/segmentation.h"

namespace cadseg {

struct BrepShapeData {
  TopoDS_Shape shape;
  // Each face of shape (IsSame) -> the index of its region in
  // BrepResult::regions (= its label); faces missing were remade by OCCT's
  // shape healing after the construction.
  TopTools_DataMapOfShapeInteger label_of_face;
};

namespace brep {

// Label of the outside of an open mesh border.
constexpr int32_t kOutside = -2;

// A maximal run of boundary edges with the same region on each side.
// verts[i] -> verts[i+1] is a half-edge of a triangle of `left`; `right` is
// the region across (kOutside on the mesh border). closed: verts.front() ==
// verts.back() and no corner on it.
struct Chain {
  std::vector<uint32_t> verts;
  int32_t left = -1, right = -1;
  bool closed = false;
};

struct Topology {
  std::vector<int32_t> label;       // per face: region id, or the unassigned label
  std::vector<Chain> chains;        // deterministic order
  std::vector<uint8_t> corner;      // per vertex
  std::vector<uint8_t> on_boundary; // per vertex
  // per vertex: the region labels of its faces, ascending
  std::vector<std::vector<int32_t>> labels_at;
  bool closed = true;               // no border or non-manifold edge
  size_t non_manifold_edges = 0;
};

// unassigned: the label given to faces with region -1.
Topology buildTopology(const Mesh& mesh, const std::vector<int32_t>& region_of_face, int32_t unassigned);

// Edges and vertices shared by the faces that use them (src/brep/edges.cpp).
struct EdgeCounts {
  uint32_t line = 0, circle = 0, bspline = 0, polyline = 0;
};
class EdgeBuilder {
 public:
  EdgeBuilder(const std::vector<Vec3>& pos, double tol) : pos_(pos), tol_(tol) {}
  TopoDS_Vertex vertex(uint32_t v);
  // The straight edge a -> b of one mesh edge (shared by both its faces).
  TopoDS_Edge segment(uint32_t a, uint32_t b);
  // The chain's edges, oriented along chain.verts: one curve, or the mesh
  // polyline when `polyline` (or when no curve can be made).
  std::vector<TopoDS_Edge> chainEdges(const Chain& ch, bool polyline);
  // Drops the vertex v and the segments at it (v has moved: they are made
  // again, at its new position, when next asked for).
  void forget(uint32_t v);
  // Drops the segment a - b (no face uses it any more).
  void drop(uint32_t a, uint32_t b);
  // Segments made and not forgotten (the polyline edge count).
  size_t segments() const { return segs_.size(); }
  EdgeCounts counts;

 private:
  bool curveEdge(const Chain& ch, TopoDS_Edge* e);
  const std::vector<Vec3>& pos_;
  double tol_;
  std::map<uint32_t, TopoDS_Vertex> verts_;
  std::map<uint64_t, TopoDS_Edge> segs_;  // key (min, max), stored min -> max
  std::unordered_map<uint32_t, std::vector<uint64_t>> segs_at_;  // vertex -> keys of its segments
};

// Faces (src/brep/faces.cpp). The region's surface in input units, null
// when OCCT has no such surface (freeform, a lemon torus). ref: a point near
// the region, to place the cone's reference circle.
Handle(Geom_Surface) makeSurface(const Primitive& prim, const Vec3& ref);
// Oriented loops of a region: each a list of edges, end to start. chains:
// the ids of the region's chains (left or right), ascending.
std::vector<std::vector<TopoDS_Edge>> regionLoops(const Topology& t, int32_t region, const std::vector<uint32_t>& chains,
                                                  const std::vector<std::vector<TopoDS_Edge>>& chain_edges);
// One face on surf bounded by loops (mesh orientation: the region on the
// left seen from outside); flip: the surface's normal points into the
// solid. Null face and *why set when it cannot be built or checked, or
// when its area is off its triangles' (mesh_area > 0) by more than chords
// explain: above 1.25 or below 0.8 times it.
TopoDS_Face analyticFace(const Handle(Geom_Surface)& surf, const std::vector<std::vector<TopoDS_Edge>>& loops,
                         bool flip, double tol, double mesh_area, std::string* why);
// Whether the surface's normal at the point nearest p agrees with n.
bool normalAgrees(const Handle(Geom_Surface)& surf, const Vec3& p, const Vec3& n);
// A freeform region's B-spline surface (src/brep/bspline.cpp): a bicubic
// height field over the region's mean plane, least squares on its mesh
// vertices, accepted when every vertex is within tol of it. Null surf and
// why set when the region is no height field or no net fits within tol.
struct FreeformFit {
  Handle(Geom_Surface) surf;
  double max_dev = 0, mean_dev = 0;  // vertex distances to the surface (first order)
  int poles_u = 0, poles_v = 0;
  std::string why;
};
FreeformFit fitFreeform(const Mesh& mesh, const std::vector<uint32_t>& faces, double tol);
// One planar face per triangle (vertices from eb). Degenerate triangles (a
// height below 1e-3 of tol) are skipped and counted in *skipped.
std::vector<TopoDS_Face> facetedFaces(const Mesh& mesh, const std::vector<uint32_t>& faces,
                                      const std::vector<Vec3>& pos, double tol, EdgeBuilder& eb, size_t* skipped);

// The construction rounds (src/brep/rounds.cpp). Labels: region ids, then
// the unassigned label.
struct Context {
  const Mesh& mesh;
  const Topology& topo;
  const std::vector<std::vector<uint32_t>>& faces_of;  // per label
  const std::vector<double>& area_of;                  // per label: its triangles' area (faceArea summed)
  const std::vector<Primitive>& prim;                  // per label (Freeform when none)
  const BrepParams& params;
  double tol;
  // per label: the B-spline fit of a freeform label (prim type Freeform,
  // not faceted), made before the rounds; empty fits elsewhere
  const std::vector<FreeformFit>& freeform;
  // per label: 1 = no B-spline face for it (a freeform one then comes in
  // faceted; an analytic one skips the B-spline try); set by
  // constructBsplines between constructions
  std::vector<uint8_t>* no_bspline;
};
struct Round {
  std::vector<Vec3> pos;                 // boundary vertices projected
  std::vector<TopoDS_Face> faces;        // in label order
  std::vector<int32_t> face_label;       // per face: its label
  std::vector<uint32_t> faces_per_region;
  std::vector<int32_t> failed;           // analytic labels whose face failed this round
  std::vector<std::string> why;
  std::vector<TopoDS_Face> region_face;  // per label: the analytic face (null if faceted)
  std::vector<FreeformFit> bspline;      // per label: its B-spline surface's fit (surf null: none)
  EdgeCounts counts;
  size_t skipped = 0;                    // degenerate triangles left out of faceted faces
};
// Builds the round for a faceted set: the first call builds everything;
// later ones re-project the boundary vertices of the labels whose faceted
// flag changed (either way) or that were redone, and rebuild only the chains
// through a moved vertex or beside such a label and the labels using them.
class Construction {
 public:
  explicit Construction(const Context& c);
  const Round& update(const std::vector<uint8_t>& faceted);
  // Label l is made again at the next update on its own surface (not a
  // B-spline fallback), as in a fresh construction.
  void redo(uint32_t l);

 private:
  void project(uint32_t v, const std::vector<uint8_t>& faceted, std::vector<uint32_t>* moved);
  void buildChain(uint32_t i, const std::vector<uint8_t>& faceted);
  void buildLabel(uint32_t l, const std::vector<uint8_t>& faceted);
  void recheckNeighbours(std::vector<uint32_t> rebuilt, const std::vector<uint8_t>& faceted);
  // Removes the pcurves on l's surface from the edges of l's chains.
  void clearPCurves(uint32_t l);
  const Context& c_;
  Round round_;
  EdgeBuilder eb_;
  std::vector<std::vector<uint32_t>> chains_of_, chains_at_;  // per label / per vertex: chain ids
  std::vector<std::vector<TopoDS_Edge>> chain_edges_;
  std::vector<EdgeCounts> chain_kind_;                         // the curve each chain got
  std::vector<Handle(Geom_Surface)> surf_;
  std::vector<uint8_t> flip_, surf_made_, prev_, tried_bspline_;
  std::vector<size_t> skipped_;
  std::vector<std::vector<TopoDS_Face>> faceted_faces_;
  std::vector<const Primitive*> prims_;
  std::vector<uint32_t> redo_;
};

// The rounds until every face builds and, on a closed mesh, every shell
// closes (src/brep/build.cpp).
// build: a construction to go on from (its last faceted set need not be a
// subset of *faceted); null: a fresh one.
TopoDS_Shape construct(const Context& ctx, const Segmentation& seg, std::vector<uint8_t>* faceted, Round* round,
                       std::vector<std::string>* warnings, TopTools_DataMapOfShapeInteger* label_of_face,
                       Construction* build = nullptr);
// construct() made again until no analytic face failed beside a B-spline
// face or try (src/brep/bspline_guard.cpp), so B-spline faces never cost a
// neighbour its face; and, when the B-rep is then not valid while the one
// with no B-spline face is, that one (warned). *valid: BRepCheck_Analyzer.
TopoDS_Shape constructBsplines(const Context& ctx, const Segmentation& seg, std::vector<uint8_t>* faceted, Round* round,
                               std::vector<std::string>* warnings, TopTools_DataMapOfShapeInteger* label_of_face,
                               bool* valid);

// Labels (not faceted) of the faces of shape that fail check (an error of
// their own, or of a wire or edge in their context); a face remade by
// sewing or healing is known by its surface (src/brep/repair.cpp).
std::vector<uint32_t> labelsOfInvalidFaces(const TopoDS_Shape& shape, const BRepCheck_Analyzer& check,
                                           const TopTools_DataMapOfShapeInteger& label_of_face, const Round& round,
                                           const std::vector<uint8_t>& faceted);

// Round trip (src/brep/labels.cpp): per triangle, the label of the B-rep
// face its centroid lies on, among the labels of its corners (a faceted
// label: its own triangle); -1 when none.
void labelTriangles(const Mesh& mesh, const Topology& topo, const std::vector<TopoDS_Face>& region_face,
                    const std::vector<Primitive>& prim, double tol, std::vector<int32_t>* out);

// Sewing where it is needed (src/brep/sew.cpp). Edges -> faces of a shape.
using EdgeFaces = TopTools_IndexedDataMapOfShapeListOfShape;
EdgeFaces edgeFaces(const TopoDS_Shape& s);
// The faces with a free edge (an edge used by one face only; seams are used
// twice by their face), each once.
std::vector<TopoDS_Face> facesWithFreeEdges(const EdgeFaces& m);
// The shapes grouped into shells of faces connected through shared edges
// (union-find over the edges), in the order of their first face.
std::vector<TopoDS_Shell> connectedShells(const std::vector<TopoDS_Shape>& shapes);
// Sews only the faces with a free edge, given their neighbours as the sewing's context so
// that only truly free edges are sewn: the cost follows those faces, not all
// faces (BRepTools_Quilt, which the sewing ends with, is quadratic in the
// faces it is given, and faceted regions give one face per triangle). Every
// other face keeps its edges, shared by construction, with the sewing's
// replacements (merged vertices and edges) applied. m: edges -> faces of all
// faces. *images: per face, its face after the sewing; *still: the images
// still with a free edge. Returns the shell, or a compound of the shells.
TopoDS_Shape sewFree(const std::vector<TopoDS_Face>& faces, const EdgeFaces& m, double sew_tol,
                     std::vector<TopoDS_Shape>* images, TopTools_MapOfShape* still);

// --snap (src/brep/snap.cpp): the analytic labels' parameters snapped to
// design intent within the precision the mesh carries for them (see there),
// prim updated in place; returns the snaps made, in label order after the
// coaxial ones.
std::vector<BrepSnap> snapPrimitives(const Mesh& mesh, const std::vector<std::vector<uint32_t>>& faces_of,
                                     const std::vector<uint8_t>& faceted, std::vector<Primitive>* prim);
// The roundest value within tol of v > 0: the nearest multiple of the
// coarsest step among 5, 2.5 and 1 times a power of ten that is within tol;
// v itself when tol <= 0 or when only a step finer than 1e-3 v would be.
double roundestValue(double v, double tol);

// Clears OCCT's default message printers once (the library stays silent).
void quietOcct();
// Held by every STEP write and read here: OCCT's STEP session settings
// (Interface_Static) are process-wide.
std::mutex& stepMutex();

// Signed distance of p to the analytic surface and its gradient (unit).
double signedDistance(const Primitive& prim, const Vec3& p, Vec3* grad);
// p moved onto all of prims (Gauss-Newton on their intersection).
Vec3 projectOnto(const std::vector<const Primitive*>& prims, const Vec3& p, int iterations, double damping);

}  // namespace brep
}  // namespace cadseg
