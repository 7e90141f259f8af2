// `cadseg batch`: the progress lines and the summary table (see batch_pool.h).
#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

#include "batch_pool.h"

namespace cadseg::cli {
namespace {

using Json = nlohmann::json;

constexpr const char* kKeys[] = {"seg_miou", "type_acc", "recall80", "precision80", "rand_index"};

struct Group {
  size_t parts = 0, ok = 0, error = 0, labelled = 0, triangles = 0, regions = 0;
  double seconds = 0;
  double sums[5] = {0, 0, 0, 0, 0};
};

void add(Group& g, const Json& j) {
  g.parts++;
  const bool ok = j.value("status", "") == "ok";
  (ok ? g.ok : g.error)++;
  if (j.contains("seconds") && j["seconds"].is_number()) g.seconds += j["seconds"].get<double>();
  if (!ok) return;
  g.triangles += j.value("triangles", size_t(0));
  g.regions += j.value("regions", size_t(0));
  const Json& s = j["scores"];
  if (!s.is_object()) return;
  g.labelled++;
  for (int k = 0; k < 5; ++k) g.sums[k] += s.value(kKeys[k], 0.0);
}

std::string row(const std::string& name, const Group& g) {
  std::string r = fmt::format("{:<12} {:>6} {:>6} {:>6} {:>11} {:>8} {:>10.1f} {:>8}", name, g.parts, g.ok, g.error,
                              g.triangles, g.regions, g.seconds, g.labelled);
  for (int k = 0; k < 5; ++k)
    r += g.labelled ? fmt::format(" {:>11.4f}", g.sums[k] / double(g.labelled)) : fmt::format(" {:>11}", "-");
  return r + "\n";
}

}  // namespace

std::string batchSummary(const std::vector<std::string>& lines) {
  std::map<std::string, Group> groups;
  Group all;
  for (const std::string& l : lines) {
    const Json j = Json::parse(l, nullptr, false);
    if (j.is_discarded()) continue;
    add(groups[j.value("group", "")], j);
    add(all, j);
  }
  std::string s = fmt::format("{:<12} {:>6} {:>6} {:>6} {:>11} {:>8} {:>10} {:>8}", "group", "parts", "ok", "error",
                              "triangles", "regions", "seconds", "labelled");
  for (const char* k : kKeys) s += fmt::format(" {:>11}", k);
  s += "\n";
  for (const auto& [name, g] : groups) s += row(name.empty() ? "(top)" : name, g);
  if (groups.size() > 1) s += row("ALL", all);
  s += "(score columns: means over the labelled parts, as bench/quality.sh's MEAN rows)\n";
  return s;
}

std::string progressLine(size_t k, size_t n, const std::string& line) {
  const Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded()) return fmt::format("[{}/{}] unreadable line: {}", k, n, line);
  const std::string head = fmt::format("[{}/{}] {}: ", k, n, j.value("part", "?"));
  const double sec = j.contains("seconds") && j["seconds"].is_number() ? j["seconds"].get<double>() : 0.0;
  if (j.value("status", "") != "ok") return head + "error: " + j.value("error", "?");
  std::string s = fmt::format("{}ok, {} triangles, {} regions, {:.2f} s", head, j.value("triangles", size_t(0)),
                              j.value("regions", size_t(0)), sec);
  if (j["scores"].is_object()) s += fmt::format(", seg_miou {:.4f}", j["scores"].value("seg_miou", 0.0));
  return s;
}

}  // namespace cadseg::cli
