// Beyond the paper: the filleted block fixture (the §5 dense acceptance part: fillets, sphere
// corners, boss with torus fillet, countersunk hole) and rigid transforms
// of fixtures, with exact ground truth (issue 2 item 6).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "cadseg/synth.h"
#include "fixture_util.h"

namespace cadseg {

using namespace synth;

Fixture transformed(Fixture f, const Vec3& axis0, double angle, const Vec3& shift) {
  const Vec3 k = normalized(axis0);
  require(norm(k) > 0 || angle == 0, "transformed: the rotation axis must not be zero");
  const double c = std::cos(angle), s = std::sin(angle);
  auto rot = [&](const Vec3& v) { return v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c)); };
  for (Vec3& p : f.mesh.positions) p = rot(p) + shift;
  for (Primitive& p : f.segment_prim) {
    switch (p.type) {
      case SurfaceType::Plane:
        p.axis = rot(p.axis);
        p.point = rot(p.point) + shift;
        p.offset = dot(p.axis, p.point);
        break;
      case SurfaceType::Freeform: break;
      default:
        p.point = rot(p.point) + shift;
        p.axis = rot(p.axis);
        break;
    }
  }
  return f;
}

namespace {

// The boss on the top face (z = L[2]): cylinder, torus fillet, top plane;
// its base circle becomes a hole of the top face, h the blend edge length.
void addBoss(Builder& b, const FilletBlockParams& p, const double L[3], double R, double h, int top_surf,
             std::vector<std::vector<Vec3>>& top_holes) {
  const double Z = L[2], cx = 0.5 * L[0], cy = 0.5 * L[1];
  const double rb = p.boss_radius, bh = p.boss_height, bf = p.boss_fillet;
  require(rb > bf && bf > 0 && bh > bf && p.boss_facets >= 8, "boss needs radius > fillet > 0, height > fillet");
  require(rb < 0.5 * std::min(L[0], L[1]) - R, "boss must fit inside the top face");
  const int nb = p.boss_facets;
  const double zt = Z + bh - bf, Rmaj = rb - bf;
  const auto base = circle({cx, cy, Z}, kX, kY, rb, nb);
  const auto ring2 = circle({cx, cy, zt}, kX, kY, rb, nb);
  top_holes.push_back(base);
  wall(b, b.surface(cylinderPrim({cx, cy, Z}, kZ, rb), 2 * kPi * rb * (bh - bf)), +1, {base, ring2});
  const int mt = std::max(2, static_cast<int>(std::ceil(0.5 * kPi * bf / h)));
  const int ts = b.surface(torusPrim({cx, cy, zt}, kZ, Rmaj, bf), 2 * kPi * bf * (Rmaj * 0.5 * kPi + bf));
  const int tf = b.face(ts, +1);
  std::vector<Vec3> prev = ring2;
  for (int j = 1; j <= mt; ++j) {
    const double ph = 0.5 * kPi * j / mt;
    const double rho = Rmaj + bf * std::cos(ph), z = zt + bf * std::sin(ph);
    std::vector<Vec3> ring(static_cast<size_t>(nb));
    for (int i = 0; i < nb; ++i) {
      const double t = 2 * kPi * i / nb;
      ring[static_cast<size_t>(i)] = {cx + rho * std::cos(t), cy + rho * std::sin(t), z};
    }
    b.strip(tf, prev, ring, true);
    prev = std::move(ring);
  }
  planeFace(b, kZ, {cx, cy, Z + bh}, kPi * Rmaj * Rmaj, prev);
  b.addArea(top_surf, -kPi * rb * rb);
}

// The 90 degree countersunk through hole at x = hole_x: cone and cylinder.
void addCountersunkHole(Builder& b, const FilletBlockParams& p, const double L[3], double R, int top_surf,
                        int bottom_surf, std::vector<std::vector<Vec3>>& top_holes,
                        std::vector<std::vector<Vec3>>& bottom_holes) {
  const double Z = L[2], cx = 0.5 * L[0], cy = 0.5 * L[1];
  const double hx = p.hole_x, r = p.hole_radius, Rc = p.countersink_radius, depth = Rc - r;  // 90°
  require(r > 0 && Rc > r && depth < Z && p.hole_facets >= 8, "countersink needs 0 < hole radius < countersink radius");
  require(hx - Rc > R && hx + Rc < L[0] - R && Rc < cy - R, "countersunk hole must fit inside the top face");
  if (p.boss) require(std::fabs(hx - cx) > Rc + p.boss_radius, "countersunk hole must not touch the boss");
  const int nh = p.hole_facets;
  const auto t = circle({hx, cy, Z}, kX, kY, Rc, nh), mid = circle({hx, cy, Z - depth}, kX, kY, r, nh),
             bt = circle({hx, cy, 0}, kX, kY, r, nh);
  const int cone = b.surface(conePrim({hx, cy, Z - Rc}, kZ, 0.25 * kPi), kPi * (Rc + r) * std::sqrt(2.0) * depth);
  b.strip(b.face(cone, -1), mid, t, true);
  wall(b, b.surface(cylinderPrim({hx, cy, 0}, kZ, r), 2 * kPi * r * (Z - depth)), -1, {bt, mid});
  top_holes.push_back(t);
  bottom_holes.push_back(bt);
  b.addArea(top_surf, -kPi * Rc * Rc);
  b.addArea(bottom_surf, -kPi * r * r);
}

}  // namespace

