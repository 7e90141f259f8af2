// Helpers for the typing tests: the §4 re-segmentation that the pipeline
// hands to typing, typing run on a scaled mesh, and a mesh's face list.
#pragma once
#include <numeric>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/sparse.h"
#include "cadseg/typing.h"

namespace cadseg::test {

// Every face of m, in order (0 .. numFaces - 1).
inline std::vector<uint32_t> allFaces(const Mesh& m) {
  std::vector<uint32_t> all(m.numFaces());
  std::iota(all.begin(), all.end(), 0u);
  return all;
}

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

#include <algorithm>
#include <optional>

#include "typing/passes.h"

namespace cadseg::test {

// One typing state on a scaled mesh for running passes one by one.
// labels: per face the region passed in (-1 = none).
struct PassRig {
  Mesh s;
  Adjacency adj;
  FaceMetrics fm;
  TypingParams p;
  std::vector<int32_t> rof;
  std::vector<Region> input;
  Resegment resegment = sparseResegment();
  std::optional<typing::State> st;

  PassRig(const Mesh& scaled, std::vector<int32_t> labels, const TypingParams& params = {})
      : s(scaled), adj(buildAdjacency(s)), fm(faceMetrics(s)), p(params), rof(std::move(labels)) {
    int32_t n = 0;
    for (int32_t r : rof) n = std::max(n, r + 1);
    input.resize(size_t(n));
    st.emplace(typing::State{rof, input, {}, {}, {}, {}, {}, {}, {}});
  }
  PassRig(const PassRig&) = delete;
  PassRig& operator=(const PassRig&) = delete;
  typing::Context cx() const { return {s, adj, fm, p, resegment, nullptr}; }
  // The first two passes: bodies and per-region typing.
  void typeAll() {
    typing::splitBodies(cx(), *st);
    typing::typeRegions(cx(), *st);
  }
  // After typeAll: the graph, one merging pass, the final refit; the result.
  std::vector<Region> mergeWith(void (*pass)(const typing::Context&, typing::State&)) {
    typing::buildGraph(cx(), *st);
    pass(cx(), *st);
    typing::refitAndRenumber(cx(), *st);
    return st->result;
  }
};

}  // namespace cadseg::test
