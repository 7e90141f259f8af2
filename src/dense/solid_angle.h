// Private (src/dense): the exact solid angle of a triangle clipped to a
// ball (paper §5.1's A_in, as curvature.cpp derives it), summed over the
// triangles of a ball with one atan2 per sum.
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>

#include "cadseg/vec.h"

namespace cadseg::dense {

// A sum of angles 2·atan2(y, x) (Van Oosterom–Strackee solid angles) and of
// plain terms, with one atan2 at the end instead of one per term: each
// atan2(y, x) is the argument of x + iy, so their sum is the argument of the
// product of those numbers plus 2π for each time the product crosses the
// negative real axis (counted from the signs of the imaginary parts). One
// atan2 took as long as the rest of a triangle's clipping (bench/README.md).
struct AngleSum {
  double re = 1, im = 0;  // the product, renormalised by powers of two
  double plain = 0;       // terms that are not such angles
  int64_t turns = 0;      // whole turns of the product's argument
  // Adds atan2(y, x); nothing where y == 0 and x <= 0 (a degenerate
  // triangle seen edge-on: solid angle 0).
  void addAtan2(double y, double x) {
    if (y == 0 && x <= 0) return;
    const double s = 1.0 / (std::abs(x) + std::abs(y));
    const double wx = x * s, wy = y * s;
    const double pr = re * wx - im * wy, pi = re * wy + im * wx;
    if (im >= 0 && wy > 0 && pi < 0) ++turns;        // the sum passed +π
    else if (im < 0 && wy < 0 && pi >= 0) --turns;   // ... or -π
    re = pr;
    im = pi;
    if (std::abs(re) + std::abs(im) < 0x1p-256) re *= 0x1p256, im *= 0x1p256;  // exact
  }
  double total() const { return 2.0 * (std::atan2(im, re) + 2.0 * std::numbers::pi * double(turns)) + plain; }
};

// Adds to acc the solid angle of (a, b, c) seen from the origin, positive
// when a·(b×c) > 0, i.e. when the triangle's a→b→c normal points away from
// the origin; la, lb, lc its corners' lengths; sign -1 subtracts it.
inline void solidAngleL(AngleSum& acc, const Vec3& a, const Vec3& b, const Vec3& c, double la, double lb, double lc,
                        double sign = 1) {
  const double num = dot(a, cross(b, c));
  const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  acc.addAtan2(sign * num, den);
}

// Adds to acc the flux of x/|x|³ through triangle (A, B, C) ∩ ball(0, r);
// A, B, C relative to the ball's centre, n the triangle's unit normal
// (A→B→C counter-clockwise about n).
void clippedSolidAngle(AngleSum& acc, const Vec3& A, const Vec3& B, const Vec3& C, const Vec3& n, double r);

}  // namespace cadseg::dense
