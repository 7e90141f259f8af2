// The whole method: paper §3 (split) -> §4 (sparse) -> §5 (dense) -> typing
// and clean-up, on the mesh in canonical order (cadseg/canonical.h), mapped
// back to the input's order. This file alone knows the stage order.
#include "cadseg/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/task_arena.h>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/face_metrics.h"
#include "cadseg/fit.h"
#include "cadseg/params.h"

namespace cadseg {

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A fitted primitive from the scaled frame back to the input's units.
Primitive toInput(const Primitive& p, const Normalization& nz) {
  Primitive q = p;
  const double k = 1.0 / nz.scale;
  switch (p.type) {
    case SurfaceType::Plane:
      // n . x_s = d with x_s = (x - o) s  =>  n . x = d / s + n . o
      q.offset = p.offset * k + dot(p.axis, nz.origin);
      break;
    case SurfaceType::Freeform: break;
    default:
      q.point = nz.toInput(p.point);
      q.radius = p.radius * k;
      q.radius2 = p.radius2 * k;
      break;
  }
  return q;
}

// The mesh in the scaled frame, in canonical order (cadseg/canonical.h)
// when asked, else in the input's.
CanonicalMesh scaledMesh(const Mesh& mesh, bool canonical, Normalization& nz) {
  if (canonical) return canonicalOrder(normalized(mesh, &nz));
  CanonicalMesh cm;
  cm.mesh = normalized(mesh, &nz);
  cm.input_face.resize(mesh.numFaces());
  for (size_t f = 0; f < cm.input_face.size(); ++f) cm.input_face[f] = uint32_t(f);
  return cm;
}

// The result back to the input's face order, regions numbered by first
// input face (in: per canonical face, its input face); fits, RMS and areas
// to input units; region adjacency. rof: per canonical face, consumed.
void toInputOrder(const Mesh& mesh, const std::vector<uint32_t>& in, const Adjacency& adj, const Normalization& nz,
                  std::vector<int32_t>& rof, std::vector<Region>& regions, Segmentation& out) {
  const size_t nf = mesh.numFaces();
  for (Region& r : regions) {
    for (uint32_t& f : r.faces) f = in[f];
    std::sort(r.faces.begin(), r.faces.end());
  }
  std::vector<uint32_t> by_first(regions.size());
  for (uint32_t i = 0; i < by_first.size(); ++i) by_first[i] = i;
  std::sort(by_first.begin(), by_first.end(),
            [&](uint32_t a, uint32_t b) {
              const auto first = [&](uint32_t r) { return regions[r].faces.empty() ? UINT32_MAX : regions[r].faces[0]; };
              return first(a) != first(b) ? first(a) < first(b) : a < b;
            });
  std::vector<int32_t> new_id(regions.size());
  out.regions.resize(regions.size());
  for (uint32_t i = 0; i < by_first.size(); ++i) {
    new_id[by_first[i]] = int32_t(i);
    out.regions[i] = std::move(regions[by_first[i]]);
    out.regions[i].id = i;
  }
  const double k = 1.0 / nz.scale;
  for (Region& r : out.regions) {
    r.fit = toInput(r.fit, nz);
    r.rms *= k;
    r.area = 0;
    for (uint32_t f : r.faces) r.area += faceArea(mesh, f);
  }
  out.region_of_face.assign(nf, -1);
  for (size_t c = 0; c < nf; ++c)
    if (rof[c] >= 0) out.region_of_face[in[c]] = rof[c] = new_id[rof[c]];
  out.neighbours.assign(out.regions.size(), {});
  for (uint32_t e = 0; e < adj.numEdges(); ++e) {
    const uint32_t b = adj.edge_offsets[e], n = adj.valence(e);
    for (uint32_t i = 0; i < n; ++i)
      for (uint32_t j = 0; j < n; ++j) {
        const int32_t a = rof[adj.edge_he[b + i] / 3], c = rof[adj.edge_he[b + j] / 3];
        if (a >= 0 && c >= 0 && a != c) out.neighbours[a].push_back(uint32_t(c));
      }
  }
  for (auto& nb : out.neighbours) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
}

}  // namespace

