// The outputs of `cadseg segment`, composed in memory from a Segmentation.
// One place for the CLI, `cadseg batch`, `cadseg view`'s export and the
// Python module, so that they agree byte for byte. PREFIX.ply is
// encodeSegmentPly (cadseg/export.h): these colours plus region and type.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"
#include "cadseg/pipeline.h"

namespace cadseg {

// PREFIX.pred.txt: one "<region> <type>" line per face in input order (the
// format of ../shared/data/README.md); a face in no region reads
// "-1 freeform".
std::string encodePredictions(const Segmentation& seg);

// 3 bytes (RGB) per face: regionColor() of the face's region id.
std::vector<uint8_t> regionFaceColors(const Segmentation& seg);

// The facts of the input that PREFIX.json reports beside the segmentation.
struct ReportInput {
  std::string file;            // file name as shown (no folder)
  std::string format;          // reader's format name (toString(MeshFormat))
  MeshInfo info;               // meshInfo() of the welded mesh
  double read_seconds = 0;     // timings.read
  double total_seconds = 0;    // timings.total
  int threads = 0;             // timings.threads (0 = all cores)
};

// PREFIX.json, pretty-printed with a final newline: cadseg_version, input,
// parameters (paramsToJson), stats (the paper's Tables 1-2 figures and
// regions by type), regions (id, type, faces, area, params in input units,
// rms, neighbours), timings (last; the only field that differs between runs).
std::string encodeReport(const Segmentation& seg, const PipelineParams& params, const ReportInput& in);

}  // namespace cadseg
