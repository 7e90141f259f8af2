// A terminal-aware progress bar on stderr: drawn only when stderr is a TTY.
#pragma once
#include <cstdio>
#include <string>
#include <string_view>
#include <unistd.h>

namespace cadseg::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : on_(enabled && ::isatty(2)) {}
  ~ProgressBar() { finish(); }
  // A cadseg::Progress: draws and never cancels.
  bool update(std::string_view stage, double frac) {
    if (!on_) return true;
    const int width = 30, n = int(frac * width + 0.5);
    std::string bar(size_t(n), '#');
    bar.resize(width, ' ');
    std::fprintf(stderr, "\r[%s] %3d%% %-10.*s", bar.c_str(), int(frac * 100 + 0.5), int(stage.size()), stage.data());
    std::fflush(stderr);
    drawn_ = true;
    return true;
  }
  void finish() {
    if (on_ && drawn_) std::fprintf(stderr, "\r%60s\r", "");
    drawn_ = false;
  }

 private:
  bool on_;
  bool drawn_ = false;
};

}  // namespace cadseg::cli
