// Beyond paper §5.2: merging adjacent dense regions of similar curvature.
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"

namespace cadseg::dense {

// region: per face, region id (0..num-1) or -1; regions never span two
// groups. Adjacent regions (sharing an edge) of the same group are merged,
// the closest pair first, while their area-weighted mean curvatures differ
// by at most tol[group] (per group, curvature units). Returns the new count;
// region is renumbered by first face. Deterministic.
size_t mergeSimilarRegions(const Mesh& mesh, const Adjacency& adj, const std::vector<double>& curvature,
                           const std::vector<double>& area, const std::vector<int32_t>& group,
                           const std::vector<double>& tol, std::vector<int32_t>& region);

}  // namespace cadseg::dense
