// Helpers shared by the tests.
#pragma once
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "cadseg/mesh.h"
#include "mesh_builder.h"  // unitSquare, unitCube, soup, MeshBuilder

namespace cadseg::test {

inline std::string sharedDir() { return CADSEG_SHARED_DIR; }
inline std::string dataDir() { return sharedDir() + "/data"; }
inline bool haveData() { return std::filesystem::is_directory(dataDir() + "/real"); }

// A fresh empty folder under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    static int n = 0;
    path = std::filesystem::temp_directory_path() /
           ("cadseg_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::error_code ec; std::filesystem::remove_all(path, ec); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}
// The whole file ("" when it cannot be read).
inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs a shell command, returns its exit code and captures stdout+stderr.
inline int runCommand(const std::string& cmd, std::string* output = nullptr) {
  std::string full = cmd + " 2>&1";
  FILE* p = popen(full.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::string out;
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  if (output) *output = out;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline std::string cadsegBinary() { return CADSEG_BINARY; }

// True in sanitizer builds (-DCADSEG_SANITIZE=ON), where timing bars do not apply.
inline bool sanitized() {
#ifdef CADSEG_SANITIZED
  return true;
#else
  return false;
#endif
}

}  // namespace cadseg::test
