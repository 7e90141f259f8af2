// Helpers for the typing tests: the §4 re-segmentation that the pipeline
// hands to typing, and typing run on a scaled mesh.
#pragma once
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/sparse.h"
#include "cadseg/typing.h"

namespace cadseg::test {

// As src/pipeline.cpp: §4 with every face sparse.
inline Resegment sparseResegment(const SparseParams& sp = {}) {
  return [sp](const Mesh& sub, const Adjacency& sub_adj) {
    return segmentSparse(sub, sub_adj, std::vector<uint8_t>(sub.numFaces(), 0), sp).region_of_face;
  };
}

// typeAndMergeRegions on scaled mesh s with its own metrics and §4.
inline void runTyping(const Mesh& s, const Adjacency& adj, std::vector<int32_t>& rof, std::vector<Region>& regions,
                      const TypingParams& p = {}, std::vector<TypingPassTime>* times = nullptr) {
  typeAndMergeRegions(s, adj, faceMetrics(s), rof, regions, p, sparseResegment(), times);
}

}  // namespace cadseg::test
