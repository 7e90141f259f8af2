// The command-line side of the parameter registry (cadseg/params.h): one
// option per registered flag, `--params FILE.json`, and the parameters
// recorded in PREFIX.json. The names, help and ranges live in the library.
#pragma once
#include <CLI/CLI.hpp>
#include <deque>
#include <nlohmann/json.hpp>
#include <string>

#include "cadseg/params.h"
#include "cadseg/pipeline.h"

namespace cadseg::cli {

// paramsToJson as a JSON value, in the registry's order.
nlohmann::ordered_json paramsJson(const PipelineParams& p);
// The registry itself, for other front ends (`cadseg params --schema`,
// `cadseg view`'s /api/params): one object per parameter with key, flag,
// symbol, type, min, max, min_open, choices, unit, help, default, in_files.
nlohmann::ordered_json paramsSchema();

// Filled by addParamOptions: --params FILE and one option per parameter
// with a flag, each holding its text as given (checked by setParam).
struct ParamOptions {
  std::string params_file;
  struct Entry {
    const ParamInfo* info;
    std::string text;
    CLI::Option* opt = nullptr;
  };
  std::deque<Entry> entries;  // stable addresses: CLI11 binds into them
};
void addParamOptions(CLI::App* cmd, ParamOptions& po);
// Defaults <- --params file <- options given on the command line.
PipelineParams resolveParams(const ParamOptions& po);

}  // namespace cadseg::cli