Segmentation segment(const Mesh& mesh, const PipelineParams& params, const Progress& progress) {
  validate(params);
  // Each stage's share of the run (progress.h); the long passes report
  // within theirs.
  ProgressMonitor monitor(progress);
  ProgressMonitor* const pm = progress ? &monitor : nullptr;
  monitor.plan("split", 0.0, 0.1);
  monitor.plan("sparse", 0.1, 0.4);
  monitor.plan("curvature", 0.4, 0.6);
  monitor.plan("meanshift", 0.6, 0.8);
  monitor.plan("typing", 0.8, 1.0);
  monitor.plan("done", 1.0, 1.0);
  auto report = [&](const char* stage) {
    if (pm) pm->at(stage, 0.0);
  };
  Segmentation out;
  const size_t nf = mesh.numFaces();
  out.stats.f = nf;
  if (nf == 0) {
    report("done");
    return out;
  }

  Normalization nz;
  // The stages see the canonical order (faces by geometry); the result is
  // mapped back to the input's order below.
  const CanonicalMesh cm = scaledMesh(mesh, params.canonical_order, nz);
  const Mesh& s = cm.mesh;
  const FaceMetrics metrics = faceMetrics(s);  // per-face geometry of the scaled mesh, for every stage
  const Adjacency adj = buildAdjacency(s);

  // §3: sparse / dense.
  report("split");
  auto t0 = std::chrono::steady_clock::now();
  std::vector<uint8_t> to_dense;
  {
    // Scoped: log m and the sorted order (13 bytes per face) are §3's alone,
    // freed before the later stages' peaks.
    const SplitResult split = splitSparseDense(s, adj, metrics, params.split);
    out.stats.T_c = seconds(t0);
    out.dense.assign(nf, 0);
    for (size_t c = 0; c < nf; ++c) out.dense[cm.input_face[c]] = split.dense[c];
    // The dense region §4 leaves to §5: the dense side, less the
    // large-triangle blends of the doubly-curved test unless asked
    // (PipelineParams::doubly_curved_to_dense). f_d counts it (Table 1).
    to_dense = split.dense;
    if (!params.doubly_curved_to_dense)
      for (uint32_t f : split.doubly_curved) to_dense[f] = 0;
  }
  for (uint8_t d : to_dense) out.stats.f_d += d;

  // §4: planes, cylinders, cones (and dense faces glued to planar patches).
  report("sparse");
  t0 = std::chrono::steady_clock::now();
  // Fits inside run on TBB; --threads bounds them (as for typing below).
  tbb::task_arena arena(params.threads > 0 ? params.threads : tbb::task_arena::automatic);
  SparseResult sparse;
  SparseParams sp = params.sparse;
  sp.monitor = pm;
  arena.execute([&] { sparse = segmentSparse(s, adj, metrics, to_dense, sp); });
  out.stats.T_s = seconds(t0);
  out.stats.r_s = sparse.regions.size();
  out.stats.facet_step_deg = sparse.facet_step_deg;
  out.stats.alpha_angle_deg = sparse.alpha_angle_used_deg;

  // §5: whatever §4 left (dense faces, and sparse faces in no region).
  report("curvature");
  std::vector<uint8_t> rest(nf, 0);
  for (size_t f = 0; f < nf; ++f) rest[f] = sparse.region_of_face[f] < 0;
  CurvatureParams cp = params.curvature;
  MeanShiftParams mp = params.meanshift;
  if (params.threads) cp.threads = mp.threads = params.threads;
  cp.monitor = mp.monitor = pm;
  const DenseResult dense = segmentDense(s, adj, metrics, rest, cp, mp);
  out.stats.T_u = dense.seconds_curvature;
  out.stats.T_m = dense.seconds_meanshift;
  out.stats.r_d = dense.groups;
  for (uint8_t r : rest) out.stats.n_f += r;

  // Typing and same-surface merging over all regions.
  report("typing");
  t0 = std::chrono::steady_clock::now();
  const int32_t ns = int32_t(sparse.regions.size());
  std::vector<int32_t> rof(nf, -1);
  std::vector<Region> regions = std::move(sparse.regions);
  regions.resize(size_t(ns) + dense.num_regions);
  for (size_t f = 0; f < nf; ++f) {
    if (sparse.region_of_face[f] >= 0) rof[f] = sparse.region_of_face[f];
    else if (dense.region_of_face[f] >= 0) rof[f] = ns + dense.region_of_face[f];
  }
  // Typing re-segments freeform regions with §4 (every face sparse) through
  // this callback: only this file calls the stages.
  SparseParams reseg_sparse = params.sparse;
  reseg_sparse.recover_drop_failed_span |= params.typing.resegment_drop_failed_span;
  const Resegment resegment = [&](const Mesh& sub, const Adjacency& sub_adj) {
    return segmentSparse(sub, sub_adj, std::vector<uint8_t>(sub.numFaces(), 0), reseg_sparse).region_of_face;
  };
  // Typing runs its independent per-region fits on TBB.
  TypingParams tp = params.typing;
  tp.monitor = pm;
  arena.execute([&] {
    typeAndMergeRegions(s, adj, metrics, rof, regions, tp, resegment, &out.stats.typing_passes, &cm.input_face);
  });
  out.stats.T_typing = seconds(t0);

  toInputOrder(mesh, cm.input_face, adj, nz, rof, regions, out);
  report("done");
  return out;
}

}  // namespace cadseg
