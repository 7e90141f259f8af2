// Every pipeline parameter by name: one list (visitParams) drives the
// command-line options, `cadseg params`, `--params FILE.json` and the
// parameters recorded in PREFIX.json.
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cadseg/pipeline.h"

namespace cadseg::cli {

nlohmann::ordered_json paramsToJson(const PipelineParams& p);
// Applies the keys present in j; unknown sections or keys are an error.
void paramsFromJson(const nlohmann::json& j, PipelineParams& p, const std::string& source);

// Adds one option per parameter (bound into `bound`) plus --params FILE.
struct ParamOptions {
  PipelineParams bound;
  std::string params_file;
  struct Entry {
    std::string section, key;
    CLI::Option* opt;
  };
  std::vector<Entry> entries;
};
void addParamOptions(CLI::App* cmd, ParamOptions& po);
// Defaults <- --params file <- options given on the command line.
PipelineParams resolveParams(const ParamOptions& po);

}  // namespace cadseg::cli
