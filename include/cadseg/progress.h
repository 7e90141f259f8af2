// Progress and cancel: one callback, told (stage, share of the whole run
// done, 0..1) between the stages and from inside the long passes (§4's
// Hough loop, §5's curvature and mean-shift loops); it returns true to go
// on, false to cancel, and segment() then throws cadseg::Cancelled and
// returns nothing. Stages in order: split, sparse, curvature, meanshift,
// typing, done (1.0; always last); meanshift is not reported when §5 has
// no dense group. Shares never decrease. The callback may run on a worker
// thread, never on two at once. Results do not depend on it.
#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cadseg/error.h"

namespace cadseg {

using Progress = std::function<bool(std::string_view stage, double share)>;

// Thrown by segment() when the callback returned false.
class Cancelled : public Error {
 public:
  explicit Cancelled(std::string_view stage)
      : Error("cancelled by the progress callback during stage '" + std::string(stage) + "'") {}
};

// What the pipeline hands the long passes (SparseParams::monitor and the
// dense stages' monitor fields; null: no reporting, never cancelled). The
// pipeline plans each stage's share range; a pass reports fractions of its
// own stage. Thread-safe.
class ProgressMonitor {
 public:
  explicit ProgressMonitor(Progress cb) : cb_(std::move(cb)) {}
  // Stage `name` covers shares [lo, hi] of the whole run.
  void plan(std::string_view name, double lo, double hi);
  // Stage `name` is `fraction` (0..1) done. Throws Cancelled.
  void at(std::string_view name, double fraction);
  // `units` more of the `total` of stage `name` are done (parallel chunks).
  // Throws Cancelled.
  void add(std::string_view name, size_t units, size_t total);
  // Asks the callback again at the current share (a long chunk). Throws Cancelled.
  void poll();
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  void report(std::string_view name, double fraction);  // holds mu_
  Progress cb_;
  std::mutex mu_;
  std::atomic<bool> cancelled_{false};
  std::vector<std::pair<std::string, std::pair<double, double>>> plan_;
  std::string stage_;
  double share_ = 0;
  size_t units_ = 0;
};

}  // namespace cadseg
