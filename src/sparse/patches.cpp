// Paper §4.1: initial planar patch recognition.
//
// Sparse faces are grown into patches in face order: a face joins when its
// normal n satisfies n·n_patch > α_p, where n_patch is the patch's current
// area-weighted mean normal (not only the neighbour's normal, so a finely
// faceted cylinder cannot chain into one "plane"). Dense faces join a patch
// under the same test, except across the shortest edge of a needle triangle
// (longest/shortest edge > needle_ratio) of the sparse region; they can be
// reached from any face of the patch. Every sparse face ends in exactly one
// patch (possibly alone); dense faces may stay in none.
#include <algorithm>
#include <cmath>

#include "sparse/internal.h"

namespace cadseg::sparse_detail {
namespace {

// Shortest side of face f (0..2, side c runs corner c -> c+1) and the
// longest/shortest ratio.
void shortestSide(const Mesh& m, uint32_t f, int& side, double& ratio) {
  double l[3];
  for (int c = 0; c < 3; ++c) l[c] = norm(m.corner(f, (c + 1) % 3) - m.corner(f, c));
  side = 0;
  for (int c = 1; c < 3; ++c)
    if (l[c] < l[side]) side = c;
  const double lmax = std::max({l[0], l[1], l[2]});
  ratio = l[side] > 0 ? lmax / l[side] : INFINITY;
}

}  // namespace

Patches buildPatches(const Mesh& mesh, const Adjacency& adj, const std::vector<uint8_t>& dense,
                     const std::vector<Vec3>& fnormal, const std::vector<double>& farea, const SparseParams& p) {
  const size_t F = mesh.numFaces();
  Patches P;
  P.patch_of_face.assign(F, -1);
  std::vector<int8_t> needle_side(F, -1);
  for (uint32_t f = 0; f < F; ++f) {
    if (dense[f]) continue;
    int side;
    double ratio;
    shortestSide(mesh, f, side, ratio);
    if (ratio > p.needle_ratio) needle_side[f] = int8_t(side);
  }
  std::vector<uint32_t> stack, members;
  // Pass 0: sparse seeds (paper). Pass 1 (dense_patches): the dense faces
  // left, grown among themselves by the same test.
  for (int pass = 0; pass < 2; ++pass) {
  if (pass == 1) {
    P.num_sparse = P.size();
    if (!p.dense_patches) break;
  }
  for (uint32_t seed = 0; seed < F; ++seed) {
    if ((pass == 0) == bool(dense[seed]) || P.patch_of_face[seed] >= 0 || norm2(fnormal[seed]) == 0) continue;
    const int32_t id = int32_t(P.size());
    members.assign(1, seed);
    P.patch_of_face[seed] = id;
    Vec3 sum = fnormal[seed] * farea[seed];
    double area = farea[seed];
    Vec3 n = fnormal[seed];
    stack.assign(1, seed);
    // Depth-first growth; the order is fixed by face ids and halfedge order.
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      adj.forEachNeighbour(f, [&](uint32_t g, uint32_t he_f, uint32_t) {
        if (P.patch_of_face[g] >= 0) return;
        if (norm2(fnormal[g]) == 0 || dot(fnormal[g], n) <= p.alpha_p) return;
        if (dense[g] && needle_side[f] >= 0 && int(he_f % 3) == needle_side[f]) return;
        P.patch_of_face[g] = id;
        members.push_back(g);
        sum += fnormal[g] * farea[g];
        area += farea[g];
        const Vec3 nn = normalized(sum);
        if (norm2(nn) > 0) n = nn;
        stack.push_back(g);
      });
    }
    std::sort(members.begin(), members.end());
    P.faces.push_back(members);
    P.normal.push_back(norm2(n) > 0 ? n : Vec3{0, 0, 1});
    P.area.push_back(area);
  }
  }
  P.faces.start.shrink_to_fit();
  P.faces.ids.shrink_to_fit();
  P.normal.shrink_to_fit();
  P.area.shrink_to_fit();
  // Patch adjacency, patch by patch (each list sorted, unique).
  P.nbrs.start.reserve(P.size() + 1);
  std::vector<uint32_t> nb;
  for (uint32_t a = 0; a < P.size(); ++a) {
    nb.clear();
    for (uint32_t f : P.faces[a])
      adj.forEachNeighbour(f, [&](uint32_t g, uint32_t, uint32_t) {
        const int32_t b = P.patch_of_face[g];
        if (b >= 0 && uint32_t(b) != a) nb.push_back(uint32_t(b));
      });
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    P.nbrs.push_back(nb);
  }
  P.nbrs.ids.shrink_to_fit();
  return P;
}

}  // namespace cadseg::sparse_detail
