// One part of a batch run, shared by `cadseg batch` (local process pool)
// and `python -m cadseg.batch` (Dask), so that both write the same outputs
// and the same JSONL line for a part.
//
// Outputs of a part NAME in BatchOptions::out_dir: NAME.pred.txt, NAME.json,
// NAME.ply (as `cadseg segment -o OUTDIR/NAME` writes them), NAME.<format>
// for each extra format (cadseg/export.h suffixes), and last NAME.line.json:
// the part's JSON line and a newline. A part is done when NAME.line.json
// exists (batchDoneLine); every file is written atomically, so an
// interrupted part leaves no line and is run again.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cadseg/pipeline.h"

namespace cadseg {

struct BatchPart {
  std::string name;       // unique in the run; outputs are OUTDIR/name.*
  std::string mesh_path;  // STL, OBJ, PLY or OFF
  std::string gt_path;    // per-triangle ground truth (.gt.txt) or empty
  std::string group;      // first folder of the mesh's relative path ("" at the top): summaries per group
};

struct BatchOptions {
  std::string out_dir;                // must exist
  PipelineParams params;              // validated by the caller
  std::vector<std::string> formats;   // extra `segment --format` items ("stl", "msh,3mf", ...)
  double weld_tolerance = 0.0;        // as `segment --weld-tolerance`
  uint64_t max_triangles = 100'000'000;  // as `segment --max-triangles`
};

// The parts of a manifest (a text file, one mesh path per line, relative to
// the manifest's folder, '#' comments) or of a folder (its meshes,
// recursively: .stl/.obj/.ply/.off in any case; names starting with '.'
// skipped), sorted by relative path, each with the ground truth found beside
// its mesh (X.gt.txt for X.stl) when there is one. Part name: the relative
// path with '/' replaced by '.' and the extension dropped (real/abc.stl ->
// real.abc). Throws cadseg::Error when the manifest or folder cannot be
// read, lists no mesh, or two meshes get the same name.
std::vector<BatchPart> listBatchParts(const std::string& manifest_or_dir);

// Segments one part and writes its outputs atomically, NAME.line.json last;
// never throws for a bad part (its line has status "error"). Returns its
// JSON line (no newline), keys in this order: part, group, mesh, status
// ("ok" or "error"), triangles, regions (null on error), seconds (wall
// time of the part), scores (null without ground truth, else seg_miou,
// recall80, precision80, type_acc, rand_index, n_gt, n_pred as `cadseg eval
// --json`), error (status "error" only: the message).
std::string runBatchPart(const BatchPart& part, const BatchOptions& opt);

// OUTDIR/NAME.line.json.
std::string batchLinePath(const BatchPart& part, const BatchOptions& opt);
// The line of a done part (without newline), or "" when it is not done
// (no line, or status "ok" but a file of opt.formats missing).
std::string batchDoneLine(const BatchPart& part, const BatchOptions& opt);
// The line of a part that failed outside runBatchPart (a worker killed by a
// signal or a timeout): status "error", the message, seconds.
std::string batchErrorLine(const BatchPart& part, const std::string& message, double seconds);

}  // namespace cadseg
