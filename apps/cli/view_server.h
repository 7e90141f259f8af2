// `cadseg view`'s server pieces (beyond the paper): binding safely, the
// request guard (Host header, per-run token), and the one-segmentation slot
// with supersede-and-cancel and progress.
#pragma once
#include <httplib.h>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "cadseg/progress.h"

namespace cadseg::cli {

// Largest request body accepted, bytes (the API takes none; 413 above it).
inline constexpr size_t kViewMaxBody = 64 * 1024;

// True when every address `host` resolves to is a loopback address.
// Throws cadseg::Error when it cannot be resolved.
bool isLoopbackHost(const std::string& host);

// Binds srv to host:port (0: any free port) without SO_REUSEPORT, so a
// second viewer on a taken port fails. Returns the port bound. Throws
// cadseg::Error saying why (port in use, address not on this machine,
// unresolvable, privileged port) and what to do.
int bindViewer(httplib::Server& srv, const std::string& host, int port);

// A 128-bit random hex token (the OS's random source).
std::string newToken();

// The page's URL: http://HOST:PORT/?token=TOKEN (IPv6 hosts in brackets).
std::string viewerUrl(const std::string& host, int port, const std::string& token);

// Installs the pre-routing guard: a Host header that does not name the
// address and port served gets 421 (DNS rebinding), an /api/ request
// without the token (X-Cadseg-Token header or token= query) gets 403.
// With a wildcard host (allow-remote), any IP-literal or localhost Host
// header with the right port is accepted.
void guardRequests(httplib::Server& srv, const std::string& host, int port, const std::string& token);

// One segmentation at a time. Per page (a short id the page chooses), a
// newer request supersedes the older one: a waiting one returns at once, a
// running one is cancelled through the progress callback. At most
// kMaxWaiting requests wait and kMaxPages pages are known (else Busy).
class SegmentSlot {
 public:
  static constexpr size_t kMaxWaiting = 4, kMaxPages = 64;
  enum class Outcome { Done, Superseded, Busy };
  // Runs job(progress) unless superseded first; Cancelled from a superseded
  // job is Superseded. Other exceptions pass through.
  Outcome run(const std::string& page, const std::function<void(const Progress&)>& job);
  struct State {
    bool running = false;       // a segmentation is running (any page)
    bool mine = false;          // ... and it is this page's newest request
    std::string stage;          // its stage and share (cadseg/progress.h)
    double share = 0;
  };
  State state(const std::string& page);
  // Supersedes the page's requests (its tab closed): a waiting one returns,
  // a running one is cancelled.
  void cancel(const std::string& page);
  // Cancels everything (server stopping).
  void stopAll();

 private:
  bool current(const std::string& page, uint64_t gen) const;  // holds mu_
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<std::string, uint64_t> latest_;
  size_t waiting_ = 0;
  bool running_ = false, stopping_ = false;
  std::string run_page_, stage_;
  uint64_t run_gen_ = 0;
  double share_ = 0;
};

}  // namespace cadseg::cli
