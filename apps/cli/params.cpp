// Pipeline parameters on the command line: CLI11 options registered from
// the library's registry (cadseg/params.h), strict parsing by setParam.
#include "params.h"

#include <fstream>
#include <sstream>

#include "cadseg/error.h"

namespace cadseg::cli {

namespace {

// Parameters given as a bare switch (no value) on the command line.
bool isSwitch(const ParamInfo& i) { return i.key() == "split.no_split"; }

std::string typeName(const ParamInfo& i) {
  switch (i.type) {
    case ParamType::Bool: return "BOOL";
    case ParamType::Int: return "INT";
    case ParamType::Real: return "FLOAT";
    case ParamType::OptionalReal: return "FLOAT";
    case ParamType::Choice: break;
  }
  std::string s;
  for (auto w : i.choices) s += (s.empty() ? "" : "|") + std::string(w);
  return s;
}

}  // namespace

nlohmann::ordered_json paramsJson(const PipelineParams& p) { return nlohmann::ordered_json::parse(paramsToJson(p)); }

nlohmann::ordered_json paramsSchema() {
  static const char* const kType[] = {"bool", "int", "real", "optional_real", "choice"};
  const PipelineParams d;
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const ParamInfo& i : paramRegistry()) {
    nlohmann::ordered_json e = {{"key", i.key()}, {"flag", i.flag}, {"symbol", i.symbol}, {"type", kType[int(i.type)]}};
    if (i.type != ParamType::Bool && i.type != ParamType::Choice)
      e.update({{"min", i.min}, {"max", i.max}, {"min_open", i.min_open}});
    if (i.type == ParamType::Choice) e["choices"] = i.choices;
    e.update({{"unit", i.unit}, {"range", i.range()}, {"help", i.help}, {"default", paramText(d, i)},
              {"in_files", i.in_files}});
    a.push_back(std::move(e));
  }
  return a;
}

void addParamOptions(CLI::App* cmd, ParamOptions& po) {
  cmd->add_option("--params", po.params_file, "JSON file of parameters (format: `cadseg params`); options given here override it")
      ->check(CLI::ExistingFile);
  po.entries.clear();
  const PipelineParams defaults;
  for (const ParamInfo& info : paramRegistry()) {
    if (info.flag.empty()) continue;  // set through --params only
    auto& e = po.entries.emplace_back(ParamOptions::Entry{&info, {}, nullptr});
    // A choice's help names its words already.
    const std::string flag(info.flag),
        help = info.type == ParamType::Choice ? std::string(info.help) : std::string(info.help) + "; " + info.range();
    if (isSwitch(info)) {
      e.opt = cmd->add_flag_callback(flag, [&e] { e.text = "true"; }, std::string(info.help));
      continue;
    }
    const std::string key = info.key();
    e.opt = cmd->add_option(flag, e.text, help)->type_name(typeName(info));
    if (info.type != ParamType::OptionalReal) e.opt->default_str(paramText(defaults, info));
    e.opt->check(CLI::Validator(
        [key](std::string& s) {
          PipelineParams scratch;
          try {
            setParam(scratch, key, s);
          } catch (const Error& err) {
            return std::string(err.what());
          }
          return std::string();
        },
        ""));
  }
}

PipelineParams resolveParams(const ParamOptions& po) {
  PipelineParams p;
  if (!po.params_file.empty()) {
    std::ifstream in(po.params_file);
    std::stringstream ss;
    ss << in.rdbuf();
    paramsFromJson(ss.str(), p, po.params_file);
  }
  // Options given on the command line win.
  for (const auto& e : po.entries)
    if (e.opt->count() > 0) setParam(p, e.info->key(), e.text);
  return p;
}

}  // namespace cadseg::cli
