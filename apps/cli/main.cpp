// `cadseg` entry point: dispatches to the verbs registered by cmd_*.cpp and
// turns a cadseg::Error into one message on stderr and exit code 2.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <unistd.h>
#endif

#include "cadseg/error.h"
#include "cadseg/version.h"
#include "cli.h"

namespace {

// Large arrays on transparent huge pages: glibc's malloc asks for them when
// its tunable glibc.malloc.hugetlb=1 is set, which it reads at start only,
// so the process restarts itself once with it (a user's own setting of it,
// 0 included, is kept). Page faults were a fifth of a 1M-triangle run's CPU
// time (bench/README.md). A failed restart runs on as it is.
void preferHugePages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  const char* t = std::getenv("GLIBC_TUNABLES");
  if (t && std::strstr(t, "glibc.malloc.hugetlb")) return;
  const std::string v = (t && *t ? std::string(t) + ":" : std::string()) + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", v.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
#else
  (void)argv;
#endif
}

// Freed large arrays stay with malloc for the next stage instead of going
// back to the kernel (which zeroes every page again when it is touched
// anew: clear_page was 8% of a 1M-triangle run's samples): arrays up to
// 32 MB (glibc's largest mmap threshold) come from the heap, and the heap is
// not trimmed. Only the process's own peak is held, as it would be anyway.
//
// One malloc arena for all threads: with an arena per thread, what a TBB
// worker freed (its fit's point arrays) stayed in its arena while the main
// thread grew the other to its own peak, 17-21 MB more peak RSS at 1M
// triangles (bench/README.md) at no measured gain in time on 2 cores. A
// user's MALLOC_ARENA_MAX or glibc.malloc.arena_max is kept.
void keepFreedMemory() {
#if defined(__linux__) && defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const char* t = std::getenv("GLIBC_TUNABLES");
  if (!std::getenv("MALLOC_ARENA_MAX") && !(t && std::strstr(t, "glibc.malloc.arena_max"))) mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  preferHugePages(argv);
  keepFreedMemory();
  using namespace cadseg::cli;
  setCommandLine(argv);
  CLI::App app{"cadseg — segment CAD triangle meshes into planes, cylinders, cones and blend regions\n"
               "(Xiao, Lin, Xian, Gao: CAD mesh model segmentation by clustering, 2011, and beyond).\n"
               "Run `cadseg VERB --help` for each verb's options."};
  app.set_version_flag("--version", std::string("cadseg ") + cadseg::version());
  app.require_subcommand(1);
  auto& cmds = registry();
  std::stable_sort(cmds.begin(), cmds.end(), [](const Command& a, const Command& b) { return a.order < b.order; });
  std::map<CLI::App*, const Command*> chosen;
  for (const Command& c : cmds) chosen[c.setup(app)] = &c;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; usage errors exit 2 with CLI11's message.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, cmd] : chosen)
      if (sub->parsed()) return cmd->run();
  } catch (const cadseg::Error& e) {
    std::cerr << "cadseg: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "cadseg: error: out of memory; the input is too large for this machine "
                 "(try --max-triangles to refuse such files early)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cadseg: error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
