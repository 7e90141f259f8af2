// Paper §5.1: the solid angle of a mesh triangle clipped to the ball, exact
// (the chords by Van Oosterom–Strackee, each circle arc's circular segment
// in closed form); see curvature.cpp for why Ω gives A_in.
#include "dense/solid_angle.h"

#include <algorithm>

namespace cadseg::dense {

namespace {

constexpr double kPi = std::numbers::pi;

enum class Kind : uint8_t { Vertex, Entry, Exit };

}  // namespace

void clippedSolidAngle(AngleSum& acc, const Vec3& A, const Vec3& B, const Vec3& C, const Vec3& n, double r) {
  const double d = dot(n, A);  // signed distance of the plane from the centre
  const double ad = std::abs(d);
  if (ad >= r || ad <= 1e-12 * r) return;  // plane misses the ball / passes through P (flux 0)
  const double r2 = r * r;
  const Vec3 V[3] = {A, B, C};
  const double L2[3] = {norm2(A), norm2(B), norm2(C)};
  const bool in[3] = {L2[0] < r2, L2[1] < r2, L2[2] < r2};
  if (in[0] && in[1] && in[2]) {
    solidAngleL(acc, A, B, C, std::sqrt(L2[0]), std::sqrt(L2[1]), std::sqrt(L2[2]));
    return;
  }

  Vec3 pts[9];
  double len[9];
  Kind kind[9];
  int m = 0;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    const Vec3& V0 = V[k];
    if (in[k]) { pts[m] = V0; len[m] = std::sqrt(L2[k]); kind[m++] = Kind::Vertex; }
    if (in[k] && in[k1]) continue;
    const Vec3 D = V[k1] - V0;
    const double qa = norm2(D), qb = dot(V0, D), qc = L2[k] - r2;
    const double disc = qb * qb - qa * qc;
    if (!(qa > 0) || !(disc > 0)) continue;
    const double s = std::sqrt(disc);
    const double t1 = (-qb - s) / qa, t2 = (-qb + s) / qa;
    if (in[k]) {
      pts[m] = V0 + D * std::clamp(t2, 0.0, 1.0); len[m] = r; kind[m++] = Kind::Exit;
    } else if (in[k1]) {
      pts[m] = V0 + D * std::clamp(t1, 0.0, 1.0); len[m] = r; kind[m++] = Kind::Entry;
    } else if (t1 > 0 && t2 < 1) {
      pts[m] = V0 + D * t1; len[m] = r; kind[m++] = Kind::Entry;
      pts[m] = V0 + D * t2; len[m] = r; kind[m++] = Kind::Exit;
    }
  }
  const Vec3 Cc = n * d;  // centre of the circle plane ∩ sphere
  const double sgn = d > 0 ? 1.0 : -1.0;
  const double cap = 1.0 - ad / r;  // solid angle per radian of a sector of that circle
  if (m == 0) {
    // No crossing: the disk lies wholly inside the triangle or misses it.
    const bool inside = dot(cross(B - A, Cc - A), n) >= 0 && dot(cross(C - B, Cc - B), n) >= 0 &&
                        dot(cross(A - C, Cc - C), n) >= 0;
    if (inside) acc.plain += sgn * 2.0 * kPi * cap;
    return;
  }
  for (int i = 1; i + 1 < m; ++i) solidAngleL(acc, pts[0], pts[i], pts[i + 1], len[0], len[i], len[i + 1]);
  const double eps2 = 1e-24 * r2;
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    if (kind[i] != Kind::Exit || kind[j] != Kind::Entry) continue;
    const Vec3 u = pts[i] - Cc, v = pts[j] - Cc;
    if (norm2(u - v) <= eps2) continue;  // touches at one point (a vertex on the sphere)
    double phi = std::atan2(dot(n, cross(u, v)), dot(u, v));
    if (phi < 0) phi += 2.0 * kPi;
    // Circular segment = sector (Cc, arc) minus triangle (Cc, exit, entry).
    acc.plain += sgn * phi * cap;
    solidAngleL(acc, Cc, pts[i], pts[j], ad, r, r, -1);
  }
}

}  // namespace cadseg::dense
