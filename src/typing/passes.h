// Private (src/typing): the typing passes that src/typing/typing.cpp runs in
// order, and the state they hand on. One file per pass (named below).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"
#include "cadseg/typing.h"
#include "typing/region_graph.h"

namespace cadseg::typing {

// What every pass reads.
struct Context {
  const Mesh& m;  // scaled frame
  const Adjacency& adj;
  const FaceMetrics& fm;  // faceMetrics(m)
  const TypingParams& p;
  const Resegment& resegment;  // §4 on a sub-mesh (empty: no re-segmentation)
  const std::vector<uint32_t>* input_face;  // per face: its input index (null: face order)
  uint32_t inputRank(uint32_t f) const { return input_face ? (*input_face)[f] : f; }
  Region type(const std::vector<uint32_t>& faces, const Primitive& hint = {}) const {
    return typeFaces(m, fm, faces, p, hint);
  }
};

// What the passes hand on. Regions are ids 0..size()-1; faces[r] ascending.
struct State {
  std::vector<int32_t>& rof;                 // per face: region id, -1 = none
  const std::vector<Region>& input;          // the regions passed in (type hints)
  std::vector<int32_t> body;                 // per face: its body (bodies.cpp)
  std::vector<int32_t> origin;               // per region: the input region it came from
  std::vector<std::vector<uint32_t>> faces;  // per region
  std::vector<Region> typed;                 // per region
  std::optional<RegionGraph> graph;          // from the merging on
  std::vector<Region> result;                // refit.cpp: the final regions
  std::vector<uint8_t> absorbed;             // per region: joined its root in absorb_tiny.cpp (empty: none)

  int32_t size() const { return int32_t(faces.size()); }
  // Region r gives way to its pieces: the first keeps id r, the others get
  // new ids in order.
  void replaceByPieces(int32_t r, std::vector<std::vector<uint32_t>>& pieces, std::vector<Region>& tp);
};

// bodies.cpp: relabels regions by their connected pieces within one body
// (regions never span two touching bodies); sets body, origin, faces.
void splitBodies(const Context& cx, State& st);
// type_region.cpp: types every region (typeFaces, with its input's hint).
void typeRegions(const Context& cx, State& st);
// resegment.cpp: freeform regions are re-segmented by §4 (cx.resegment).
void resegmentFreeform(const Context& cx, State& st);
// blends.cpp: spheres and tori grown in the regions still freeform.
void growBlends(const Context& cx, State& st);
// tiny.cpp: tiny regions dissolve face by face into neighbours.
void dissolveTiny(const Context& cx, State& st);
// merge_surfaces.cpp: builds st.graph (always) and, with merge on, merges
// same-surface neighbours (row_chains.cpp: torus rows).
void buildGraph(const Context& cx, State& st);
void mergeSurfaces(const Context& cx, State& st);
// facet_chains.cpp: chains of tiny smooth-joined planes become one region.
void chainFacets(const Context& cx, State& st);
// absorb_tiny.cpp: tiny regions with no surface of their own join the
// freeform region beside them.
void absorbTiny(const Context& cx, State& st);
// refit.cpp: merged roots refitted, regions numbered by first face.
void refitAndRenumber(const Context& cx, State& st);
// refit.cpp: the faces typed with surface as hint; where nothing fits, they
// keep surface (its RMS on them) unless it is freeform.
Region typeKeepingSurface(const Context& cx, const std::vector<uint32_t>& faces, const Primitive& surface);
// refit.cpp: final regions (none empty) sorted and numbered by first face, rof relabelled.
void renumberByFirstFace(std::vector<Region>& regions, std::vector<int32_t>& rof);

// split_planes.cpp: final plane regions that faces of several planes, each
// exact to CAD precision, make up are split into those planes.
void splitPlanes(const Context& cx, State& st);
// claim_exact.cpp: final regions exact to CAD precision take the faces of
// inexact neighbours that lie on their surface; renumbers by first face.
void claimExact(const Context& cx, State& st);
// Pieces of one region for the passes above (global face ids, ascending).
using Pieces = std::vector<std::vector<uint32_t>>;
// blends.cpp: the grown spheres and tori of one freeform region, then the
// connected leftovers; empty when nothing grew.
Pieces blendPieces(const Context& cx, const std::vector<uint32_t>& faces);
// resegment.cpp: §4's pieces of one region (resegment on its sub-mesh), then
// its connected leftovers, by first face.
Pieces resegmentPieces(const Mesh& m, const std::vector<uint32_t>& faces, const Resegment& resegment);
// row_chains.cpp: tries the chain of coaxial rows through big and small as
// one torus or sphere (see there); returns whether one merged.
struct RowNeighbours {
  std::map<int32_t, std::vector<int32_t>> of;  // root -> its smooth coaxial row neighbours
};
// row_chains.cpp: the smooth coaxial row pairs among the boundaries.
RowNeighbours rowNeighbours(const Context& cx, const RegionGraph& g, const std::vector<Boundary>& pairs);
// The runs whose union typeFaces did not find a torus or sphere to CAD
// precision, each as its hint's root and its roots with their versions
// (RegionGraph::version): the same run fails again, so later rounds skip it.
struct RowMemo {
  std::set<std::vector<uint64_t>> failed;
};
bool mergeRowChain(const Context& cx, RegionGraph& g, int32_t big, int32_t small, const RowNeighbours& nbr,
                   RowMemo& memo);

}  // namespace cadseg::typing
