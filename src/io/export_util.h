// Helpers the export encoders share (src/io/export*.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cadseg/mesh.h"
#include "cadseg/pipeline.h"

namespace cadseg::io {

// Throws cadseg::Error unless seg has one region id per face of mesh, each
// -1 or a region index.
void checkSegmentation(const Mesh& mesh, const Segmentation& seg);

// Faces per region id (index = id, ascending face ids), then the faces in no
// region as the last entry (possibly empty).
std::vector<std::vector<uint32_t>> facesByGroup(const Segmentation& seg);

// Shortest decimal text that reads back to the same double.
inline void appendNumber(std::string& s, double v) { fmt::format_to(std::back_inserter(s), "{}", v); }
// s += before + x + sep1 + y + sep2 + z + after, numbers as appendNumber.
inline void appendXyz(std::string& s, const Vec3& v, const char* before, const char* sep1, const char* sep2,
                      const char* after) {
  s += before;
  appendNumber(s, v.x);
  s += sep1;
  appendNumber(s, v.y);
  s += sep2;
  appendNumber(s, v.z);
  s += after;
}

}  // namespace cadseg::io
