// Beyond the paper: an orthonormal frame around a direction, shared by the
// fits (src/fit), primitive evaluation and the synthetic builder (src/synth).
#pragma once
#include <cmath>

#include "cadseg/vec.h"

namespace cadseg::fit {

struct PerpendicularPair {
  Vec3 e1, e2;  // unit, perpendicular to each other and to a
};

// For a unit vector a: e1 = normalized(a x t), e2 = a x e1, with t the x
// axis unless |a.x| >= 0.9 (then the y axis), so that e1 never degenerates.
// Axis-aligned a gives axis-aligned e1, e2 (exact coordinates). (a, e1, e2)
// is right-handed. a = 0 gives e1 = e2 = 0.
inline PerpendicularPair perpendicularPair(const Vec3& a) {
  const Vec3 t = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(a, t));
  return {e1, cross(a, e1)};
}

}  // namespace cadseg::fit
