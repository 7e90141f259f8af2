// `cadseg view MESH`: a live browser viewer on a local web server (beyond
// the paper; its interaction is the paper's Fig. 9). The page
// (web/viewer.html, compiled in) shows the mesh coloured by region, type or
// the §3 split and re-segments with a moved dividing line. Loopback only
// unless --allow-remote; a per-run token in the printed URL guards the API.
#include <httplib.h>
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cli.h"
#include "params.h"
#include "view_api.h"
#include "view_server.h"

namespace cadseg::cli {
namespace {

struct ViewOptions {
  MeshInputOptions in;
  ParamOptions params;
  std::string host = "127.0.0.1";
  int port = 8080;
  bool allow_remote = false;
  double serve_seconds = 0;
  int threads = 0;
} g;

int runView() {
  if (!g.allow_remote && !isLoopbackHost(g.host))
    throw Error(fmt::format("--host {} is not a loopback address: the viewer serves this machine only unless "
                            "--allow-remote is given (anyone who can reach it and has the printed URL can use it)",
                            g.host));
  PipelineParams params = resolveParams(g.params);
  params.threads = g.threads;
  LoadedMesh lm = loadMesh(g.in);
  const ViewContext ctx{lm.mesh, params, std::filesystem::path(g.in.path).filename().string(), lm.format,
                        meshInfo(lm.mesh, buildAdjacency(lm.mesh))};
  SegmentSlot slot;
  httplib::Server srv;
  addViewRoutes(srv, ctx, slot);
  const int port = bindViewer(srv, g.host, g.port);
  const std::string token = newToken();
  guardRequests(srv, g.host, port, token);
  std::cout << fmt::format("cadseg view: {} ({} triangles) at {}  (Ctrl-C to stop)\n", ctx.file, lm.mesh.numFaces(),
                           viewerUrl(g.host, port, token))
            << std::flush;
  std::thread stopper;
  if (g.serve_seconds > 0)
    stopper = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::duration<double>(g.serve_seconds));
      slot.stopAll();
      srv.stop();
    });
  srv.listen_after_bind();
  if (stopper.joinable()) stopper.join();
  return 0;
}

CommandRegistrar reg{{"view", 60,
                      [](CLI::App& app) {
                        CLI::App* c = app.add_subcommand(
                            "view",
                            "Live browser viewer: serves the mesh coloured by region, type or §3 split on a local "
                            "web server; move the §3 dividing line and re-segment (paper Fig. 9)");
                        addMeshInput(c, g.in);
                        c->add_option("--host", g.host, "Address to listen on (loopback unless --allow-remote)")
                            ->capture_default_str();
                        c->add_option("--port", g.port, "Port (0 = any free port; a port in use is an error)")
                            ->capture_default_str()
                            ->check(CLI::Range(0, 65535));
                        c->add_flag("--allow-remote", g.allow_remote,
                                    "Allow a --host that is not loopback (other machines can then reach the viewer; "
                                    "the API still needs the printed URL's token)");
                        c->add_option("--serve-seconds", g.serve_seconds, "Stop after this many seconds (0 = until Ctrl-C)")
                            ->check(CLI::NonNegativeNumber);
                        c->add_option("--threads", g.threads, "Worker threads (0 = all cores)")->check(CLI::NonNegativeNumber);
                        addParamOptions(c, g.params);
                        return c;
                      },
                      runView}};

}  // namespace
}  // namespace cadseg::cli
