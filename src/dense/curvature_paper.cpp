// Paper §5.1 as the paper computes A_in (CurvatureMethod::PaperSphere): the
// sphere of radius r around P is split into 80 spherical triangles (an
// icosahedron subdivided once); those whose corners disagree on inside /
// outside are refined refine_depth times; the finest crossing triangles
// count by their inside fraction (linear interpolation of the corners'
// signed distances — the paper counts them whole, which leaves 10–20 %
// error on some faces). Inside/outside of a sphere point q: the sign of its
// distance to the nearest triangle within reach, with angle-weighted
// pseudo-normals at vertices and edges (Bærentzen–Aanæs), robust for
// watertight meshes; for slightly open ones it is the side of the nearest
// surface. The unit subdivision (vertices shared between levels) is built
// once and cached. Slower than the exact method; kept to compare with it.
#include "dense/curvature_paper.h"

#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

namespace cadseg::dense {

namespace {

struct SphereTree {
  std::vector<Vec3> v;                       // unit vertices, shared between levels
  std::vector<std::array<uint32_t, 3>> tri;  // all levels
  std::vector<uint32_t> child;               // first of 4 children, or kNone at the finest level
  std::vector<uint32_t> roots;               // the 80 level-0 triangles
  std::vector<double> area;                  // unit spherical area
};

double sphericalArea(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double num = std::abs(dot(a, cross(b, c)));
  const double den = 1 + dot(a, b) + dot(a, c) + dot(b, c);
  return 2 * std::atan2(num, den);
}

SphereTree buildTree(int depth) {
  SphereTree t;
  const double g = (1 + std::sqrt(5.0)) / 2;
  const Vec3 ico[12] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                        {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (const Vec3& p : ico) t.v.push_back(normalized(p));
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
  auto midpoint = [&](uint32_t a, uint32_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto [it, fresh] = mid.try_emplace(key, static_cast<uint32_t>(t.v.size()));
    if (fresh) t.v.push_back(normalized(t.v[a] + t.v[b]));
    return it->second;
  };
  auto split = [&](uint32_t id) {
    const auto [a, b, c] = t.tri[id];
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    t.child[id] = static_cast<uint32_t>(t.tri.size());
    for (const auto& s : {std::array<uint32_t, 3>{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}}) {
      t.tri.push_back(s);
      t.child.push_back(0xFFFFFFFFu);
    }
  };
  std::vector<uint32_t> level;
  for (const auto& fc : f) {
    t.tri.push_back({static_cast<uint32_t>(fc[0]), static_cast<uint32_t>(fc[1]), static_cast<uint32_t>(fc[2])});
    t.child.push_back(0xFFFFFFFFu);
    level.push_back(static_cast<uint32_t>(t.tri.size() - 1));
  }
  // 20 → 80: the paper's starting sphere.
  for (uint32_t id : level) split(id);
  for (uint32_t id : level) for (uint32_t k = 0; k < 4; ++k) t.roots.push_back(t.child[id] + k);
  level = t.roots;
  for (int d = 0; d < depth; ++d) {
    std::vector<uint32_t> next;
    for (uint32_t id : level) {
      split(id);
      for (uint32_t k = 0; k < 4; ++k) next.push_back(t.child[id] + k);
    }
    level = std::move(next);
  }
  t.area.resize(t.tri.size());
  for (size_t i = 0; i < t.tri.size(); ++i) t.area[i] = sphericalArea(t.v[t.tri[i][0]], t.v[t.tri[i][1]], t.v[t.tri[i][2]]);
  return t;
}

const SphereTree& tree(int depth) {
  static std::mutex mu;
  static std::map<int, SphereTree> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(depth);
  if (it == cache.end()) it = cache.emplace(depth, buildTree(depth)).first;
  return it->second;
}

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision
// Detection 5.1.5); feature: 0 face, 1..3 vertex a/b/c, 4..6 edge ab/bc/ca.
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) { feature = 1; return a; }
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) { feature = 2; return b; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) { feature = 4; return a + ab * (d1 / (d1 - d3)); }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) { feature = 3; return c; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) { feature = 6; return a + ac * (d2 / (d2 - d6)); }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    feature = 5;
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double den = va + vb + vc;
  if (!(den > 0)) { feature = 1; return a; }
  feature = 0;
  return a + ab * (vb / den) + ac * (vc / den);
}

}  // namespace

