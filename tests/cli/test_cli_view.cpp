// `cadseg view` end to end: start the server on a free loopback port, fetch
// the page and every API route with cpp-httplib's client, check the payloads,
// stop it. Bounded in time: the server also stops itself (--serve-seconds).
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <future>
#include <memory>
#include <thread>
#include <vector>
#include <cstring>
#include <poll.h>
#include <regex>
#include <sys/wait.h>
#include <unistd.h>

#include "cadseg/io.h"
#include "test_util.h"

using namespace cadseg;

namespace {

// A `cadseg view` child process; its stdout is a pipe we read the URL from.
class ViewServer {
 public:
  explicit ViewServer(const std::string& mesh, std::vector<std::string> extra = {}) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    std::vector<std::string> args = {test::cadsegBinary(), "view", mesh, "--host", "127.0.0.1", "--port", "0",
                                     "--serve-seconds", "30", "--threads", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~ViewServer() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int st;
      ::waitpid(pid_, &st, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  // The first stdout line, waiting at most `seconds`.
  std::string firstLine(double seconds) {
    std::string line;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (line.find('\n') == std::string::npos) {
      const int ms = int(std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()).count());
      if (ms <= 0) break;
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, ms) <= 0) break;
      char buf[256];
      const ssize_t n = ::read(out_, buf, sizeof buf);
      if (n <= 0) break;
      line.append(buf, size_t(n));
    }
    return line;
  }
  // Reads the printed URL: port and token (false when there is none).
  bool start(double seconds = 15) {
    line_ = firstLine(seconds);
    std::smatch m;
    if (!std::regex_search(line_, m, std::regex(R"(http://127\.0\.0\.1:([0-9]+)/\?token=([0-9a-f]{32})\b)")))
      return false;
    port = std::stoi(m[1]);
    token = m[2];
    return port > 0;
  }
  const std::string& line() const { return line_; }
  bool running() {
    int st;
    return pid_ > 0 && ::waitpid(pid_, &st, WNOHANG) == 0;
  }
  // A client that sends the token with every request.
  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port);
    c->set_connection_timeout(5);
    c->set_read_timeout(60);
    c->set_default_headers({{"X-Cadseg-Token", token}});
    return c;
  }

  int port = 0;
  std::string token;

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string line_;
};

// apps/cli/view_server.h: kViewMaxBody (the API takes no body).
constexpr size_t kViewMaxBodyForTest = 64 * 1024;

std::string demoPart(const test::TempDir& dir, const std::string& part) {
  std::string out;
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " demo --part " + part + " --out " + dir.path.string(), &out), 0)
      << out;
  return dir.file(part + ".stl");
}

// One raw HTTP exchange on loopback: the status line's code (0: none).
int rawStatus(int port, const std::string& request) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(uint16_t(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) { ::close(s); return 0; }
  ::send(s, request.data(), request.size(), MSG_NOSIGNAL);
  std::string got;
  pollfd p{s, POLLIN, 0};
  char buf[512];
  while (got.find("\r\n") == std::string::npos && ::poll(&p, 1, 5000) > 0) {
    const ssize_t n = ::recv(s, buf, sizeof buf, 0);
    if (n <= 0) break;
    got.append(buf, size_t(n));
  }
  ::close(s);
  std::smatch m;
  return std::regex_search(got, m, std::regex(R"(^HTTP/1\.[01] ([0-9]{3}))")) ? std::stoi(m[1]) : 0;
}

