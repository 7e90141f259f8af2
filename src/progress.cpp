// Beyond the paper: the progress-and-cancel monitor (cadseg/progress.h).
// One mutex: the callback is never called on two threads at once, and the
// share it sees never decreases.
#include "cadseg/progress.h"

#include <algorithm>

namespace cadseg {

void ProgressMonitor::plan(std::string_view name, double lo, double hi) {
  std::lock_guard<std::mutex> lock(mu_);
  plan_.emplace_back(std::string(name), std::make_pair(lo, hi));
}

void ProgressMonitor::report(std::string_view name, double fraction) {
  if (cancelled()) throw Cancelled(stage_);
  double lo = share_, hi = share_;  // an unplanned stage keeps the share
  for (const auto& [n, range] : plan_)
    if (n == name) lo = range.first, hi = range.second;
  if (name != stage_) stage_ = std::string(name), units_ = 0;
  share_ = std::max(share_, lo + std::clamp(fraction, 0.0, 1.0) * (hi - lo));
  if (cb_ && !cb_(stage_, share_)) {
    cancelled_.store(true, std::memory_order_relaxed);
    throw Cancelled(stage_);
  }
}

void ProgressMonitor::at(std::string_view name, double fraction) {
  std::lock_guard<std::mutex> lock(mu_);
  report(name, fraction);
}

void ProgressMonitor::add(std::string_view name, size_t units, size_t total) {
  std::lock_guard<std::mutex> lock(mu_);
  if (name != stage_) stage_ = std::string(name), units_ = 0;
  units_ += units;
  report(name, total ? double(units_) / double(total) : 1.0);
}

void ProgressMonitor::poll() {
  std::lock_guard<std::mutex> lock(mu_);
  if (cancelled()) throw Cancelled(stage_);
  if (cb_ && !cb_(stage_, share_)) {
    cancelled_.store(true, std::memory_order_relaxed);
    throw Cancelled(stage_);
  }
}

}  // namespace cadseg
