// Surface types, fitted primitives and regions shared by every stage.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "cadseg/vec.h"

namespace cadseg {

enum class SurfaceType : uint8_t { Plane, Cylinder, Cone, Sphere, Torus, Freeform };
const char* toString(SurfaceType t);
std::optional<SurfaceType> parseSurfaceType(std::string_view s);

// A fitted analytic surface. Field use by type:
//   Plane:    axis = unit normal, offset = d with dot(axis, x) = d
//   Cylinder: point = a point on the axis, axis = unit direction, radius
//   Cone:     point = apex, axis = unit direction from apex into the surface,
//             angle = half-angle (radians)
//   Sphere:   point = centre, radius
//   Torus:    point = centre, axis = unit axis, radius = major, radius2 = minor
//             (a negative major radius: the inner "lemon" sheet of a spindle
//             torus, minor > |major|)
//   Freeform: nothing
struct Primitive {
  SurfaceType type = SurfaceType::Freeform;
  Vec3 point{};
  Vec3 axis{};
  double radius = 0, radius2 = 0, angle = 0, offset = 0;
};

// Unsigned distance from p to the primitive's surface (infinite surfaces).
double distanceTo(const Primitive& prim, const Vec3& p);
// Unit surface normal at the point of the primitive closest to p (sign not
// meaningful); zero for freeform.
Vec3 normalAt(const Primitive& prim, const Vec3& p);

struct Region {
  uint32_t id = 0;
  SurfaceType type = SurfaceType::Freeform;
  std::vector<uint32_t> faces;  // ascending face ids
  Primitive fit;                // type Freeform when nothing fits
  double rms = 0;               // RMS distance of the region's vertices to fit
  double area = 0;
};

}  // namespace cadseg
