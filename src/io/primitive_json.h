// A fitted primitive's parameters as JSON, in input units, with the names of
// the shared ground truth's gt.json (normal/d, axis_point/axis_dir/radius,
// apex/axis_dir/half_angle, center/radius, center/axis_dir/major/minor).
// Used by the segment report (src/io/report.cpp) and the B-rep report.
#pragma once
#include <nlohmann/json.hpp>

#include "cadseg/segmentation.h"

namespace cadseg {

// type: which of p's fields to report (a region's type); {} for freeform.
nlohmann::ordered_json primitiveJson(SurfaceType type, const Primitive& p);

}  // namespace cadseg
