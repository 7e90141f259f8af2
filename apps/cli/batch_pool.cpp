// `cadseg batch`: a fork-per-part process pool (see batch_pool.h).
#include "batch_pool.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>

#include "cadseg/error.h"
#include "cadseg/io.h"

namespace cadseg::cli {
namespace {

using Clock = std::chrono::steady_clock;
volatile sig_atomic_t g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

struct Running {
  size_t index;
  Clock::time_point start;
  bool timed_out = false;
};

// The worker: runs one part and exits; never returns.
[[noreturn]] void worker(const BatchPart& part, const BatchOptions& opt) {
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  // Test hook (tests/cli/test_cli_batch.cpp): the worker of this part dies of
  // SIGSEGV, as a crash in the library would (default action first, so that
  // a sanitizer's handler does not turn it into an abort).
  const char* crash = std::getenv("CADSEG_BATCH_TEST_CRASH");
  if (crash && part.name == crash) {
    ::signal(SIGSEGV, SIG_DFL);
    ::raise(SIGSEGV);
  }
  const char* hang = std::getenv("CADSEG_BATCH_TEST_HANG");
  if (hang && part.name == hang) ::pause();
  runBatchPart(part, opt);
  ::_exit(0);
}

// The message of a worker that ended without writing its line.
std::string failure(int status, const Running& r, double timeout) {
  if (r.timed_out) return fmt::format("timed out after {} s (--timeout)", timeout);
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {} ({})", WTERMSIG(status), ::strsignal(WTERMSIG(status)));
  if (WIFEXITED(status)) return fmt::format("worker exited with status {} without a result", WEXITSTATUS(status));
  return "worker ended without a result";
}

bool interruptedBy(int status, const Running& r) {
  return !r.timed_out && WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM);
}

void stopAll(std::map<pid_t, Running>& running) {
  for (auto& [pid, r] : running) ::kill(pid, SIGTERM);
  for (auto& [pid, r] : running) ::waitpid(pid, nullptr, 0);
  running.clear();
}

}  // namespace

bool runPool(const std::vector<BatchPart>& parts, const BatchOptions& opt, const PoolOptions& pool,
             const std::function<void(size_t, const std::string&)>& on_done) {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {}, old_term {};
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);
  std::map<pid_t, Running> running;
  size_t next = 0;
  bool ok = true;
  while (ok && (next < parts.size() || !running.empty())) {
    if (g_interrupted) break;
    while (next < parts.size() && running.size() < size_t(pool.jobs)) {
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = ::fork();
      if (pid < 0) throw Error(std::string("batch: cannot start a worker process (") + std::strerror(errno) + ")");
      if (pid == 0) worker(parts[next], opt);
      running[pid] = {next++, Clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      const auto now = Clock::now();
      for (auto& [p, r] : running)
        if (pool.timeout > 0 && !r.timed_out && std::chrono::duration<double>(now - r.start).count() > pool.timeout) {
          r.timed_out = true;
          ::kill(p, SIGKILL);
        }
      ::usleep(20000);
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    const BatchPart& part = parts[r.index];
    std::string line = batchDoneLine(part, opt);
    if (line.empty()) {
      if (interruptedBy(status, r)) {
        ok = false;
        break;
      }
      line = batchErrorLine(part, failure(status, r, pool.timeout),
                            std::chrono::duration<double>(Clock::now() - r.start).count());
      writeFileAtomic(batchLinePath(part, opt), line + "\n");
    }
    on_done(r.index, line);
  }
  if (g_interrupted) ok = false;
  stopAll(running);
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  return ok;
}

}  // namespace cadseg::cli
