// Planes closer than the merging can tell (beyond the paper; issue 15,
// mode 5): §4.1's patches join faces whose normals are within α_p (about
// 0.26°) and the merges join planes within fit_rel_tol, so faces of planes
// a tenth of a degree apart end in one plane region. A CAD tessellation's
// plane faces are coplanar to float noise, so a final plane region that its
// plane does not fit to that precision, but whose faces fall into pieces
// that each lie exactly on a plane of their own, is those planes. So is a
// cylinder or cone of exactly two such planes that no neighbour meets
// smoothly (two facets fit a cylinder exactly, whatever they are). Runs
// after the refit, on the final regions; renumbers them by first face.
#include <algorithm>
#include <cmath>

#include "typing/accept.h"
#include "typing/passes.h"
#include "typing/sample.h"

namespace cadseg::typing {

namespace {

// Distance of point x from face f's plane.
double offPlane(const Context& cx, uint32_t f, const Vec3& x) {
  return std::abs(dot(cx.fm.normal[f], x - cx.m.positions[cx.m.triangles[f][0]]));
}

// Faces f and g (neighbours) lie on one plane to within tol: the corners of
// one are on the other's plane, read from the face whose plane is the better
// conditioned (the larger: a needle's normal carries more float noise).
bool coplanar(const Context& cx, uint32_t f, uint32_t g, double tol) {
  const uint32_t big = cx.fm.area[f] >= cx.fm.area[g] ? f : g, small = big == f ? g : f;
  for (uint32_t v : cx.m.triangles[small])
    if (offPlane(cx, big, cx.m.positions[v]) > tol) return false;
  return true;
}

// The components of the region's faces over edges whose two faces are
// coplanar within tol, as lists (ascending, by first face); label[f] is set
// to the component of each region face.
Pieces piecesOf(const Context& cx, const std::vector<uint32_t>& faces, std::vector<int32_t>& label, double tol) {
  for (uint32_t f : faces) label[f] = -2;  // in the region, not yet labelled
  int32_t count = 0;
  std::vector<uint32_t> stack;
  for (uint32_t s : faces) {
    if (label[s] != -2) continue;
    label[s] = count;
    stack.assign(1, s);
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      cx.adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
        if (label[g] != -2 || !coplanar(cx, f, g, tol)) return;
        label[g] = count;
        stack.push_back(g);
      });
    }
    ++count;
  }
  Pieces pieces(static_cast<size_t>(count));
  for (uint32_t f : faces) pieces[size_t(label[f])].push_back(f);
  return pieces;
}

// The plane of a piece of two or more faces when it holds them to CAD
// precision (exact_type_tol), else nothing.
std::optional<Primitive> exactPlaneOf(const Context& cx, const std::vector<uint32_t>& piece) {
  const std::optional<FitResult> fit = fitType(SurfaceType::Plane, sampleFaces(cx.m, cx.fm, piece), Vec3{});
  if (!fit || !accepts(*fit, cx.p.exact_type_tol, cx.p)) return std::nullopt;
  return fit->prim;
}

// The exact plane pieces of a plane region's faces (ascending face ids,
// pieces by first face), or empty when the region is one plane to CAD
// precision or does not fall into such pieces. label: scratch, per mesh face,
// all -1 on entry and on return; in between, a region face's component.
Pieces exactPlanePieces(const Context& cx, const std::vector<uint32_t>& faces, std::vector<int32_t>& label) {
  const TypingParams& p = cx.p;
  const double exact = p.exact_type_tol;
  const double tol = p.max_dev_factor * exact;
  const Pieces pieces = piecesOf(cx, faces, label, tol);
  auto done = [&](Pieces result) {  // every return: the scratch back to -1
    for (uint32_t f : faces) label[f] = -1;
    return result;
  };
  if (pieces.size() < 2) return done({});
  // Every piece of more than one face lies exactly on its own plane (a
  // chain of near-coplanar faces is no plane), and at least two do. A lone
  // face is any plane's: a few (at most tiny_region_faces; a stray triangle
  // of the surface beside) join the piece beside them that holds their
  // corners best; many are a gently curved surface whose quads happen to be
  // flat (a flat B-spline's grid), not planes.
  size_t multi = 0, lone = 0;
  std::vector<Primitive> plane(pieces.size());
  for (const std::vector<uint32_t>& pc : pieces) (pc.size() >= 2 ? multi : lone)++;
  if (multi < 2 || lone > p.tiny_region_faces) return done({});
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].size() < 2) continue;
    const std::optional<Primitive> pl = exactPlaneOf(cx, pieces[i]);
    if (!pl) return done({});
    plane[i] = *pl;
  }
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].size() != 1) continue;
    const uint32_t f = pieces[i][0];
    int32_t best = -1;
    double best_dev = 0;
    cx.adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
      const int32_t q = label[g];  // -1: not in the region
      if (q < 0 || pieces[size_t(q)].size() < 2) return;
      double dev = 0;
      for (uint32_t v : cx.m.triangles[f]) dev = std::max(dev, distanceTo(plane[size_t(q)], cx.m.positions[v]));
      if (best < 0 || dev < best_dev || (dev == best_dev && q < best)) best = q, best_dev = dev;
    });
    if (best < 0) return done({});  // a lone face among lone faces: no plane pieces
    label[f] = best;
  }
  Pieces out(pieces.size());
  for (uint32_t f : faces) out[size_t(label[f])].push_back(f);
  std::erase_if(out, [](const std::vector<uint32_t>& v) { return v.empty(); });
  return done(std::move(out));
}