void checkSegmentJson(const std::string& body, size_t nf) {
  const auto j = nlohmann::json::parse(body);
  ASSERT_TRUE(j["region"].is_array());
  ASSERT_EQ(j["region"].size(), nf);
  ASSERT_EQ(j["dense"].size(), nf);
  ASSERT_TRUE(j["regions"].is_array());
  ASSERT_GT(j["regions"].size(), 0u);
  EXPECT_EQ(j["stats"]["f"].get<size_t>(), nf);
  std::vector<size_t> count(j["regions"].size(), 0);
  for (const auto& r : j["region"]) {
    const int64_t id = r.get<int64_t>();
    ASSERT_GE(id, 0);
    ASSERT_LT(size_t(id), count.size());
    count[id]++;
  }
  for (size_t i = 0; i < count.size(); ++i) {
    EXPECT_EQ(j["regions"][i]["faces"].get<size_t>(), count[i]) << "region " << i;
    EXPECT_EQ(j["regions"][i]["rgb"].size(), 3u);
  }
  EXPECT_TRUE(j["threshold_log_m"].is_number());
  EXPECT_TRUE(j["auto_log_m"].is_number());
  EXPECT_TRUE(j["paper_log_m"].is_number());
  EXPECT_EQ(j["log_m_range"].size(), 2u);
  // The sorted curve for the plot: ascending, from the range's low to its high end.
  const auto& c = j["log_m_curve"];
  ASSERT_GT(c.size(), 1u);
  EXPECT_EQ(c.front().get<double>(), j["log_m_range"][0].get<double>());
  EXPECT_EQ(c.back().get<double>(), j["log_m_range"][1].get<double>());
  for (size_t i = 1; i < c.size(); ++i) EXPECT_LE(c[i - 1].get<double>(), c[i].get<double>()) << i;
}

}  // namespace

TEST(CliView, ServesThePageAndTheApi) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " demo --part capsule --out " + dir.path.string(), &out), 0) << out;
  const std::string stl = dir.file("capsule.stl");
  const size_t nf = readMesh(stl).mesh.numFaces();

  ViewServer server(stl);
  ASSERT_TRUE(server.start()) << "no URL with a token in: " << server.line();
  EXPECT_NE(server.line().find(std::to_string(nf) + " triangles"), std::string::npos) << server.line();
  auto client = server.client();
  httplib::Client& cli = *client;

  auto page = cli.Get("/");
  ASSERT_TRUE(page) << httplib::to_string(page.error());
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_NE(page->body.find("<canvas"), std::string::npos);
  EXPECT_NE(page->body.find("/api/segment"), std::string::npos);

  auto info = cli.Get("/api/info");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->status, 200);
  const auto ji = nlohmann::json::parse(info->body);
  EXPECT_EQ(ji["file"], "capsule.stl");
  EXPECT_EQ(ji["triangles"].get<size_t>(), nf);

  auto mesh = cli.Get("/api/mesh");
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->status, 200);
  const std::string& b = mesh->body;
  ASSERT_GE(b.size(), 8u);
  uint32_t nv = 0, nfb = 0;
  std::memcpy(&nv, b.data(), 4);
  std::memcpy(&nfb, b.data() + 4, 4);
  EXPECT_EQ(nfb, nf);
  EXPECT_GT(nv, 2u);
  ASSERT_EQ(b.size(), 8 + 12 * size_t(nv) + 12 * size_t(nfb));
  for (size_t f = 0; f < nfb; ++f) {
    uint32_t t[3];
    std::memcpy(t, b.data() + 8 + 12 * size_t(nv) + 12 * f, 12);
    for (uint32_t v : t) ASSERT_LT(v, nv) << "face " << f;
  }

  auto seg = cli.Get("/api/segment");
  ASSERT_TRUE(seg);
  ASSERT_EQ(seg->status, 200) << seg->body;
  checkSegmentJson(seg->body, nf);

  auto manual = cli.Get("/api/segment?split_log_m=-8");
  ASSERT_TRUE(manual);
  ASSERT_EQ(manual->status, 200) << manual->body;
  checkSegmentJson(manual->body, nf);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(manual->body)["threshold_log_m"].get<double>(), -8.0);
  // The §3 split runs once per parameter set: the same request again, its
  // preview and the rule's own line computed before are not split again.
  const auto splits = [&] { return nlohmann::json::parse(cli.Get("/api/info")->body)["splits_computed"].get<size_t>(); };
  const size_t before = splits();
  EXPECT_GE(before, 2u);
  EXPECT_LE(before, 4u) << "the default line, the paper's, -8 (the rule's own is the default's)";
  ASSERT_EQ(cli.Get("/api/segment?split_log_m=-8")->status, 200);
  ASSERT_EQ(cli.Get("/api/logm")->status, 200);
  EXPECT_EQ(splits(), before);
  // Export: the last segmentation this page (here the default page) received.
  auto pred = cli.Get("/api/export?what=pred");
  ASSERT_TRUE(pred);
  ASSERT_EQ(pred->status, 200) << pred->body;
  EXPECT_EQ(size_t(std::count(pred->body.begin(), pred->body.end(), '\n')), nf);
  EXPECT_NE(pred->get_header_value("Content-Disposition").find("capsule.pred.txt"), std::string::npos);
  auto ply = cli.Get("/api/export?what=ply");
  ASSERT_TRUE(ply);
  EXPECT_EQ(ply->body.rfind("ply\nformat binary_little_endian", 0), 0u);
  auto report = cli.Get("/api/export?what=json");
  ASSERT_TRUE(report);
  EXPECT_EQ(nlohmann::json::parse(report->body)["regions"].size(), nlohmann::json::parse(manual->body)["regions"].size());
  EXPECT_EQ(cli.Get("/api/export?what=obj")->status, 400);
  EXPECT_EQ(cli.Get("/api/export?what=pred&page=nosuchpage")->status, 404);

  // The split preview: below the line is dense, face by face, exactly as
  // the segmentation's own split (the exceptions carry +-inf).
  auto preview = cli.Get("/api/logm?split_log_m=-8");
  ASSERT_TRUE(preview);
  ASSERT_EQ(preview->status, 200);
  ASSERT_EQ(preview->body.size(), 4 * nf);
  const auto jm = nlohmann::json::parse(manual->body);
  for (size_t f = 0; f < nf; ++f) {
    float v;
    std::memcpy(&v, preview->body.data() + 4 * f, 4);
    ASSERT_EQ(v < -8.0f, jm["dense"][f].get<int>() == 1) << "face " << f;
  }

  auto bad = cli.Get("/api/segment?split_log_m=abc");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);

  // Parameters by key, strictly; the registry for the page to build on.
  auto seeded = cli.Get("/api/segment?sparse.seed=3");
  ASSERT_TRUE(seeded);
  EXPECT_EQ(seeded->status, 200);
  for (const char* q : {"/api/segment?split_log_m=-8abc", "/api/segment?sparse.seed=0x10", "/api/segment?no.such=1"}) {
    auto r = cli.Get(q);
    ASSERT_TRUE(r) << q;
    EXPECT_EQ(r->status, 400) << q;
  }
  auto schema = cli.Get("/api/params");
  ASSERT_TRUE(schema);
  EXPECT_EQ(schema->status, 200);
  const auto js = nlohmann::json::parse(schema->body);
  ASSERT_TRUE(js.is_array());
  bool seed = false;
  for (const auto& e : js) seed = seed || (e["key"] == "sparse.seed" && e["flag"] == "--seed" && e["default"] == "1");
  EXPECT_TRUE(seed) << schema->body.substr(0, 400);

  auto missing = cli.Get("/no/such/route");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);

  EXPECT_TRUE(server.running()) << "the server died";
}