PseudoNormals pseudoNormals(const Mesh& mesh, const Adjacency& adj, const std::vector<Vec3>& face_normal) {
  PseudoNormals pn;
  pn.vertex.assign(mesh.numVertices(), Vec3{});
  pn.edge.assign(3 * mesh.numFaces(), Vec3{});
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const Vec3& n = face_normal[f];
    for (int c = 0; c < 3; ++c) {
      const Vec3 e1 = mesh.corner(f, (c + 1) % 3) - mesh.corner(f, c), e2 = mesh.corner(f, (c + 2) % 3) - mesh.corner(f, c);
      pn.vertex[mesh.triangles[f][c]] += n * angleBetween(e1, e2);
      const uint32_t he = static_cast<uint32_t>(3 * f + c);
      const uint32_t o = adj.pair.empty() ? kNone : adj.pair[he];
      pn.edge[he] = o == kNone ? n : n + face_normal[o / 3];
    }
  }
  return pn;
}

double paperSphereOmega(const Mesh& mesh, const std::vector<Vec3>& face_normal, const PseudoNormals& pn,
                        const std::vector<uint32_t>& local, const Vec3& P, double r, int refine_depth) {
  const SphereTree& t = tree(refine_depth);
  std::vector<double> sd(t.v.size(), NAN);  // signed distance per sphere vertex (lazy)
  auto signedDist = [&](uint32_t vi) {
    if (!std::isnan(sd[vi])) return sd[vi];
    const Vec3 q = P + t.v[vi] * r;
    double best = INFINITY, sgn = 1;
    for (uint32_t tr : local) {
      if (face_normal[tr] == Vec3{}) continue;
      int feat = 0;
      const Vec3 x = closestOnTriangle(q, mesh.corner(tr, 0), mesh.corner(tr, 1), mesh.corner(tr, 2), feat);
      const double d2 = norm2(q - x);
      if (d2 >= best) continue;
      best = d2;
      Vec3 n = face_normal[tr];
      if (feat >= 1 && feat <= 3) n = pn.vertex[mesh.triangles[tr][feat - 1]];
      else if (feat == 4) n = pn.edge[3 * tr + 0];
      else if (feat == 5) n = pn.edge[3 * tr + 1];
      else if (feat == 6) n = pn.edge[3 * tr + 2];
      sgn = dot(q - x, n) >= 0 ? 1.0 : -1.0;
    }
    // No triangle in reach: outside (the sphere point is far from every surface).
    sd[vi] = std::isinf(best) ? r : sgn * std::sqrt(best);
    return sd[vi];
  };
  // Inside fraction of a triangle from its corners' signed distances
  // (negative = inside), linear interpolation over the triangle.
  auto insideFraction = [](double a, double b, double c) {
    const int nin = (a < 0) + (b < 0) + (c < 0);
    if (nin == 0) return 0.0;
    if (nin == 3) return 1.0;
    // The lone corner's sub-triangle: fraction s·t of the triangle.
    auto lone = [](double x, double y, double z) { return (x / (x - y)) * (x / (x - z)); };
    if (nin == 1) return a < 0 ? lone(a, b, c) : (b < 0 ? lone(b, c, a) : lone(c, a, b));
    return 1.0 - (a >= 0 ? lone(a, b, c) : (b >= 0 ? lone(b, c, a) : lone(c, a, b)));
  };
  double a_in = 0;  // on the unit sphere
  std::vector<std::pair<uint32_t, int>> stack;
  for (uint32_t id : t.roots) stack.push_back({id, 0});
  while (!stack.empty()) {
    const auto [id, depth] = stack.back();
    stack.pop_back();
    const auto& tr = t.tri[id];
    const double a = signedDist(tr[0]), b = signedDist(tr[1]), c = signedDist(tr[2]);
    const bool ia = a < 0, ib = b < 0, ic = c < 0;
    if (ia == ib && ib == ic) { if (ia) a_in += t.area[id]; continue; }
    if (depth < refine_depth) {
      for (uint32_t k = 0; k < 4; ++k) stack.push_back({t.child[id] + k, depth + 1});
      continue;
    }
    a_in += t.area[id] * insideFraction(a, b, c);
  }
  // Ω = 2π − A_in / r² (see curvature.cpp), A_in here already on the unit sphere.
  return 2 * std::numbers::pi - a_in;
}

}  // namespace cadseg::dense
