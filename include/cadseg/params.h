// Every PipelineParams field by name, once: section, key, command-line flag,
// paper symbol, default, allowed range, unit and help. The CLI's options,
// `cadseg params`, `--params FILE.json` and validate() all read this list,
// so a second front end (Python, the browser viewer) needs no copy of it.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "cadseg/pipeline.h"

namespace cadseg {

enum class ParamType {
  Bool,          // JSON true/false; text true/false/1/0/yes/no/on/off
  Int,           // an integer in [min, max]
  Real,          // a finite number in [min, max] (min excluded when min_open)
  OptionalReal,  // like Real, or unset (JSON null; text "none")
  Choice,        // one of `choices` (JSON string)
};

struct ParamInfo {
  std::string_view section;  // JSON section: split, pipeline, sparse, curvature, meanshift, typing
  std::string_view name;     // key within the section
  std::string_view flag;     // command-line flag ("--seed"), empty: --params files only
  std::string_view symbol;   // paper symbol ("α_p"), empty: none
  ParamType type = ParamType::Real;
  double min = 0, max = 0;   // allowed range, inclusive (Int, Real, OptionalReal)
  bool min_open = false;     // min itself excluded: (min, max]
  std::vector<std::string_view> choices;  // Choice: the allowed words, index = enum value
  std::string_view unit;     // "degrees", "scaled length", ... ; empty: a pure number
  std::string_view help;
  // false: an execution setting (threads), never in parameter files: it
  // cannot change the result.
  bool in_files = true;
  // The field itself, as a number (see paramValue / setParamValue).
  double (*get)(const PipelineParams&) = nullptr;
  void (*set)(PipelineParams&, double) = nullptr;

  std::string key() const;    // "section.name"
  std::string range() const;  // "[0, 180] degrees", "(0, 1]", "true or false", "paper or robust"
};

// The list, in the order `cadseg params` prints it.
const std::vector<ParamInfo>& paramRegistry();
// The entry for "section.name"; throws cadseg::Error naming the unknown key.
const ParamInfo& findParam(std::string_view key);

// A field's value as a number: Bool 0/1, Choice its index, OptionalReal NaN
// when unset. setParamValue stores v converted to the field's type, without
// a range check (validate() does that).
double paramValue(const PipelineParams& p, const ParamInfo& info);
void setParamValue(PipelineParams& p, const ParamInfo& info, double v);
// A field's value as text, as setParam reads it ("0.5", "true", "robust").
std::string paramText(const PipelineParams& p, const ParamInfo& info);

// Sets "section.name" from text, strictly: the whole text must be the
// value (no "1abc", "0x10", "nan", "inf", no blanks) and within its range.
// Throws cadseg::Error naming the parameter and its range.
void setParam(PipelineParams& p, std::string_view key, std::string_view text);

// Checks every field against its range (and that each choice is one of its
// words). Throws cadseg::Error naming the field, its value and the range.
void validate(const PipelineParams& p);

// The JSON of `cadseg params`: {"section": {"name": value, ...}, ...}
// (fields with in_files false left out), indented by `indent` spaces.
std::string paramsToJson(const PipelineParams& p, int indent = 2);
// Applies the keys present in `json` to p (the others keep their value).
// Unknown sections or keys, wrong types and values out of range are a
// cadseg::Error that names `source` and the key.
void paramsFromJson(std::string_view json, PipelineParams& p, std::string_view source);

}  // namespace cadseg
