// Solver-ready outputs of a segmentation (`cadseg segment --format`,
// `cadseg batch --format`, the Python module): each encoder returns the
// file's bytes, so every front end writes the same file (writeFileAtomic).
//
// Common to all: the mesh is the welded mesh that was segmented (input
// units, input face order); seg.region_of_face has one entry per face.
// A region is named `region_<id>_<type>` (regionName); faces in no region
// (-1) form the group `unassigned` where a format needs one. Throws
// cadseg::Error when seg does not belong to the mesh (face counts differ).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cadseg/mesh.h"
#include "cadseg/pipeline.h"

namespace cadseg {

// The formats `--format` accepts; Pred, Json and Ply are what `cadseg
// segment` always writes.
enum class ExportFormat { Pred, Json, Ply, Stl, Msh, ThreeMf };

// Parses a `--format` list: items separated by ',' ("pred", "json", "ply",
// "stl", "msh", "3mf"), in any case, repeated items once. Throws
// cadseg::Error naming an unknown item and the known ones.
std::vector<ExportFormat> parseExportFormats(const std::vector<std::string>& items);
const char* toString(ExportFormat f);
// The file name suffix after PREFIX: ".pred.txt", ".json", ".ply",
// ".regions.stl", ".msh", ".3mf".
const char* exportSuffix(ExportFormat f);

// The surface type code of the PLY `uchar type` property: 0 plane,
// 1 cylinder, 2 cone, 3 sphere, 4 torus, 5 freeform (also for faces in no
// region). Equal to the SurfaceType enumerator's value.
uint8_t surfaceTypeCode(SurfaceType t);

// "region_<id>_<type>" for id >= 0, "unassigned" for -1.
std::string regionName(const Segmentation& seg, int32_t id);

// PREFIX.ply (what `cadseg segment` writes): binary little-endian, float
// x/y/z vertices, per face the vertex list, uchar red/green/blue
// (regionColor of its region), int region (-1: none) and uchar type
// (surfaceTypeCode). The type codes are listed in a header comment.
std::string encodeSegmentPly(const Mesh& mesh, const Segmentation& seg);

// PREFIX.regions.stl: ASCII STL with one `solid region_<id>_<type>` per
// region in ascending id order (its faces in input order), then `solid
// unassigned` when some face is in no region; facet normals computed;
// coordinates printed as the shortest text that reads back to the same
// float64, so triangles can be matched to the input by their corners.
std::string encodeRegionsStl(const Mesh& mesh, const Segmentation& seg);

// PREFIX.msh: Gmsh MSH 4.1 ASCII. $PhysicalNames: one dimension-2 group per
// region, tag = id + 1, name region_<id>_<type> (plus `unassigned`, tag =
// number of regions + 1, when some face is in no region); $Entities: one
// surface per group (same tag) carrying that physical tag; $Nodes: every
// vertex, tag = vertex index + 1, in one block; $Elements: one block of
// 3-node triangles (type 2) per surface, element tag = input face index + 1
// (the input order is recoverable from the tags).
std::string encodeMsh(const Mesh& mesh, const Segmentation& seg);

// PREFIX.3mf: a 3MF package (ZIP, stored) with [Content_Types].xml,
// _rels/.rels and 3D/3dmodel.model: one <basematerials> with a <base
// name="region_<id>_<type>" displaycolor="#RRGGBB"> per region (index = id;
// then `unassigned` when needed) and one mesh object whose triangles carry
// pid/p1 pointing at their region's entry. Units: millimetre (3MF has no
// "unknown"; the coordinates are the input's).
std::string encode3mf(const Mesh& mesh, const Segmentation& seg);

// The bytes of one format; Pred and Json need the report's inputs and are
// not produced here (encodePredictions / encodeReport in cadseg/report.h):
// they throw cadseg::Error.
std::string encodeExport(ExportFormat f, const Mesh& mesh, const Segmentation& seg);

}  // namespace cadseg
