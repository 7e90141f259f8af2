// `cadseg params`: the default parameters as the JSON that --params reads.
#include <iostream>

#include "cli.h"
#include "cadseg/params.h"

namespace cadseg::cli {
namespace {

CommandRegistrar reg{{"params", 80,
                      [](CLI::App& app) {
                        return app.add_subcommand("params",
                                                  "Print the default parameters as JSON (the format of "
                                                  "`cadseg segment --params FILE.json`; edit and pass it back)");
                      },
                      [] {
                        std::cout << paramsToJson(PipelineParams{}) << "\n";
                        return 0;
                      }}};

}  // namespace
}  // namespace cadseg::cli