TEST(CliView, UnreadableMeshExitsTwo) {
  test::TempDir dir;
  test::writeBytes(dir.file("empty.stl"), "");
  std::string out;
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " view " + dir.file("empty.stl") + " --port 0 --serve-seconds 1", &out),
            2)
      << out;
}

TEST(CliView, RefusesAWrongHostHeaderAndAMissingToken) {
  test::TempDir dir;
  ViewServer server(demoPart(dir, "capsule"));
  ASSERT_TRUE(server.start()) << server.line();
  httplib::Client bare("127.0.0.1", server.port);
  bare.set_read_timeout(15);
  // The page itself holds no data; every /api/ route needs the token.
  auto page = bare.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  for (const char* path : {"/api/info", "/api/mesh", "/api/segment", "/api/progress", "/api/params"}) {
    auto r = bare.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 403) << path;
    EXPECT_NE(r->body.find("token"), std::string::npos) << r->body;
    r = bare.Get((std::string(path) + "?token=" + std::string(32, '0')).c_str());
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 403) << path << ": a wrong token";
  }
  auto q = bare.Get(("/api/info?token=" + server.token).c_str());
  ASSERT_TRUE(q);
  EXPECT_EQ(q->status, 200) << "the token as a query parameter";
  // DNS rebinding: a name that resolves to us but is not the address served.
  const std::string port = std::to_string(server.port);
  for (const std::string& host : std::vector<std::string>{"evil.example:" + port, "127.0.0.1:1", "127.0.0.1", "10.0.0.1:" + port}) {
    auto r = bare.Get(("/api/info?token=" + server.token).c_str(), {{"Host", host}});
    ASSERT_TRUE(r) << host;
    EXPECT_EQ(r->status, 421) << host;
  }
  for (const std::string& host : std::vector<std::string>{"127.0.0.1:" + port, "localhost:" + port}) {
    auto r = bare.Get(("/api/info?token=" + server.token).c_str(), {{"Host", host}});
    ASSERT_TRUE(r) << host;
    EXPECT_EQ(r->status, 200) << host;
  }
  EXPECT_TRUE(server.running());
}

