// Beyond the paper: the parameter registry's reading, writing and range
// checks (params.h); the list itself is src/params_registry.cpp.
#include "cadseg/params.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cadseg/error.h"

namespace cadseg {

namespace {

bool isInteger(const ParamInfo& i) { return i.type == ParamType::Int; }

std::string number(const ParamInfo& i, double v) {
  if (isInteger(i) && std::isfinite(v)) return fmt::format("{}", int64_t(v));
  return fmt::format("{}", v);
}

bool inRange(const ParamInfo& i, double v) {
  switch (i.type) {
    case ParamType::Bool: return v == 0 || v == 1;
    case ParamType::Choice: return v >= 0 && v < double(i.choices.size()) && v == std::floor(v);
    case ParamType::OptionalReal:
      if (std::isnan(v)) return true;
      [[fallthrough]];
    default:
      return std::isfinite(v) && (i.min_open ? v > i.min : v >= i.min) && v <= i.max &&
             (!isInteger(i) || v == std::floor(v));
  }
}

[[noreturn]] void refuse(const ParamInfo& i, std::string_view source, const std::string& what) {
  const std::string src = source.empty() ? std::string() : std::string(source) + ": ";
  throw Error(src + "parameter " + i.key() + " " + what + "; allowed: " + i.range() + " (see `cadseg params`)");
}

void checked(PipelineParams& p, const ParamInfo& i, double v, std::string_view source, const std::string& shown) {
  if (!inRange(i, v)) refuse(i, source, "= " + shown + " is out of range");
  i.set(p, v);
}

// The whole of `text` as a number of the parameter's kind, or refused.
double parseNumber(const ParamInfo& i, std::string_view text) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (isInteger(i)) {
    int64_t n = 0;
    const auto r = std::from_chars(b, e, n);
    if (text.empty() || r.ec != std::errc() || r.ptr != e) refuse(i, {}, "'" + std::string(text) + "' is not an integer");
    return double(n);
  }
  double d = 0;
  const auto r = std::from_chars(b, e, d, std::chars_format::general);
  if (text.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(d))
    refuse(i, {}, "'" + std::string(text) + "' is not a finite number");
  return d;
}

}  // namespace

std::string ParamInfo::key() const { return std::string(section) + "." + std::string(name); }

std::string ParamInfo::range() const {
  if (type == ParamType::Bool) return "true or false";
  if (type == ParamType::Choice) {
    std::string s;
    for (size_t k = 0; k < choices.size(); ++k)
      s += fmt::format("{}{}", k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ", choices[k]);
    return s;
  }
  std::string s = min == std::numeric_limits<double>::lowest() && max == std::numeric_limits<double>::max()
                      ? std::string("any finite number")
                      : fmt::format("{}{}, {}]", min_open ? "(" : "[", number(*this, min), number(*this, max));
  if (type == ParamType::OptionalReal) s += ", or none";
  if (!unit.empty()) s += fmt::format(" {}", unit);
  return s;
}

const ParamInfo& findParam(std::string_view key) {
  for (const ParamInfo& i : paramRegistry())
    if (i.key() == key) return i;
  throw Error("unknown parameter '" + std::string(key) + "' (see `cadseg params` for the names)");
}

double paramValue(const PipelineParams& p, const ParamInfo& info) { return info.get(p); }
void setParamValue(PipelineParams& p, const ParamInfo& info, double v) { info.set(p, v); }

std::string paramText(const PipelineParams& p, const ParamInfo& i) {
  const double v = i.get(p);
  switch (i.type) {
    case ParamType::Bool: return v != 0 ? "true" : "false";
    case ParamType::Choice: return std::string(i.choices.at(size_t(v)));
    case ParamType::OptionalReal:
      if (std::isnan(v)) return "none";
      [[fallthrough]];
    default: return number(i, v);
  }
}

void setParam(PipelineParams& p, std::string_view key, std::string_view text) {
  const ParamInfo& i = findParam(key);
  const std::string shown(text);
  switch (i.type) {
    case ParamType::Bool:
      if (text == "true" || text == "1" || text == "yes" || text == "on") return i.set(p, 1);
      if (text == "false" || text == "0" || text == "no" || text == "off") return i.set(p, 0);
      refuse(i, {}, "'" + shown + "' is not a boolean");
    case ParamType::Choice:
      for (size_t k = 0; k < i.choices.size(); ++k)
        if (text == i.choices[k]) return i.set(p, double(k));
      refuse(i, {}, "'" + shown + "' is not one of the choices");
    case ParamType::OptionalReal:
      if (text == "none") return i.set(p, std::nan(""));
      [[fallthrough]];
    default: checked(p, i, parseNumber(i, text), {}, shown);
  }
}

void validate(const PipelineParams& p) {
  for (const ParamInfo& i : paramRegistry()) {
    const double v = i.get(p);
    if (!inRange(i, v)) refuse(i, {}, "= " + number(i, v) + " is out of range");
  }
}

std::string paramsToJson(const PipelineParams& p, int indent) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const ParamInfo& i : paramRegistry()) {
    if (!i.in_files) continue;
    auto& slot = j[std::string(i.section)][std::string(i.name)];
    const double v = i.get(p);
    switch (i.type) {
      case ParamType::Bool: slot = v != 0; break;
      case ParamType::Choice: slot = std::string(i.choices.at(size_t(v))); break;
      case ParamType::Int:
        if (i.min >= 0) slot = uint64_t(v);
        else slot = int64_t(v);
        break;
      case ParamType::OptionalReal:
        if (std::isnan(v)) slot = nullptr;
        else slot = v;
        break;
      case ParamType::Real: slot = v; break;
    }
  }
  return j.dump(indent);
}

