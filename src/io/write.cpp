// Beyond the paper: writers: atomic files, binary STL, coloured PLY, grouped OBJ.
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <unistd.h>

#include "cadseg/error.h"
#include "cadseg/io.h"

namespace cadseg {

void writeFileAtomic(const std::string& path, std::string_view content) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  std::string base = ".";
  base += target.filename().string();
  base += ".tmp";
  base += std::to_string(::getpid());
  base += '_';
  base += std::to_string(counter++);
  const std::string tmp = (target.parent_path() / base).string();
  std::FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw Error(path + ": cannot write (" + std::strerror(errno) + "); check the folder exists and is writable");
  const bool ok = std::fwrite(content.data(), 1, content.size(), fp) == content.size();
  const bool closed = std::fclose(fp) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw Error(path + ": write failed (disk full?)");
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename temporary file into place (" + ec.message() + ")");
  }
}

namespace {
void putF(std::string& s, float f) { s.append(reinterpret_cast<const char*>(&f), 4); }
template <class T>
void putRaw(std::string& s, T v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }
}  // namespace

std::string encodeStlBinary(const Mesh& mesh, std::string_view header) {
  std::string s(80, ' ');
  std::memcpy(s.data(), header.data(), std::min<size_t>(header.size(), 80));
  s.reserve(84 + 50 * mesh.numFaces());
  putRaw<uint32_t>(s, static_cast<uint32_t>(mesh.numFaces()));
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const Vec3 n = faceNormal(mesh, f);
    putF(s, float(n.x)); putF(s, float(n.y)); putF(s, float(n.z));
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = mesh.corner(f, c);
      putF(s, float(p.x)); putF(s, float(p.y)); putF(s, float(p.z));
    }
    s.append(2, '\0');
  }
  return s;
}

void writeStlBinary(const std::string& path, const Mesh& mesh) { writeFileAtomic(path, encodeStlBinary(mesh)); }

std::string encodePly(const Mesh& mesh, const std::vector<uint8_t>& rgb, const std::vector<int32_t>& region,
                      const std::vector<uint8_t>& type, const std::vector<std::string>& comments) {
  const size_t nf = mesh.numFaces();
  if (!rgb.empty() && rgb.size() != 3 * nf)
    throw Error("writePly: colour array has " + std::to_string(rgb.size()) + " bytes, expected 3 per face");
  if ((!region.empty() && region.size() != nf) || (!type.empty() && type.size() != nf))
    throw Error("encodePly: region/type arrays need one entry per face (" + std::to_string(nf) + ")");
  std::string s = "ply\nformat binary_little_endian 1.0\ncomment written by cadseg\n";
  for (const std::string& c : comments) s += "comment " + c + "\n";
  s += "element vertex " + std::to_string(mesh.numVertices()) + "\n";
  s += "property float x\nproperty float y\nproperty float z\n";
  s += "element face " + std::to_string(nf) + "\n";
  s += "property list uchar int vertex_indices\n";
  if (!rgb.empty()) s += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!region.empty()) s += "property int region\n";
  if (!type.empty()) s += "property uchar type\n";
  s += "end_header\n";
  // The exact size: no doubling growth (on a 1M-triangle mesh the string
  // is 25 MB, and a growth step held old and new copies at once).
  const size_t per_face = 1 + 12 + (rgb.empty() ? 0 : 3) + (region.empty() ? 0 : 4) + (type.empty() ? 0 : 1);
  s.reserve(s.size() + 12 * mesh.numVertices() + per_face * nf);
  for (const Vec3& p : mesh.positions) { putF(s, float(p.x)); putF(s, float(p.y)); putF(s, float(p.z)); }
  for (size_t f = 0; f < nf; ++f) {
    putRaw<uint8_t>(s, 3);
    for (uint32_t v : mesh.triangles[f]) putRaw<int32_t>(s, static_cast<int32_t>(v));
    if (!rgb.empty()) s.append(reinterpret_cast<const char*>(&rgb[3 * f]), 3);
    if (!region.empty()) putRaw<int32_t>(s, region[f]);
    if (!type.empty()) putRaw<uint8_t>(s, type[f]);
  }
  return s;
}

void writePly(const std::string& path, const Mesh& mesh, const std::vector<uint8_t>& rgb) {
  writeFileAtomic(path, encodePly(mesh, rgb));
}

void writeObjGroups(const std::string& path, const Mesh& mesh, const std::vector<int32_t>& label,
                    const std::vector<std::string>& names) {
  if (label.size() != mesh.numFaces()) throw Error("writeObjGroups: one label per face expected");
  std::string s = "# written by cadseg: one group per region\n";
  char buf[96];
  for (const Vec3& p : mesh.positions) {
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    s += buf;
  }
  int64_t cur = INT64_MIN;
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    // Faces keep their order; a group line starts each run of one label.
    if (label[f] != cur) {
      cur = label[f];
      const std::string nm = cur >= 0 && size_t(cur) < names.size() ? names[cur]
                             : cur < 0                               ? std::string("unassigned")
                                                                     : "region_" + std::to_string(cur);
      s += "g " + nm + "\n";
    }
    const Tri& t = mesh.triangles[f];
    std::snprintf(buf, sizeof buf, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    s += buf;
  }
  writeFileAtomic(path, s);
}

std::array<uint8_t, 3> regionColor(int64_t id) {
  if (id < 0) return {128, 128, 128};
  // Golden-ratio hue steps give neighbours in id order distinct colours.
  const double h = std::fmod(0.13 + 0.618033988749895 * double(id), 1.0) * 6.0;
  const double s = (id % 3 == 0) ? 0.85 : (id % 3 == 1 ? 0.65 : 0.75), v = (id % 2) ? 0.95 : 0.8;
  const int i = int(h) % 6;
  const double fr = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * fr), t = v * (1 - s * (1 - fr));
  double r = 0, g = 0, b = 0;
  switch (i) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {uint8_t(r * 255 + 0.5), uint8_t(g * 255 + 0.5), uint8_t(b * 255 + 0.5)};
}

}  // namespace cadseg
