// Beyond the paper: the deterministic stride subsample that bounds a fit's
// work (fitCylinder and fitCone's max_points, §4's blend checks).
#pragma once
#include <cstddef>
#include <vector>

#include "cadseg/vec.h"

namespace cadseg::fit {

// At most cap points of pts (cap >= 1): all when there are no more, else
// those at k * size / cap for k < cap; their normals alongside when nrm
// has one per point.
inline void subsample(const std::vector<Vec3>& pts, const std::vector<Vec3>& nrm, size_t cap,
                      std::vector<Vec3>& p_out, std::vector<Vec3>& n_out) {
  if (pts.size() <= cap) {
    p_out = pts;
    n_out = nrm;
    return;
  }
  p_out.clear();
  n_out.clear();
  for (size_t k = 0; k < cap; ++k) {
    const size_t i = k * pts.size() / cap;
    p_out.push_back(pts[i]);
    if (nrm.size() == pts.size()) n_out.push_back(nrm[i]);
  }
}

}  // namespace cadseg::fit
