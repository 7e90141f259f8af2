// `cadseg view` networking (beyond the paper): bind without SO_REUSEPORT,
// say why a bind failed, loopback test, per-run token, Host-header guard.
#include <arpa/inet.h>
#include <fmt/format.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <random>

#include "cadseg/error.h"
#include "view_server.h"

namespace cadseg::cli {

namespace {

struct AddrList {
  addrinfo* head = nullptr;
  ~AddrList() {
    if (head) ::freeaddrinfo(head);
  }
};

// Resolves host (numeric or a name) for a passive TCP socket; throws when it cannot.
void resolve(const std::string& host, int port, AddrList& out) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &out.head);
  if (rc != 0)
    throw Error(fmt::format("--host {}: cannot resolve this address ({}); use 127.0.0.1 (the default) or an "
                            "address of this machine",
                            host, ::gai_strerror(rc)));
}

bool loopback(const sockaddr* sa) {
  if (sa->sa_family == AF_INET)
    return (ntohl(reinterpret_cast<const sockaddr_in*>(sa)->sin_addr.s_addr) >> 24) == 127;
  if (sa->sa_family == AF_INET6) return IN6_IS_ADDR_LOOPBACK(&reinterpret_cast<const sockaddr_in6*>(sa)->sin6_addr);
  return false;
}

// Only SO_REUSEADDR (restart over TIME_WAIT); on Linux it never lets two
// listeners share a port, unlike httplib's default SO_REUSEPORT.
void socketOptions(int sock) {
  int yes = 1;
  ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
}

// Why httplib could not bind: the same bind, done here to read errno.
Error bindFailure(const std::string& host, int port) {
  AddrList addrs;
  resolve(host, port, addrs);
  int err = 0;
  for (const addrinfo* a = addrs.head; a; a = a->ai_next) {
    const int s = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (s < 0) { err = errno; continue; }
    socketOptions(s);
    const int rc = ::bind(s, a->ai_addr, a->ai_addrlen);
    err = rc == 0 ? 0 : errno;
    ::close(s);
    if (rc == 0) break;
  }
  if (err == EADDRINUSE)
    return Error(fmt::format("port {} on {} is in use (another cadseg view?); choose another with --port, or "
                             "--port 0 for any free port",
                             port, host));
  if (err == EADDRNOTAVAIL)
    return Error(fmt::format("--host {}: this address cannot be bound (it is not an address of this machine); use "
                             "127.0.0.1 (the default) or one of this machine's addresses",
                             host));
  if (err == EACCES)
    return Error(fmt::format("port {} needs privileges to listen on; choose a port above 1023 or --port 0", port));
  return Error(fmt::format("cannot listen on {}:{}: {}; choose another --host or --port", host, port,
                           err ? std::strerror(err) : "the server would not start"));
}

bool wildcard(const std::string& host) { return host == "0.0.0.0" || host == "::" || host.empty(); }

bool ipLiteral(const std::string& h) {
  in6_addr a6;
  in_addr a4;
  return ::inet_pton(AF_INET, h.c_str(), &a4) == 1 || ::inet_pton(AF_INET6, h.c_str(), &a6) == 1;
}

std::string bracketed(const std::string& host) {
  return host.find(':') != std::string::npos ? "[" + host + "]" : host;
}

// The Host header's host part (brackets removed) and its port text.
void splitHostHeader(const std::string& h, std::string& name, std::string& port) {
  size_t colon = std::string::npos;
  if (!h.empty() && h[0] == '[') {
    const size_t close = h.find(']');
    if (close == std::string::npos) { name.clear(); port.clear(); return; }
    name = h.substr(1, close - 1);
    if (close + 1 < h.size() && h[close + 1] == ':') colon = close + 1;
  } else {
    colon = h.rfind(':');
    name = h.substr(0, colon);
  }
  port = colon == std::string::npos ? "" : h.substr(colon + 1);
}

bool constantTimeEqual(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char d = 0;
  for (size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

bool bodyTooLarge(const httplib::Request& req) {
  if (req.has_header("Transfer-Encoding")) return true;  // no length to check: the API takes no body
  if (!req.has_header("Content-Length")) return false;
  const std::string v = req.get_header_value("Content-Length");
  size_t n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  return ec != std::errc() || end != v.data() + v.size() || n > kViewMaxBody;
}

}  // namespace

bool isLoopbackHost(const std::string& host) {
  AddrList addrs;
  resolve(host, 0, addrs);
  for (const addrinfo* a = addrs.head; a; a = a->ai_next)
    if (!loopback(a->ai_addr)) return false;
  return addrs.head != nullptr;
}

int bindViewer(httplib::Server& srv, const std::string& host, int port) {
  {
    AddrList addrs;
    resolve(host, port, addrs);  // an unresolvable name fails here, with its own message
  }
  srv.set_socket_options(socketOptions);
  int bound = port;
  if (port == 0) bound = srv.bind_to_any_port(host);
  else if (!srv.bind_to_port(host, port)) bound = -1;
  if (bound <= 0) throw bindFailure(host, port);
  return bound;
}

std::string newToken() {
  std::random_device rd;  // /dev/urandom on Linux
  std::string t;
  for (int i = 0; i < 4; ++i) t += fmt::format("{:08x}", uint32_t(rd()));
  return t;
}

std::string viewerUrl(const std::string& host, int port, const std::string& token) {
  return fmt::format("http://{}:{}/?token={}", bracketed(host), port, token);
}

void guardRequests(httplib::Server& srv, const std::string& host, int port, const std::string& token) {
  const bool any = wildcard(host), local = !any && isLoopbackHost(host);
  srv.set_pre_routing_handler([=](const httplib::Request& req, httplib::Response& res) {
    // Before any of a body is read: httplib would read (skip) an oversized
    // one in full, and a GET's as the next request line.
    if (bodyTooLarge(req)) {
      res.status = 413;
      res.set_content(fmt::format("request body too large: the viewer's API takes at most {} bytes", kViewMaxBody),
                      "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    std::string name, p;
    splitHostHeader(req.get_header_value("Host"), name, p);
    const bool loop_name = name == "localhost" || (ipLiteral(name) && isLoopbackHost(name));
    const bool host_ok = p == std::to_string(port) &&
                         (name == host || (local && loop_name) || (any && (loop_name || ipLiteral(name))));
    if (!host_ok) {
      res.status = 421;
      res.set_content(fmt::format("the Host header must name the address this viewer serves ({}:{}); open the "
                                  "URL cadseg view printed",
                                  bracketed(host), port),
                      "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.path.rfind("/api/", 0) == 0) {
      const std::string given =
          req.has_header("X-Cadseg-Token") ? req.get_header_value("X-Cadseg-Token") : req.get_param_value("token");
      if (!constantTimeEqual(given, token)) {
        res.status = 403;
        res.set_content("missing or wrong token: open the URL cadseg view printed (it ends in ?token=...)",
                        "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  srv.set_payload_max_length(kViewMaxBody);
  // One request per connection: what follows a refused body is never parsed.
  srv.set_keep_alive_max_count(1);
}

}  // namespace cadseg::cli