// The two exact plane pieces of a cylinder or cone region that no neighbour
// meets smoothly (TypingParams::split_two_facet_curves), or empty. label:
// scratch as for exactPlanePieces.
Pieces twoFacetPlanes(const Context& cx, const Region& r, std::vector<int32_t>& label) {
  Pieces pieces = piecesOf(cx, r.faces, label, cx.p.max_dev_factor * cx.p.exact_type_tol);
  auto done = [&](Pieces result) {
    for (uint32_t f : r.faces) label[f] = -1;
    return result;
  };
  if (pieces.size() != 2) return done({});
  Vec3 normal[2];
  for (int i = 0; i < 2; ++i) {
    if (pieces[i].size() == 1) {
      normal[i] = cx.fm.normal[pieces[i][0]];
      continue;
    }
    const std::optional<Primitive> pl = exactPlaneOf(cx, pieces[i]);
    if (!pl) return done({});
    normal[i] = pl->axis;
  }
  if (normal[0] == Vec3{} || normal[1] == Vec3{}) return done({});
  const double turn = std::min(angleBetween(normal[0], normal[1]), angleBetween(normal[0], normal[1] * -1.0));
  // A neighbour face turning at most that much from the region's face
  // beside it continues the surface (a blend's next surface, or more of
  // the same cylinder).
  bool smooth = false;
  for (uint32_t f : r.faces) {
    if (cx.fm.normal[f] == Vec3{}) continue;
    cx.adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
      if (smooth || label[g] != -1 || cx.fm.normal[g] == Vec3{}) return;
      smooth = angleBetween(cx.fm.normal[f], cx.fm.normal[g]) <= turn;
    });
  }
  return done(smooth ? Pieces{} : std::move(pieces));
}

}  // namespace

void splitPlanes(const Context& cx, State& st) {
  std::vector<Region>& regions = st.result;
  std::vector<int32_t> label(cx.m.numFaces(), -1);
  std::vector<Region> out;
  bool changed = false;
  for (Region& r : regions) {
    const bool curved = r.type == SurfaceType::Cylinder || r.type == SurfaceType::Cone;
    if (curved && cx.p.split_two_facet_curves) {
      Pieces pieces = twoFacetPlanes(cx, r, label);
      if (pieces.size() == 2) {
        changed = true;
        for (std::vector<uint32_t>& piece : pieces) out.push_back(cx.type(piece));
        continue;
      }
    }
    if (r.type != SurfaceType::Plane || r.faces.size() < 4) {
      out.push_back(std::move(r));
      continue;
    }
    Pieces pieces = exactPlanePieces(cx, r.faces, label);
    if (pieces.size() < 2) {
      out.push_back(std::move(r));
      continue;
    }
    changed = true;
    for (std::vector<uint32_t>& piece : pieces) out.push_back(cx.type(piece, r.fit));
  }
  if (!changed) {
    regions = std::move(out);  // the same regions in the same order
    return;
  }
  regions = std::move(out);
  renumberByFirstFace(regions, st.rof);
}

}  // namespace cadseg::typing
