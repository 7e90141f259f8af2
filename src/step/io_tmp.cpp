// TEMPORARY until main's src/io/write.cpp lands: atomic write and binary STL.
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unistd.h>

#include "cadseg/error.h"
#include "cadseg/mesh.h"

namespace cadseg::step_tmp {

void writeFileAtomic(const std::string& path, std::string_view content) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const std::string tmp = (target.parent_path() / ("." + target.filename().string() + ".tmp" +
                                                   std::to_string(::getpid()) + "_" + std::to_string(counter++)))
                              .string();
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

std::string encodeStlBinary(const Mesh& mesh, std::string_view header) {
  auto putF = [](std::string& s, float f) { s.append(reinterpret_cast<const char*>(&f), 4); };
  std::string s(80, ' ');
  std::memcpy(s.data(), header.data(), std::min<size_t>(header.size(), 80));
  s.reserve(84 + 50 * mesh.numFaces());
  const uint32_t n = uint32_t(mesh.numFaces());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (size_t f = 0; f < mesh.numFaces(); ++f) {
    const Vec3 a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
    const Vec3 nn = normalized(cross(b - a, c - a));
    putF(s, float(nn.x)); putF(s, float(nn.y)); putF(s, float(nn.z));
    for (const Vec3& p : {a, b, c}) { putF(s, float(p.x)); putF(s, float(p.y)); putF(s, float(p.z)); }
    s.append(2, '\0');
  }
  return s;
}

}  // namespace cadseg::step_tmp
