// Beyond the paper: the parts of a batch run (cadseg/batch.h): a folder's meshes or a manifest's.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>

#include "cadseg/batch.h"
#include "cadseg/error.h"

namespace cadseg {
namespace {

namespace fs = std::filesystem;

bool isMesh(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const std::string fn = p.filename().string();
  return !fn.empty() && fn[0] != '.' && (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off");
}

// rel: the mesh's path relative to the folder or manifest, as given.
BatchPart makePart(const fs::path& mesh, const fs::path& rel) {
  BatchPart p;
  p.mesh_path = mesh.string();
  std::vector<std::string> comps;
  for (const fs::path& c : rel.lexically_normal().relative_path())
    if (c != "." && c != ".." && !c.empty()) comps.push_back(c.string());
  if (comps.empty()) comps.push_back(mesh.filename().string());
  comps.back() = fs::path(comps.back()).stem().string();
  for (size_t i = 0; i < comps.size(); ++i) p.name += (i ? "." : "") + comps[i];
  if (comps.size() > 1) p.group = comps[0];
  const fs::path gt = mesh.parent_path() / (mesh.stem().string() + ".gt.txt");
  std::error_code ec;
  if (fs::is_regular_file(gt, ec)) p.gt_path = gt.string();
  return p;
}

std::vector<std::pair<fs::path, fs::path>> folderMeshes(const fs::path& dir) {
  std::vector<std::pair<fs::path, fs::path>> out;  // (path, relative)
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw Error(dir.string() + ": cannot read the folder (" + ec.message() + ")");
  for (; it != end; it.increment(ec)) {
    if (ec) throw Error(dir.string() + ": cannot list the folder (" + ec.message() + ")");
    const std::string fn = it->path().filename().string();
    if (it->is_directory(ec) && !fn.empty() && fn[0] == '.') {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec) && isMesh(it->path())) out.emplace_back(it->path(), it->path().lexically_relative(dir));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second.generic_string() < b.second.generic_string(); });
  return out;
}

std::vector<std::pair<fs::path, fs::path>> manifestMeshes(const fs::path& manifest) {
  std::ifstream in(manifest);
  if (!in) throw Error(manifest.string() + ": cannot read the manifest; check the path");
  std::vector<std::pair<fs::path, fs::path>> out;
  const fs::path base = manifest.parent_path();
  for (std::string line; std::getline(in, line);) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    size_t b = 0;
    while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
    if (b == line.size()) continue;
    const fs::path rel(line.substr(b));
    out.emplace_back(rel.is_absolute() ? rel : (base / rel).lexically_normal(), rel);
  }
  return out;
}

}  // namespace

std::vector<BatchPart> listBatchParts(const std::string& manifest_or_dir) {
  std::error_code ec;
  const fs::path src(manifest_or_dir);
  const bool is_dir = fs::is_directory(src, ec);
  if (!is_dir && !fs::is_regular_file(src, ec))
    throw Error(manifest_or_dir + ": no such folder or manifest; give a folder of meshes or a text file listing them");
  const auto meshes = is_dir ? folderMeshes(src) : manifestMeshes(src);
  if (meshes.empty())
    throw Error(manifest_or_dir + (is_dir ? ": no mesh (.stl, .obj, .ply, .off) in the folder"
                                          : ": the manifest lists no mesh (one path per line)"));
  std::vector<BatchPart> parts;
  std::map<std::string, std::string> seen;  // name -> mesh
  for (const auto& [path, rel] : meshes) {
    BatchPart p = makePart(path, rel);
    auto [it, fresh] = seen.emplace(p.name, p.mesh_path);
    if (!fresh)
      throw Error(manifest_or_dir + ": '" + it->second + "' and '" + p.mesh_path + "' both give the part name '" +
                  p.name + "'; rename one or list them in a manifest");
    parts.push_back(std::move(p));
  }
  return parts;
}

}  // namespace cadseg