// ------------------------------------------------------------------ blends

Fixture filletedBlock(const FilletBlockParams& p) {
  const double L[3] = {p.size_x, p.size_y, p.size_z};
  const double R = p.fillet;
  const int m = p.fillet_rows;
  require(R > 0 && m >= 1, "fillet radius must be positive and fillet_rows >= 1");
  for (double l : L) require(l > 2 * R, "block sides must exceed twice the fillet radius");
  const double h = p.edge > 0 ? p.edge : R * (kPi / 2) / m;
  int nal[3];
  for (int a = 0; a < 3; ++a) nal[a] = std::max(1, static_cast<int>(std::ceil((L[a] - 2 * R) / h)));
  auto cc = [&](int a, int s) { return s < 0 ? R : L[a] - R; };          // corner centre coordinate
  auto along = [&](int a, int i) { return lerpAt(R, L[a] - R, i, nal[a]); };
  auto blend = [&](const Vec3& C, const int s[3], const int w[3]) { return octantPoint(C, R, s, w); };

  Builder b;
  // Plane faces first (ids 0..5: -x +x -y +y -z +z); triangulated at the end.
  int plane_s[3][2], plane_f[3][2];
  std::vector<Vec3> plane_pts[3][2];
  for (int a = 0; a < 3; ++a)
    for (int si = 0; si < 2; ++si) {
      Vec3 nrm{0, 0, 0};
      nrm[a] = si ? 1 : -1;
      Vec3 pt{0, 0, 0};
      pt[a] = si ? L[a] : 0;
      const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
      plane_s[a][si] = b.surface(planePrim(nrm, pt), (L[b1] - 2 * R) * (L[b2] - 2 * R));
      plane_f[a][si] = b.face(plane_s[a][si]);
    }
  // Twelve fillets: along axis a, on the side (s1, s2) of the other two axes.
  for (int a = 0; a < 3; ++a) {
    const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        Vec3 axis_pt{0, 0, 0}, dir{0, 0, 0};
        axis_pt[a1] = cc(a1, s1);
        axis_pt[a2] = cc(a2, s2);
        dir[a] = 1;
        const int fs = b.surface(cylinderPrim(axis_pt, dir, R), 0.5 * kPi * R * (L[a] - 2 * R));
        const int ff = b.face(fs, +1);
        std::vector<std::vector<Vec3>> rows(static_cast<size_t>(m) + 1);
        for (int k = 0; k <= m; ++k)
          for (int i = 0; i <= nal[a]; ++i) {
            Vec3 C{0, 0, 0};
            C[a] = along(a, i);
            C[a1] = cc(a1, s1);
            C[a2] = cc(a2, s2);
            int s[3] = {1, 1, 1}, w[3] = {0, 0, 0};
            s[a1] = s1;
            s[a2] = s2;
            w[a1] = m - k;
            w[a2] = k;
            rows[static_cast<size_t>(k)].push_back(blend(C, s, w));
          }
        for (int k = 0; k < m; ++k) b.strip(ff, rows[static_cast<size_t>(k)], rows[static_cast<size_t>(k) + 1], false);
        // Row m - k = 0 lies on the a1 face, row m on the a2 face.
        for (const Vec3& q : rows.front()) plane_pts[a1][s1 > 0].push_back(q);
        for (const Vec3& q : rows.back()) plane_pts[a2][s2 > 0].push_back(q);
      }
  }
  // Eight spherical corners (octants of radius R).
  for (int s0 : {-1, 1})
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        const int s[3] = {s0, s1, s2};
        const Vec3 C{cc(0, s0), cc(1, s1), cc(2, s2)};
        const int cs = b.surface(spherePrim(C, R), 0.5 * kPi * R * R);
        octantPatch(b, b.face(cs, +1), C, R, s, m);
      }
  // Boss (cylinder, torus fillet, top plane) and countersunk hole.
  std::vector<std::vector<Vec3>> top_holes, bottom_holes;
  if (p.boss) addBoss(b, p, L, R, h, plane_s[2][1], top_holes);
  if (p.countersunk_hole) addCountersunkHole(b, p, L, R, plane_s[2][1], plane_s[2][0], top_holes, bottom_holes);
  // Plane faces: their boundary is the fillets' tangent rows, in angular
  // order around the face centre (the inset rectangle is convex).
  for (int a = 0; a < 3; ++a)
    for (int si = 0; si < 2; ++si) {
      std::vector<Vec3> pts = plane_pts[a][si];
      const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
      const double c1 = 0.5 * L[a1], c2 = 0.5 * L[a2];
      std::sort(pts.begin(), pts.end(), [&](const Vec3& u, const Vec3& v) {
        return std::atan2(u[a2] - c2, u[a1] - c1) < std::atan2(v[a2] - c2, v[a1] - c1);
      });
      pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
      const auto& holes = a == 2 ? (si ? top_holes : bottom_holes) : std::vector<std::vector<Vec3>>{};
      b.planar(plane_f[a][si], pts, holes);
    }
  std::string name = p.boss ? (p.countersunk_hole ? "filleted_block" : "filleted_block_s5")
                            : (p.countersunk_hole ? "filleted_block_plain_csk" : "filleted_block_plain");
  return b.finish(name);
}

}  // namespace cadseg
