// `cadseg view`'s HTTP routes: /, /api/info (file, triangles, §3 splits
// computed so far: one per new split parameter set), /api/params, /api/mesh,
// /api/logm (float32 per face: the split preview), /api/segment (query:
// page=ID and parameters by key, strictly; 409 when superseded, 503 when
// busy), /api/progress?page=ID and /api/export?page=ID&what=pred|json|ply
// (the page's last segmentation, the bytes `cadseg segment` writes; 404
// before the first); POST /api/cancel?page=ID (the page left: its
// segmentation is cancelled).
#pragma once
#include <httplib.h>

#include <string>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"
#include "cadseg/pipeline.h"
#include "view_server.h"

namespace cadseg::cli {

struct ViewContext {
  const Mesh& mesh;            // welded, input units
  PipelineParams params;       // from the command line; a query overrides them per request
  std::string file;            // shown in the page and in the exported report
  std::string format;          // the reader's format name (the report's input.format)
  MeshInfo info;               // meshInfo() of mesh (the report's input facts)
};

// ctx and slot must outlive srv's serving.
void addViewRoutes(httplib::Server& srv, const ViewContext& ctx, SegmentSlot& slot);

}  // namespace cadseg::cli
