// Region typing and same-surface merging (beyond the paper; runs after §4
// and §5). See include/cadseg/typing.h for the rules. This file is the
// driver: the passes in order, each in a file of its own (passes.h).
#include "cadseg/typing.h"

#include <chrono>
#include <iterator>

#include "cadseg/progress.h"
#include "typing/passes.h"

namespace cadseg {

using namespace typing;

void typeAndMergeRegions(const Mesh& m, const Adjacency& adj, const FaceMetrics& metrics, std::vector<int32_t>& rof,
                         std::vector<Region>& regions, const TypingParams& p, const Resegment& resegment,
                         std::vector<TypingPassTime>* pass_times, const std::vector<uint32_t>* input_face) {
  const Context cx{m, adj, metrics, p, resegment, input_face};
  State st{rof, regions, {}, {}, {}, {}, {}, {}, {}};
  // The passes in order; each runs when its parameters enable it.
  struct Pass {
    const char* name;
    bool on;
    void (*run)(const Context&, State&);
  };
  const Pass passes[] = {
      // Regions split where they span touching bodies (bodies.cpp).
      {"bodies", true, splitBodies},
      // Each region typed alone: plane .. torus, or freeform (type_region.cpp).
      {"type", true, typeRegions},
      // Freeform regions re-segmented by §4; the fitting pieces kept (resegment.cpp).
      {"resegment", p.split_min_faces > 0 && bool(resegment), resegmentFreeform},
      // Spheres and tori grown in the regions still freeform (blends.cpp).
      {"blends", p.blend_min_region_faces > 0, growBlends},
      // Tiny regions dissolved face by face into their neighbours (tiny.cpp).
      {"tiny", p.merge && p.tiny_region_faces > 0, dissolveTiny},
      // The region graph the merges work on (region_graph.cpp).
      {"graph", true, buildGraph},
      // Same-surface neighbours and torus rows merged (merge_surfaces.cpp, row_chains.cpp).
      {"merge_surfaces", p.merge, mergeSurfaces},
      // Chains of tiny smooth-joined planes become one region (facet_chains.cpp).
      {"facet_chains", p.merge && p.facet_chain_min > 0, chainFacets},
      // Tiny freeform, sphere, torus and one-face plane regions join the freeform beside them (absorb_tiny.cpp).
      {"absorb_tiny", p.merge && p.tiny_region_faces > 0 && p.absorb_tiny, absorbTiny},
      // Merged regions refitted, all numbered by first face (refit.cpp).
      {"refit", true, refitAndRenumber},
      // Plane regions that are near-coplanar planes, to CAD precision, split into them (split_planes.cpp).
      {"split_planes", p.split_planes && p.exact_type_tol > 0, splitPlanes},
      // Faces of inexact regions on an exact neighbour's surface join it (claim_exact.cpp).
      {"claim_exact", p.merge && p.claim_exact && p.exact_type_tol > 0, claimExact},
  };
  // Progress (and a cancel check) between passes: the share is the passes done.
  const size_t n = std::size(passes);
  for (size_t i = 0; i < n; ++i) {
    const Pass& pass = passes[i];
    if (p.monitor) p.monitor->at("typing", double(i) / double(n));
    if (!pass.on) continue;
    const auto t0 = std::chrono::steady_clock::now();
    pass.run(cx, st);
    if (pass_times)
      pass_times->push_back({pass.name, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
  }
  regions = std::move(st.result);
}

}  // namespace cadseg
