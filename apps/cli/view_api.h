// `cadseg view`'s HTTP routes: /, /api/info, /api/params, /api/mesh,
// /api/logm (float32 per face: the split preview), /api/segment (query:
// page=ID and parameters by key, strictly; 409 when superseded, 503 when
// busy) and /api/progress?page=ID.
#pragma once
#include <httplib.h>

#include <string>

#include "cadseg/mesh.h"
#include "cadseg/pipeline.h"
#include "view_server.h"

namespace cadseg::cli {

struct ViewContext {
  const Mesh& mesh;            // welded, input units
  PipelineParams params;       // from the command line; a query overrides them per request
  std::string file;            // shown in the page
};

// ctx and slot must outlive srv's serving.
void addViewRoutes(httplib::Server& srv, const ViewContext& ctx, SegmentSlot& slot);

}  // namespace cadseg::cli
