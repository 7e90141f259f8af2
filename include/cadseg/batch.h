// One part of a batch run, shared by `cadseg batch` (local process pool)
// and `python -m cadseg.batch` (Dask), so that both write the same outputs
// and the same JSONL line for a part.
#pragma once
#include <string>
#include <vector>

#include "cadseg/pipeline.h"

namespace cadseg {

struct BatchPart {
  std::string name;       // unique in the run; outputs are OUTDIR/name.*
  std::string mesh_path;  // STL, OBJ, PLY or OFF
  std::string gt_path;    // per-triangle ground truth (.gt.txt) or empty
};

struct BatchOptions {
  std::string out_dir;                // must exist
  PipelineParams params;              // validated by the caller
  std::vector<std::string> formats;   // extra `segment --format` outputs
};

// The parts of a manifest (a text file, one mesh path per line, relative to
// the manifest's folder, '#' comments) or of a folder (its meshes,
// recursively), in a deterministic order, each with the ground truth found
// beside its mesh (X.gt.txt for X.stl) when there is one. Throws
// cadseg::Error when the manifest or folder cannot be read or lists no mesh.
std::vector<BatchPart> listBatchParts(const std::string& manifest_or_dir);

// Segments one part and writes its outputs atomically; never throws for a
// bad part. Returns its JSON line (no newline): part, mesh, status ("ok" or
// "error"), triangles, regions, seconds, scores (null without ground truth),
// error (status "error" only).
std::string runBatchPart(const BatchPart& part, const BatchOptions& opt);

}  // namespace cadseg
