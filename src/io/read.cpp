// Beyond the paper: reading a mesh file: format detection and the file image.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "readers.h"

namespace cadseg {

const char* toString(MeshFormat f) {
  switch (f) {
    case MeshFormat::StlBinary: return "stl-binary";
    case MeshFormat::StlAscii: return "stl-ascii";
    case MeshFormat::Obj: return "obj";
    case MeshFormat::Ply: return "ply";
    case MeshFormat::Off: return "off";
    default: return "auto";
  }
}

namespace io {

void appendFan(const uint32_t* ids, size_t n, uint32_t source, ReadResult& out) {
  for (size_t j = 1; j + 1 < n; ++j) {
    out.mesh.triangles.push_back({ids[0], ids[j], ids[j + 1]});
    out.source_face.push_back(source);
  }
}

}  // namespace io

namespace {

std::string lowerExt(const std::string& name) {
  std::string e = std::filesystem::path(name).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

MeshFormat sniff(std::string_view d, const std::string& name) {
  const std::string e = lowerExt(name);
  if (e == ".stl") return MeshFormat::StlBinary;  // binary vs ASCII decided by the STL reader
  if (e == ".obj") return MeshFormat::Obj;
  if (e == ".ply") return MeshFormat::Ply;
  if (e == ".off") return MeshFormat::Off;
  if (d.substr(0, 4) == "ply\n" || d.substr(0, 5) == "ply\r\n") return MeshFormat::Ply;
  if (d.substr(0, 3) == "OFF" || d.substr(0, 4) == "COFF" || d.substr(0, 4) == "NOFF") return MeshFormat::Off;
  if (d.find("\nv ") != std::string_view::npos && d.find("\nf ") != std::string_view::npos) return MeshFormat::Obj;
  return MeshFormat::StlBinary;
}

}  // namespace

ReadResult readMeshFromMemory(std::string_view data, const std::string& name, const ReadOptions& opt) {
  MeshFormat f = opt.format == MeshFormat::Auto ? sniff(data, name) : opt.format;
  switch (f) {
    case MeshFormat::Obj: return io::readObj(data, name, opt);
    case MeshFormat::Ply: return io::readPly(data, name, opt);
    case MeshFormat::Off: return io::readOff(data, name, opt);
    default: return io::readStl(data, name, opt);
  }
}

ReadResult readMesh(const std::string& path, const ReadOptions& opt) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder; give a mesh file");
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (!fp) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  // One allocation and one read: the STL hot path.
  std::string data;
  if (std::fseek(fp, 0, SEEK_END) == 0) {
    const long size = std::ftell(fp);
    std::rewind(fp);
    if (size > 0) data.resize(static_cast<size_t>(size));
    data.resize(std::fread(data.data(), 1, data.size(), fp));
  }
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, fp)) > 0) data.append(buf, n);  // grew, or not seekable
  const bool bad = std::ferror(fp);
  std::fclose(fp);
  if (bad) throw Error(path + ": read error");
  return readMeshFromMemory(data, path, opt);
}

}  // namespace cadseg