namespace {

// One JSON value into its field: the type must match the parameter's.
void fromJsonValue(PipelineParams& q, const ParamInfo& i, const nlohmann::json& v, std::string_view src) {
  const std::string shown = v.dump();
  switch (i.type) {
    case ParamType::Bool:
      if (!v.is_boolean()) refuse(i, src, "= " + shown + " has the wrong type (true or false is needed)");
      return i.set(q, v.get<bool>() ? 1 : 0);
    case ParamType::Choice:
      if (v.is_string())
        for (size_t k = 0; k < i.choices.size(); ++k)
          if (v.get<std::string>() == i.choices[k]) return i.set(q, double(k));
      refuse(i, src, "= " + shown + " is not one of the choices");
    case ParamType::Int:
      if (!v.is_number_integer()) refuse(i, src, "= " + shown + " has the wrong type (an integer is needed)");
      return checked(q, i, v.is_number_unsigned() ? double(v.get<uint64_t>()) : double(v.get<int64_t>()), src, shown);
    case ParamType::OptionalReal:
      if (v.is_null()) return i.set(q, std::nan(""));
      [[fallthrough]];
    case ParamType::Real:
      if (!v.is_number()) refuse(i, src, "= " + shown + " has the wrong type (a number is needed)");
      return checked(q, i, v.get<double>(), src, shown);
  }
}

}  // namespace

void paramsFromJson(std::string_view json, PipelineParams& p, std::string_view source) {
  const std::string src(source);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw Error(src + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw Error(src + ": parameters must be a JSON object of sections (see `cadseg params`)");
  PipelineParams q = p;  // all or nothing
  for (auto& [s, sec] : j.items()) {
    bool known = false;
    for (const ParamInfo& i : paramRegistry()) known = known || (i.in_files && i.section == s);
    if (!known) throw Error(src + ": unknown parameter section '" + s + "' (see `cadseg params`)");
    if (!sec.is_object()) throw Error(src + ": section '" + s + "' must be an object");
    for (auto& [k, v] : sec.items()) {
      const ParamInfo* info = nullptr;
      for (const ParamInfo& i : paramRegistry())
        if (i.in_files && i.section == s && i.name == k) info = &i;
      if (!info) throw Error(src + ": unknown parameter '" + s + "." + k + "' (see `cadseg params`)");
      fromJsonValue(q, *info, v, src);
    }
  }
  p = q;
}

}  // namespace cadseg
