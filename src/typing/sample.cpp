// Vertex samples and fit tolerances of the typing passes (beyond the paper).
#include "typing/sample.h"

#include <algorithm>

namespace cadseg::typing {

Sample sampleFaces(const Mesh& m, const FaceMetrics& fm, const std::vector<uint32_t>& faces) {
  Sample s;
  // Unique vertices in increasing id order, found with a per-thread slot
  // array over the mesh's vertices (reset after use) instead of sorting
  // every corner.
  thread_local std::vector<uint32_t> slot;
  if (slot.size() < m.positions.size()) slot.resize(m.positions.size(), kNone);
  std::vector<uint32_t> verts;
  verts.reserve(faces.size() + 2);
  for (uint32_t f : faces)
    for (uint32_t v : m.triangles[f])
      if (slot[v] == kNone) {
        slot[v] = 0;
        verts.push_back(v);
      }
  std::sort(verts.begin(), verts.end());
  for (size_t i = 0; i < verts.size(); ++i) slot[verts[i]] = uint32_t(i);
  s.pts.resize(verts.size());
  s.nrm.assign(verts.size(), Vec3{});
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t i = 0; i < verts.size(); ++i) {
    const Vec3& p = m.positions[verts[i]];
    s.pts[i] = p;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  s.size = verts.empty() ? 0 : norm(hi - lo);
  for (uint32_t f : faces) {
    // The unnormalized area vector weights the vertex normals (not in the table).
    const Vec3& a = m.corner(f, 0);
    const Vec3 n2 = cross(m.corner(f, 1) - a, m.corner(f, 2) - a);  // 2 x area x normal
    s.area += fm.area[f];
    for (uint32_t v : m.triangles[f]) s.nrm[slot[v]] += n2;
  }
  for (uint32_t v : verts) slot[v] = kNone;
  for (Vec3& n : s.nrm) n = normalized(n);
  return s;
}

double maxDeviation(const Mesh& m, const std::vector<uint32_t>& faces, const Primitive& prim, double limit) {
  double dev = 0;
  for (uint32_t f : faces)
    for (uint32_t v : m.triangles[f]) {
      dev = std::max(dev, distanceTo(prim, m.positions[v]));
      if (dev > limit) return dev;
    }
  return dev;
}

size_t deepInteriorVertices(const Mesh& m, const std::vector<uint32_t>& faces) {
  // Per vertex (a per-thread array, reset after use): 1 a vertex of the
  // faces, 3 on the rim, 2 next to it. Edges as sorted 64-bit keys.
  enum : uint8_t { kOut = 0, kIn = 1, kNear = 2, kRim = 3 };
  thread_local std::vector<uint8_t> state;
  if (state.size() < m.positions.size()) state.resize(m.positions.size(), kOut);
  std::vector<uint64_t> edges;
  std::vector<uint32_t> verts;
  edges.reserve(3 * faces.size());
  for (uint32_t f : faces)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = m.triangles[f][c], b = m.triangles[f][(c + 1) % 3];
      edges.push_back(uint64_t(std::min(a, b)) << 32 | std::max(a, b));
      if (state[a] == kOut) state[a] = kIn, verts.push_back(a);
    }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {  // the rim: edges in one face only
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) state[uint32_t(edges[i] >> 32)] = state[uint32_t(edges[i])] = kRim;
    i = j;
  }
  for (uint64_t e : edges) {  // the rim's neighbours
    const uint32_t a = uint32_t(e >> 32), b = uint32_t(e);
    if (state[a] == kRim && state[b] == kIn) state[b] = kNear;
    else if (state[b] == kRim && state[a] == kIn) state[a] = kNear;
  }
  size_t deep = 0;
  for (uint32_t v : verts) {
    if (state[v] == kIn) ++deep;
    state[v] = kOut;
  }
  return deep;
}

double tolerance(const TypingParams& p, double size) { return std::max(p.fit_abs_tol, p.fit_rel_tol * size); }

double exactTolerance(const TypingParams& p, double size) {
  return std::max(p.exact_abs_tol, p.row_fit_rel_tol * size);
}

size_t minPoints(SurfaceType t) {
  switch (t) {
    case SurfaceType::Plane: return 3;
    case SurfaceType::Cylinder: return 7;
    case SurfaceType::Cone: return 8;
    case SurfaceType::Sphere: return 6;
    case SurfaceType::Torus: return 10;
    default: return 0;
  }
}

std::optional<FitResult> fitType(SurfaceType t, const Sample& s, const Vec3& axis_hint) {
  switch (t) {
    case SurfaceType::Plane: return fitPlane(s.pts);
    case SurfaceType::Cylinder: return fitCylinder(s.pts, s.nrm, axis_hint);
    case SurfaceType::Cone: return fitCone(s.pts, s.nrm, axis_hint);
    case SurfaceType::Sphere: return fitSphere(s.pts);
    case SurfaceType::Torus: return fitTorus(s.pts, s.nrm);
    default: return std::nullopt;
  }
}

}  // namespace cadseg::typing
