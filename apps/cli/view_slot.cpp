// `cadseg view`'s segmentation slot (beyond the paper): one segmentation at
// a time, a page's newer request cancelling its older one through the
// progress callback (cadseg/progress.h), progress for the page to poll.
#include "view_server.h"

namespace cadseg::cli {

bool SegmentSlot::current(const std::string& page, uint64_t gen) const {
  const auto it = latest_.find(page);
  return !stopping_ && it != latest_.end() && it->second == gen;
}

SegmentSlot::Outcome SegmentSlot::run(const std::string& page, const std::function<void(const Progress&)>& job) {
  std::unique_lock<std::mutex> lock(mu_);
  if (waiting_ >= kMaxWaiting || (latest_.size() >= kMaxPages && !latest_.count(page))) return Outcome::Busy;
  const uint64_t gen = ++latest_[page];
  cv_.notify_all();  // wakes this page's older waiter, now superseded
  ++waiting_;
  cv_.wait(lock, [&] { return !running_ || !current(page, gen); });
  --waiting_;
  if (!current(page, gen)) return Outcome::Superseded;
  running_ = true;
  run_page_ = page;
  run_gen_ = gen;
  stage_ = "start";
  share_ = 0;
  lock.unlock();
  struct Release {  // frees the slot however the job ends
    SegmentSlot* s;
    ~Release() {
      std::lock_guard<std::mutex> l(s->mu_);
      s->running_ = false;
      s->cv_.notify_all();
    }
  } release{this};
  const Progress progress = [&](std::string_view stage, double share) {
    std::lock_guard<std::mutex> l(mu_);
    stage_ = std::string(stage);
    share_ = share;
    return current(page, gen);
  };
  try {
    job(progress);
  } catch (const Cancelled&) {
    std::lock_guard<std::mutex> l(mu_);
    if (!current(page, gen)) return Outcome::Superseded;
    throw;
  }
  return Outcome::Done;
}

SegmentSlot::State SegmentSlot::state(const std::string& page) {
  std::lock_guard<std::mutex> l(mu_);
  State s;
  s.running = running_;
  s.mine = running_ && run_page_ == page && current(page, run_gen_);
  s.stage = stage_;
  s.share = share_;
  return s;
}

void SegmentSlot::cancel(const std::string& page) {
  std::lock_guard<std::mutex> l(mu_);
  const auto it = latest_.find(page);
  if (it == latest_.end()) return;
  ++it->second;
  cv_.notify_all();
}

void SegmentSlot::stopAll() {
  std::lock_guard<std::mutex> l(mu_);
  stopping_ = true;
  cv_.notify_all();
}

}  // namespace cadseg::cli