TEST(CliView, ASecondViewerOnATakenPortFails) {
  test::TempDir dir;
  const std::string stl = demoPart(dir, "capsule");
  ViewServer first(stl);
  ASSERT_TRUE(first.start()) << first.line();
  std::string out;
  const int rc = test::runCommand(test::cadsegBinary() + " view " + stl + " --port " + std::to_string(first.port) +
                                      " --serve-seconds 2",
                                  &out);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("in use"), std::string::npos) << out;
  EXPECT_NE(out.find("--port 0"), std::string::npos) << out;
  // The first one still answers, alone.
  auto r = first.client()->Get("/api/info");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

TEST(CliView, AWrongHostSaysWhy) {
  test::TempDir dir;
  const std::string stl = demoPart(dir, "capsule");
  std::string out;
  // 192.0.2.1 is TEST-NET-1: never an address of this machine.
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " view " + stl + " --host 192.0.2.1 --allow-remote --port 0 "
                                 "--serve-seconds 1",
                             &out),
            2)
      << out;
  EXPECT_NE(out.find("cannot be bound"), std::string::npos) << out;
  EXPECT_EQ(out.find("in use"), std::string::npos) << out;
  // Not loopback and no --allow-remote: refused before binding.
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " view " + stl + " --host 192.0.2.1 --port 0 --serve-seconds 1",
                             &out),
            2)
      << out;
  EXPECT_NE(out.find("--allow-remote"), std::string::npos) << out;
  EXPECT_EQ(test::runCommand(test::cadsegBinary() + " view " + stl + " --host no-such-host.invalid --port 0 "
                                 "--serve-seconds 1",
                             &out),
            2)
      << out;
  EXPECT_NE(out.find("cannot resolve"), std::string::npos) << out;
}

TEST(CliView, ARequestBodyIsCapped) {
  test::TempDir dir;
  ViewServer server(demoPart(dir, "capsule"));
  ASSERT_TRUE(server.start()) << server.line();
  const std::string host = "Host: 127.0.0.1:" + std::to_string(server.port) + "\r\n";
  // 300 MB announced: refused at once, before any of it is read.
  const auto t0 = std::chrono::steady_clock::now();
  const int st = rawStatus(server.port, "POST /api/info?token=" + server.token + " HTTP/1.1\r\n" + host +
                                            "Content-Length: 300000000\r\n\r\n");
  EXPECT_EQ(st, 413);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  // On a GET (whose body httplib would read as the next request line) and chunked.
  EXPECT_EQ(rawStatus(server.port, "GET /api/info?token=" + server.token + " HTTP/1.1\r\n" + host +
                                       "Content-Length: 300000000\r\n\r\n"),
            413);
  EXPECT_EQ(rawStatus(server.port, "GET /api/info?token=" + server.token + " HTTP/1.1\r\n" + host +
                                       "Transfer-Encoding: chunked\r\n\r\n"),
            413);
  EXPECT_EQ(rawStatus(server.port, "GET /api/info?token=" + server.token + " HTTP/1.1\r\n" + host + "\r\n"), 200);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  // Just over the cap, sent in full: refused too.
  const std::string body(kViewMaxBodyForTest + 1, 'x');
  auto big = server.client()->Post("/api/info", body, "application/octet-stream");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);
  auto r = server.client()->Get("/api/info");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

