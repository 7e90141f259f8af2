// The whole method: §3 split -> §4 sparse -> §5 dense -> typing. Only
// src/pipeline.cpp knows the stage order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cadseg/canonical.h"
#include "cadseg/dense.h"
#include "cadseg/mesh.h"
#include "cadseg/progress.h"
#include "cadseg/segmentation.h"
#include "cadseg/sparse.h"
#include "cadseg/split.h"
#include "cadseg/typing.h"

namespace cadseg {

struct PipelineParams {
  SplitParams split;
  SparseParams sparse;
  CurvatureParams curvature;
  MeanShiftParams meanshift;
  TypingParams typing;
  // Faces the §3 doubly-curved test made dense (SplitResult::doubly_curved:
  // blends meshed with large triangles) go to §5 when true; when false
  // (default) they go to §4 with the sparse side, as their m says. §4 and
  // typing (torus rows, blend growing) type large-triangle blends better
  // than §5's curvature clustering, which needs small triangles. Measured
  // seg_miou (bench/quality.sh): real 0.9303 (false) vs 0.9294 (true),
  // synth 0.9519 vs 0.9517, genuine 0.9904 both.
  bool doubly_curved_to_dense = false;
  // Every stage runs on the canonical order of the mesh (cadseg/canonical.h:
  // faces by geometry) and the result is mapped back, so that any order of
  // the same triangles gives the same partition and region ids (numbered by
  // first input face). false: the stages run in the input's order (the
  // randomized and greedy choices then follow it).
  bool canonical_order = true;
  int threads = 0;  // 0 = all cores; output identical for any count
};

// Paper Tables 1 and 2.
struct PipelineStats {
  size_t f = 0;       // faces
  size_t f_d = 0;     // faces in the dense region given to §5
  size_t r_s = 0;     // sparse regions
  size_t r_d = 0;     // dense regions isolated by the sparse regions (connected dense groups)
  size_t n_f = 0;     // dense faces segmented by mean shift
  double facet_step_deg = 0;  // §4.3: the mesh's facet step above α_angle (0: none; SparseResult)
  double alpha_angle_deg = 0; // §4.3: the α_angle used
  double T_c = 0, T_s = 0, T_u = 0, T_m = 0, T_typing = 0;  // seconds
  std::vector<TypingPassTime> typing_passes;                 // T_typing per pass, in pass order
};

struct Segmentation {
  std::vector<int32_t> region_of_face;  // per input face: region id or -1
  std::vector<Region> regions;          // fits and areas in the input's units
  std::vector<std::vector<uint32_t>> neighbours;  // per region, adjacent region ids
  std::vector<uint8_t> dense;           // §3 result per face (SplitResult::dense)
  PipelineStats stats;
};

// mesh: welded, in input units. Throws cadseg::Error on bad parameters
// (validate(), cadseg/params.h) and cadseg::Cancelled when progress (may be
// empty; cadseg/progress.h) returns false.
Segmentation segment(const Mesh& mesh, const PipelineParams& params = {}, const Progress& progress = {});

}  // namespace cadseg
