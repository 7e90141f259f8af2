// The pieces of the STEP tessellator that `cadseg transfer` shares
// (src/step/transfer.cpp). Internal to src/step.
#pragma once
#include <TopoDS_Shape.hxx>

#include <string>

#include "cadseg/step.h"

namespace cadseg::step_detail {

// Reads a STEP file as tessellateStep does (product mode 1, retried with 0;
// BRepTools::Clean). Serialised: OCCT's STEP settings are process-wide.
// Throws cadseg::Error when the file is missing, unreadable or faceless.
TopoDS_Shape readShape(const std::string& path);

// Meshes shape with OCCT and labels its triangles (tessellateStep's body); r
// carries the source name in. May throw Standard_Failure.
TessellateResult tessellateShape(const TopoDS_Shape& shape, const TessellateParams& params, TessellateResult r);

// Puts each cylinder segment's axis point at the foot of the segment's mesh
// area centroid (r.mesh, r.segment).
void placeCylinderAxes(TessellateResult& r);

}  // namespace cadseg::step_detail