TEST(CliView, QueryNumbersAreParsedStrictlyWithTheirName) {
  test::TempDir dir;
  ViewServer server(demoPart(dir, "capsule"));
  ASSERT_TRUE(server.start()) << server.line();
  auto cli = server.client();
  for (const char* v : {"1abc", "0x10", "abc", "", " 1", "nan", "inf"}) {
    auto r = cli->Get(("/api/segment?split_log_m=" + httplib::detail::encode_query_param(v)).c_str());
    ASSERT_TRUE(r) << v;
    EXPECT_EQ(r->status, 400) << "'" << v << "'";
    EXPECT_NE(r->body.find("split_log_m"), std::string::npos) << r->body;
  }
  auto r = cli->Get("/api/segment?sparse.seed=0x10");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(r->body.find("sparse.seed"), std::string::npos) << r->body;
  r = cli->Get("/api/segment?page=../x");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
}

// The manual line at the rule's own value gives the automatic split, and
// split_log_m=none ("Automatic") returns to the rule's line after a
// --split-log-m on the command line.
TEST(CliView, TheAutomaticValueByHandGivesTheAutomaticSplit) {
  test::TempDir dir;
  ViewServer server(demoPart(dir, "filleted_block"), {"--split-log-m", "-9"});
  ASSERT_TRUE(server.start()) << server.line();
  auto cli = server.client();
  auto r = cli->Get("/api/segment");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const auto manual = nlohmann::json::parse(r->body);
  EXPECT_DOUBLE_EQ(manual["threshold_log_m"].get<double>(), -9.0);
  const double automatic = manual["auto_log_m"].get<double>();
  EXPECT_NE(automatic, -9.0);
  r = cli->Get("/api/segment?split_log_m=none");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const auto rule = nlohmann::json::parse(r->body);
  EXPECT_EQ(rule["threshold_log_m"].get<double>(), automatic);
  r = cli->Get(("/api/segment?split_log_m=" + nlohmann::json(automatic).dump()).c_str());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const auto by_hand = nlohmann::json::parse(r->body);
  EXPECT_EQ(by_hand["threshold_log_m"].get<double>(), automatic);
  EXPECT_EQ(by_hand["dense"], rule["dense"]);
  EXPECT_EQ(by_hand["region"], rule["region"]);
}

// One segmentation per page: a newer request cancels the one in flight
// (409), which stops within a moment; the API stays responsive meanwhile,
// and progress names the stage.
TEST(CliView, ANewRequestSupersedesTheOneInFlight) {
  test::TempDir dir;
  ViewServer server(demoPart(dir, "plate_1000_holes"));
  ASSERT_TRUE(server.start(60)) << server.line();
  auto first = std::async(std::launch::async, [&] { return server.client()->Get("/api/segment?page=p1"); });
  auto cli = server.client();
  // Wait until it runs.
  bool running = false;
  std::string stage;
  for (int i = 0; i < 400 && !running; ++i) {
    auto p = cli->Get("/api/progress?page=p1");
    ASSERT_TRUE(p);
    const auto j = nlohmann::json::parse(p->body);
    running = j["mine"].get<bool>();
    stage = j["stage"].get<std::string>();
    if (!running) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(running) << "the first segmentation never showed in /api/progress";
  EXPECT_FALSE(stage.empty());
  // Another page does not see it as its own.
  auto other = cli->Get("/api/progress?page=p2");
  ASSERT_TRUE(other);
  EXPECT_FALSE(nlohmann::json::parse(other->body)["mine"].get<bool>());
  EXPECT_TRUE(nlohmann::json::parse(other->body)["running"].get<bool>());
  // Responsive while it runs.
  const auto t0 = std::chrono::steady_clock::now();
  auto info = cli->Get("/api/info");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->status, 200);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  auto second = std::async(std::launch::async, [&] { return server.client()->Get("/api/segment?page=p1&sparse.seed=2"); });
  auto r1 = first.get();
  ASSERT_TRUE(r1);
  EXPECT_EQ(r1->status, 409) << "the superseded request: " << r1->body.substr(0, 200);
  auto r2 = second.get();
  ASSERT_TRUE(r2);
  EXPECT_EQ(r2->status, 200) << r2->body.substr(0, 200);
  auto done = cli->Get("/api/progress?page=p1");
  ASSERT_TRUE(done);
  EXPECT_FALSE(nlohmann::json::parse(done->body)["running"].get<bool>());
}
