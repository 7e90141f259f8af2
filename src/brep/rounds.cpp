// B-rep export, beyond the paper: the construction rounds, incremental. A
// round puts every analytic region's face on its surface and keeps the
// faceted regions as triangles; when a round facets more regions, only what
// that touches is rebuilt: the boundary vertices of the newly faceted
// regions are projected again (onto their remaining analytic neighbours),
// and the chains through a moved vertex or beside a newly faceted region,
// and the faces using them, are made again. The rest is kept, so a fallback
// costs the size of the regions it touches, not of the mesh.
#include <BRepCheck_Analyzer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <TopLoc_Location.hxx>

#include <algorithm>

#include "brep/internal.h"

namespace cadseg::brep {
namespace {

// A point and outward normal of the label's largest triangle.
void sample(const Mesh& m, const std::vector<uint32_t>& faces, Vec3* p, Vec3* n) {
  double best = -1;
  for (uint32_t f : faces) {
    const Vec3 c = cross(m.corner(f, 1) - m.corner(f, 0), m.corner(f, 2) - m.corner(f, 0));
    if (norm(c) > best) {
      best = norm(c);
      *n = normalized(c);
      *p = (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0;
    }
  }
}

// Whether a faceted label other than l has both a and b (it may use the
// segment a - b).
bool facetedOther(const Topology& t, uint32_t a, uint32_t b, uint32_t l, const std::vector<uint8_t>& faceted) {
  for (int32_t k : t.labels_at[a])
    if (uint32_t(k) != l && faceted[k] && std::binary_search(t.labels_at[b].begin(), t.labels_at[b].end(), k)) return true;
  return false;
}

void sortUnique(std::vector<uint32_t>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

}  // namespace

Construction::Construction(const Context& c) : c_(c), eb_(round_.pos, c.tol) {
  const size_t nl = c.faces_of.size(), nv = c.mesh.numVertices();
  chains_of_.assign(nl, {});
  chains_at_.assign(nv, {});
  for (uint32_t i = 0; i < c.topo.chains.size(); ++i) {
    const Chain& ch = c.topo.chains[i];
    chains_of_[ch.left].push_back(i);
    if (ch.right >= 0 && ch.right != ch.left) chains_of_[ch.right].push_back(i);
    for (uint32_t v : ch.verts)
      if (chains_at_[v].empty() || chains_at_[v].back() != i) chains_at_[v].push_back(i);
  }
  chain_edges_.assign(c.topo.chains.size(), {});
  chain_kind_.assign(c.topo.chains.size(), EdgeCounts{});
  surf_.assign(nl, Handle(Geom_Surface)());
  flip_.assign(nl, 0);
  surf_made_.assign(nl, 0);
  skipped_.assign(nl, 0);
  faceted_faces_.assign(nl, {});
  round_.pos = c.mesh.positions;
  round_.faces_per_region.assign(nl, 0);
  round_.region_face.assign(nl, TopoDS_Face());
  round_.bspline.assign(nl, FreeformFit{});
  tried_bspline_.assign(nl, 0);
}

void Construction::project(uint32_t v, const std::vector<uint8_t>& faceted, std::vector<uint32_t>* moved) {
  prims_.clear();
  for (int32_t l : c_.topo.labels_at[v])  // a B-spline label's vertices stay where its fit put them
    if (!faceted[l] && c_.prim[l].type != SurfaceType::Freeform) prims_.push_back(&c_.prim[l]);
  const Vec3 p = projectOnto(prims_, c_.mesh.positions[v], c_.params.projection_iterations, c_.params.projection_damping);
  if (p.x == round_.pos[v].x && p.y == round_.pos[v].y && p.z == round_.pos[v].z) return;
  round_.pos[v] = p;
  moved->push_back(v);
}

void Construction::buildChain(uint32_t i, const std::vector<uint8_t>& faceted) {
  const Chain& ch = c_.topo.chains[i];
  const bool poly = faceted[ch.left] || (ch.right >= 0 && faceted[ch.right]);
  const EdgeCounts before = eb_.counts;
  chain_edges_[i] = eb_.chainEdges(ch, poly);
  if (!poly && chain_edges_[i].size() == 1)  // a curve: the chain's mesh edges are no polyline any more
    for (size_t k = 0; k + 1 < ch.verts.size(); ++k) eb_.drop(ch.verts[k], ch.verts[k + 1]);
  chain_kind_[i] = {eb_.counts.line - before.line, eb_.counts.circle - before.circle,
                    eb_.counts.bspline - before.bspline, 0};
}

void Construction::buildLabel(uint32_t l, const std::vector<uint8_t>& faceted) {
  round_.region_face[l] = TopoDS_Face();
  round_.faces_per_region[l] = 0;
  if (!faceted[l] && !faceted_faces_[l].empty())  // given back its face: its triangles' segments go
    for (uint32_t f : c_.faces_of[l])
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = c_.mesh.triangles[f][k], b = c_.mesh.triangles[f][(k + 1) % 3];
        if (!facetedOther(c_.topo, a, b, l, faceted)) eb_.drop(a, b);
      }
  faceted_faces_[l].clear();
  skipped_[l] = 0;
  if (c_.faces_of[l].empty()) return;
  if (faceted[l]) {
    faceted_faces_[l] = facetedFaces(c_.mesh, c_.faces_of[l], round_.pos, c_.tol, eb_, &skipped_[l]);
    round_.faces_per_region[l] = uint32_t(faceted_faces_[l].size());
    return;
  }
  // A rebuild: the pcurves an earlier face of this label left on the edges
  // it keeps go, so they are made again in the new face's context (its
  // seam, its loops), as on a first build.
  if (surf_made_[l]) clearPCurves(l);
  Vec3 p, n;
  if (!surf_made_[l]) {
    sample(c_.mesh, c_.faces_of[l], &p, &n);
    if (c_.prim[l].type == SurfaceType::Freeform) {
      round_.bspline[l] = c_.freeform[l];
      surf_[l] = round_.bspline[l].surf;
    } else {
      surf_[l] = makeSurface(c_.prim[l], p);
    }
    flip_[l] = !surf_[l].IsNull() && !normalAgrees(surf_[l], p, n);
    surf_made_[l] = 1;
  }
  const bool freeform = c_.prim[l].type == SurfaceType::Freeform;
  std::string why = freeform ? "B-spline face: " + round_.bspline[l].why : "OCCT has no such surface";
  TopoDS_Face f;
  const auto loops = regionLoops(c_.topo, int32_t(l), chains_of_[l], chain_edges_);
  if (!surf_[l].IsNull()) {
    f = analyticFace(surf_[l], loops, flip_[l], c_.tol, c_.area_of[l], &why);
    if (f.IsNull() && freeform) why = "B-spline face: " + why;
  }
  if (f.IsNull() && !freeform && !tried_bspline_[l] && !(*c_.no_bspline)[l]) {
    // The analytic face failed: the same loops on a B-spline fit of the
    // region's vertices, once (a later round keeps it as its surface).
    tried_bspline_[l] = 1;
    FreeformFit fit = fitFreeform(c_.mesh, c_.faces_of[l], c_.tol);
    std::string why2 = fit.why;
    if (!fit.surf.IsNull()) {
      sample(c_.mesh, c_.faces_of[l], &p, &n);
      const bool fl = !normalAgrees(fit.surf, p, n);
      f = analyticFace(fit.surf, loops, fl, c_.tol, c_.area_of[l], &why2);
      if (!f.IsNull()) {
        surf_[l] = fit.surf;
        flip_[l] = fl;
        round_.bspline[l] = fit;
      } else {
        why2 = "B-spline face: " + why2;
      }
    }
    if (f.IsNull()) why += "; " + why2;
  }
  if (f.IsNull()) {
    round_.failed.push_back(int32_t(l));
    round_.why.push_back(why);
    return;
  }
  round_.region_face[l] = f;
  round_.faces_per_region[l] = 1;
}

// A rebuilt face's shape healing updates the edges it shares with kept
// faces in place (pcurves, SameParameter, tolerances); a kept face that no
// longer checks is rebuilt on them too, until none is left.
void Construction::recheckNeighbours(std::vector<uint32_t> rebuilt, const std::vector<uint8_t>& faceted) {
  std::vector<uint8_t> done(c_.faces_of.size(), 0);
  for (uint32_t l : rebuilt) done[l] = 1;
  while (!rebuilt.empty()) {
    std::vector<uint32_t> next;
    for (uint32_t b : rebuilt) {
      if (faceted[b]) continue;
      for (uint32_t i : chains_of_[b]) {
        const Chain& ch = c_.topo.chains[i];
        const int32_t k = ch.left == int32_t(b) ? ch.right : ch.left;
        if (k < 0 || done[k] || faceted[k] || round_.region_face[k].IsNull()) continue;
        done[k] = 1;
        if (!BRepCheck_Analyzer(round_.region_face[k]).IsValid()) next.push_back(uint32_t(k));
      }
    }
    sortUnique(&next);
    for (uint32_t k : next) buildLabel(k, faceted);
    rebuilt = std::move(next);
  }
}

void Construction::clearPCurves(uint32_t l) {
  if (surf_[l].IsNull()) return;
  BRep_Builder b;
  for (uint32_t i : chains_of_[l])
    for (const TopoDS_Edge& e : chain_edges_[i])  // a degenerate segment has no edge
      if (!e.IsNull()) b.UpdateEdge(e, Handle(Geom2d_Curve)(), surf_[l], TopLoc_Location(), BRep_Tool::Tolerance(e));
}

void Construction::redo(uint32_t l) {
  // Back to its own surface: the B-spline fallback face it may have got,
  // and the try, are forgotten (a fresh build with no_bspline set).
  if (surf_made_[l]) clearPCurves(l);  // its pcurves on the surface it leaves
  surf_made_[l] = 0;
  tried_bspline_[l] = 0;
  round_.bspline[l] = FreeformFit{};
  redo_.push_back(l);
}

const Round& Construction::update(const std::vector<uint8_t>& faceted) {
  const size_t nl = c_.faces_of.size();
  round_.failed.clear();
  round_.why.clear();
  std::vector<uint32_t> chains, labels;
  if (prev_.empty()) {  // first round: everything
    for (size_t v = 0; v < round_.pos.size(); ++v)
      if (c_.topo.on_boundary[v]) {
        std::vector<uint32_t> moved;
        project(uint32_t(v), faceted, &moved);
      }
    for (uint32_t i = 0; i < c_.topo.chains.size(); ++i) chains.push_back(i);
    for (uint32_t l = 0; l < nl; ++l) labels.push_back(l);
  } else {
    // Labels newly faceted, given back their face (faceted no more), or
    // sent back to their own surface by redo().
    std::vector<uint32_t> changed = std::move(redo_), touched, moved;
    redo_.clear();
    for (uint32_t l = 0; l < nl; ++l)
      if (faceted[l] != prev_[l]) {
        changed.push_back(l);
        if (!faceted[l]) tried_bspline_[l] = 0;  // as on a first build
      }
    sortUnique(&changed);
    for (uint32_t l : changed) {
      labels.push_back(l);
      chains.insert(chains.end(), chains_of_[l].begin(), chains_of_[l].end());
      for (uint32_t f : c_.faces_of[l])
        for (uint32_t v : c_.mesh.triangles[f])
          if (c_.topo.on_boundary[v]) touched.push_back(v);
    }
    sortUnique(&touched);
    for (uint32_t v : touched) project(v, faceted, &moved);
    for (uint32_t v : moved) {
      eb_.forget(v);
      chains.insert(chains.end(), chains_at_[v].begin(), chains_at_[v].end());
      for (int32_t l : c_.topo.labels_at[v]) labels.push_back(uint32_t(l));
    }
    sortUnique(&chains);
    for (uint32_t i : chains) {
      const Chain& ch = c_.topo.chains[i];
      labels.push_back(uint32_t(ch.left));
      if (ch.right >= 0) labels.push_back(uint32_t(ch.right));
    }
    sortUnique(&labels);
  }
  for (uint32_t i : chains) buildChain(i, faceted);
  for (uint32_t l : labels) buildLabel(l, faceted);
  if (!prev_.empty()) recheckNeighbours(labels, faceted);
  prev_ = faceted;
  // The round's view: faces in label order, counts over the current edges.
  round_.faces.clear();
  round_.face_label.clear();
  round_.skipped = 0;
  for (size_t l = 0; l < nl; ++l) {
    round_.skipped += skipped_[l];
    if (!round_.region_face[l].IsNull()) round_.faces.push_back(round_.region_face[l]);
    else round_.faces.insert(round_.faces.end(), faceted_faces_[l].begin(), faceted_faces_[l].end());
    round_.face_label.resize(round_.faces.size(), int32_t(l));
  }
  round_.counts = {};
  for (const EdgeCounts& k : chain_kind_) {
    round_.counts.line += k.line;
    round_.counts.circle += k.circle;
    round_.counts.bspline += k.bspline;
  }
  round_.counts.polyline = uint32_t(eb_.segments());
  return round_;
}

}  // namespace cadseg::brep
