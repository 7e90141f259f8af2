// `cadseg batch`'s process pool and summary (apps/cli/batch_pool.cpp,
// apps/cli/batch_summary.cpp).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cadseg/batch.h"

namespace cadseg::cli {

struct PoolOptions {
  int jobs = 1;          // parts at once, >= 1
  double timeout = 0;    // seconds per part; 0 = none
};

// Runs every part in a forked worker process, at most opt.jobs at once, so
// that a part that crashes or hangs fails alone: a worker killed by a
// signal, or by the timeout, gets an error line (batchErrorLine) written as
// its NAME.line.json. on_done(index into parts, line) is called in the
// parent as each part finishes. Returns false when interrupted (SIGINT or
// SIGTERM to the batch or its workers): the running workers are stopped and
// get no line, so a rerun does them again.
bool runPool(const std::vector<BatchPart>& parts, const BatchOptions& opt, const PoolOptions& pool,
             const std::function<void(size_t, const std::string&)>& on_done);

// The summary table of a run's JSON lines: parts ok/error, triangles,
// regions, seconds, and per group the mean scores of the parts with ground
// truth (the columns and rounding of bench/quality.sh's MEAN rows).
std::string batchSummary(const std::vector<std::string>& lines);

// One progress line for a finished part: "[k/n] NAME: ok, ..." or the error.
std::string progressLine(size_t k, size_t n, const std::string& line);

}  // namespace cadseg::cli
