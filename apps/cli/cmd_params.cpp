// `cadseg params`: the default parameters as the JSON that --params reads;
// `--schema`: the registry itself.
#include <iostream>

#include "cli.h"
#include "params.h"

namespace cadseg::cli {
namespace {

bool schema = false;

CommandRegistrar reg{{"params", 80,
                      [](CLI::App& app) {
                        CLI::App* c = app.add_subcommand("params",
                                                         "Print the default parameters as JSON (the format of "
                                                         "`cadseg segment --params FILE.json`; edit and pass it back)");
                        c->add_flag("--schema", schema,
                                    "Print the parameter list instead: key, flag, paper symbol, type, range, unit, "
                                    "help and default of each (for other front ends)");
                        return c;
                      },
                      [] {
                        if (schema) std::cout << paramsSchema().dump(2) << "\n";
                        else std::cout << paramsToJson(PipelineParams{}) << "\n";
                        return 0;
                      }}};

}  // namespace
}  // namespace cadseg::cli
