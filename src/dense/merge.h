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

namespace cadseg::dense {

// Beyond the paper: cuts regions at thin necks. A region's faces are eroded
// `erosion` times (a face survives when all its edge neighbours are in the
// region and survived the previous round); when two or more connected cores
// of at least min_core faces remain, every face of the region goes to the
// core nearest to it (multi-source breadth-first search over the region,
// ties to the lower core). Regions renumbered by first face. Deterministic.
size_t splitNecks(const Mesh& mesh, const Adjacency& adj, int erosion, size_t min_core, std::vector<int32_t>& region);

}  // namespace cadseg::dense
