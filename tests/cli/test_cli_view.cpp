// `cadseg view` end to end: start the server on a free loopback port, fetch
// the page and every API route with cpp-httplib's client, check the payloads,
// stop it. Bounded in time: the server also stops itself (--serve-seconds).
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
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
  explicit ViewServer(const std::string& mesh) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      const std::string bin = test::cadsegBinary();
      ::execl(bin.c_str(), bin.c_str(), "view", mesh.c_str(), "--host", "127.0.0.1", "--port", "0", "--serve-seconds",
              "20", "--threads", "2", static_cast<char*>(nullptr));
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
  bool running() {
    int st;
    return pid_ > 0 && ::waitpid(pid_, &st, WNOHANG) == 0;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
};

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
  EXPECT_EQ(j["log_m_range"].size(), 2u);
}

}  // namespace

TEST(CliView, ServesThePageAndTheApi) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::runCommand(test::cadsegBinary() + " demo --part capsule --out " + dir.path.string(), &out), 0) << out;
  const std::string stl = dir.file("capsule.stl");
  const size_t nf = readMesh(stl).mesh.numFaces();

  ViewServer server(stl);
  const std::string line = server.firstLine(15);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(line, m, std::regex(R"(http://127\.0\.0\.1:([0-9]+)/)"))) << "no URL in: " << line;
  const int port = std::stoi(m[1]);
  ASSERT_GT(port, 0);
  EXPECT_NE(line.find(std::to_string(nf) + " triangles"), std::string::npos) << line;

  httplib::Client cli("127.0.0.1", port);
  cli.set_connection_timeout(5);
  cli.set_read_timeout(15);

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
