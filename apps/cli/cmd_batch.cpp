// `cadseg batch MANIFEST_OR_DIR -o OUTDIR`: segments many parts with a
// process pool (batch_pool.cpp), resumable, one JSON line per part
// (cadseg/batch.h), a summary table at the end.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "batch_pool.h"
#include "cadseg/batch.h"
#include "cadseg/error.h"
#include "cadseg/export.h"
#include "cadseg/io.h"
#include "cli.h"
#include "params.h"

namespace cadseg::cli {
namespace {

struct BatchCliOptions {
  std::string input, out_dir, shard;
  std::vector<std::string> formats;
  ParamOptions params;
  int jobs = 0, threads = 1;
  double timeout = 0, weld_tolerance = 0;
  uint64_t max_triangles = 100'000'000;
  bool quiet = false, retry_errors = false;
} g;

// "--shard i/n" -> (i, n); (0, 1) when not given.
std::pair<size_t, size_t> parseShard(const std::string& s) {
  if (s.empty()) return {0, 1};
  size_t i = 0, n = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%zu/%zu%c", &i, &n, &extra) != 2 || n == 0 || i >= n)
    throw Error("--shard '" + s + "': expected i/n with 0 <= i < n (e.g. 0/4 .. 3/4)");
  return {i, n};
}

int runBatch() {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  BatchOptions opt;
  opt.params = resolveParams(g.params);
  opt.params.threads = g.threads;
  parseExportFormats(g.formats);  // unknown names fail before any work
  opt.formats = g.formats;
  opt.weld_tolerance = g.weld_tolerance;
  opt.max_triangles = g.max_triangles;
  opt.out_dir = g.out_dir;
  const auto [shard_i, shard_n] = parseShard(g.shard);
  std::vector<BatchPart> parts;
  {
    const std::vector<BatchPart> all = listBatchParts(g.input);
    for (size_t k = 0; k < all.size(); ++k)
      if (k % shard_n == shard_i) parts.push_back(all[k]);
  }
  std::error_code ec;
  fs::create_directories(g.out_dir, ec);
  if (!fs::is_directory(g.out_dir))
    throw Error("-o " + g.out_dir + ": cannot create the output folder (" + ec.message() + ")");

  std::vector<std::string> lines(parts.size());
  std::vector<BatchPart> todo;
  std::vector<size_t> todo_index;
  for (size_t k = 0; k < parts.size(); ++k) {
    lines[k] = batchDoneLine(parts[k], opt);
    if (!lines[k].empty() && g.retry_errors && lines[k].find("\"status\":\"ok\"") == std::string::npos) lines[k].clear();
    if (!lines[k].empty()) continue;
    fs::remove(batchLinePath(parts[k], opt), ec);  // a stale error line must not stand for a crashed rerun
    todo.push_back(parts[k]);
    todo_index.push_back(k);
  }
  const size_t skipped = parts.size() - todo.size();
  if (!g.quiet)
    std::cout << fmt::format("{} parts{}: {} done before, {} to run, {} jobs\n", parts.size(),
                             shard_n > 1 ? fmt::format(" (shard {}/{})", shard_i, shard_n) : "", skipped, todo.size(),
                             g.jobs);
  size_t finished = 0;
  PoolOptions pool;
  pool.jobs = g.jobs;
  pool.timeout = g.timeout;
  const bool complete = runPool(todo, opt, pool, [&](size_t i, const std::string& line) {
    lines[todo_index[i]] = line;
    ++finished;
    if (!g.quiet) std::cout << progressLine(skipped + finished, parts.size(), line) << std::endl;
  });
  if (!complete) {
    std::cerr << fmt::format("cadseg: batch interrupted: {} of {} parts done ({} in this run); run the same command "
                             "again to finish the rest\n",
                             skipped + finished, parts.size(), finished);
    return 130;
  }
  std::string jsonl;
  for (const std::string& l : lines) jsonl += l + "\n";
  const std::string name = shard_n > 1 ? fmt::format("batch.{}of{}.jsonl", shard_i, shard_n) : "batch.jsonl";
  writeFileAtomic((fs::path(g.out_dir) / name).string(), jsonl);
  if (!g.quiet) {
    std::cout << batchSummary(lines);
    std::cout << fmt::format("{} parts: {} done before, {} run now; wrote {}  ({:.1f} s)\n", parts.size(), skipped,
                             finished, (fs::path(g.out_dir) / name).string(),
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return 0;
}

CLI::App* setup(CLI::App& app) {
  CLI::App* c = app.add_subcommand(
      "batch",
      "Segment many meshes with a process pool: each part (a mesh of the folder, recursively, or a line of the "
      "manifest) gets OUTDIR/NAME.pred.txt, NAME.json, NAME.ply (+ --format files) and NAME.line.json (its JSON "
      "line, written last: the part is done); NAME is the relative path with '/' -> '.' and no extension "
      "(real/abc.stl -> real.abc); X.gt.txt beside X.stl is scored. A part that fails, crashes or hangs fails "
      "alone; a rerun skips the parts done. At the end OUTDIR/batch.jsonl (one line per part, in part order: part, "
      "group, mesh, status, triangles, regions, seconds, scores, error) and a summary table per top folder");
  c->add_option("MANIFEST_OR_DIR", g.input,
                "A folder of meshes (.stl/.obj/.ply/.off, recursively) or a text file with one mesh path per line "
                "(relative to its folder; '#' comments)")
      ->required();
  c->add_option("-o,--output", g.out_dir, "Output folder (created if missing; keep it outside the input folder)")
      ->required();
  g.jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  c->add_option("--jobs", g.jobs, "Parts segmented at once, one worker process each (default: number of cores)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--threads", g.threads, "Threads per part (0 = all cores; output identical for any count)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  c->add_option("--shard", g.shard,
                "i/n: only the parts k (0-based, in part order) with k % n == i, for array jobs; writes "
                "OUTDIR/batch.<i>of<n>.jsonl. A run without --shard over the same OUTDIR then collects all lines");
  c->add_option("--format", g.formats, "Extra outputs per part, as `segment --format` (stl, msh, 3mf)")
      ->delimiter(',');
  c->add_option("--timeout", g.timeout, "Seconds a part may take before its worker is killed (0 = no limit)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--retry-errors", g.retry_errors, "Also rerun the parts whose recorded status is \"error\"");
  c->add_flag("--quiet", g.quiet, "No progress lines and no summary");
  c->add_option("--weld-tolerance", g.weld_tolerance, "As `segment --weld-tolerance`")->check(CLI::NonNegativeNumber);
  c->add_option("--max-triangles", g.max_triangles, "Parts with more triangles than this fail")->capture_default_str();
  addParamOptions(c, g.params);
  return c;
}

const CommandRegistrar reg{{"batch", 32, setup, runBatch}};

}  // namespace
}  // namespace cadseg::cli
