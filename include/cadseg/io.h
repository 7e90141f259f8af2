// Mesh readers and writers, label files, atomic output.
//
// Readers keep the file's triangle order. STL yields three vertices per
// triangle (unwelded); OBJ, PLY and OFF keep their vertex lists and
// fan-triangulate polygons, recording triangle -> input face. Call weld()
// (weld.h) afterwards. All readers throw cadseg::Error with the file name,
// the facet or line, and what to do.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cadseg/mesh.h"

namespace cadseg {

enum class MeshFormat { Auto, StlBinary, StlAscii, Obj, Ply, Off };
const char* toString(MeshFormat f);

struct ReadOptions {
  MeshFormat format = MeshFormat::Auto;  // Auto: by extension, then content
  uint64_t max_triangles = 100'000'000;  // refuse larger inputs (resource guard)
};

struct ReadResult {
  Mesh mesh;
  std::vector<uint32_t> source_face;  // triangle -> input face (polygon) index
  MeshFormat format = MeshFormat::Auto;
  std::vector<std::string> warnings;
};

ReadResult readMesh(const std::string& path, const ReadOptions& opt = {});
// Same, from memory; name is used in messages and (with Auto) for the
// extension. Used by the fuzzers and tests.
ReadResult readMeshFromMemory(std::string_view data, const std::string& name,
                              const ReadOptions& opt = {});

// Writes `content` to path through a temporary file in the same folder and
// a rename, so a failure never leaves a half-written file.
void writeFileAtomic(const std::string& path, std::string_view content);

// Binary STL (facet normals computed), atomic.
std::string encodeStlBinary(const Mesh& mesh, std::string_view header = "cadseg");
void writeStlBinary(const std::string& path, const Mesh& mesh);

// Binary little-endian PLY with per-face uchar RGB colours (colors: 3 bytes
// per face, or empty), atomic. Opens in MeshLab and Blender. Throws
// cadseg::Error when face_rgb is neither empty nor 3 bytes per face.
void writePly(const std::string& path, const Mesh& mesh, const std::vector<uint8_t>& face_rgb);
// The same bytes in memory, optionally with per-face `int region` and
// `uchar type` properties after the colours (each empty or one per face);
// header_comments: extra `comment` lines (no newline inside).
std::string encodePly(const Mesh& mesh, const std::vector<uint8_t>& face_rgb,
                      const std::vector<int32_t>& face_region = {}, const std::vector<uint8_t>& face_type = {},
                      const std::vector<std::string>& header_comments = {});
// Wavefront OBJ with one group `g NAME` per distinct label (faces keep order).
void writeObjGroups(const std::string& path, const Mesh& mesh, const std::vector<int32_t>& label,
                    const std::vector<std::string>& group_names);

// Per-triangle label files (`.gt.txt`: id type brep_face; `.pred.txt`: id type).
struct Labels {
  std::vector<int64_t> ids;
  std::vector<std::string> types;  // lower case; "unknown" when the column is missing
};
// min_columns: 2 for ground truth, 1 for predictions.
Labels readLabels(const std::string& path, int min_columns);
// Distinct colour for a region id (deterministic), RGB.
std::array<uint8_t, 3> regionColor(int64_t id);

}  // namespace cadseg
