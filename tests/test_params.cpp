// The parameter registry (include/cadseg/params.h): every field's default
// is valid, every field's range is enforced by name, the JSON round trip is
// exact, and text is parsed strictly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "cadseg/error.h"
#include "cadseg/params.h"

using namespace cadseg;

namespace {

// The Error message of f(), or "" when it did not throw.
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(Params, RegistryHasEachFieldOnceWithItsDefault) {
  std::set<std::string> keys, flags;
  const PipelineParams d;
  for (const ParamInfo& i : paramRegistry()) {
    EXPECT_TRUE(keys.insert(i.key()).second) << i.key();
    if (!i.flag.empty()) {
      EXPECT_TRUE(flags.insert(std::string(i.flag)).second) << i.flag;
    }
    EXPECT_FALSE(i.help.empty()) << i.key();
    EXPECT_TRUE(i.get && i.set) << i.key();
  }
  // Spot checks against the structs' own defaults.
  EXPECT_EQ(paramValue(d, findParam("sparse.seed")), 1.0);
  EXPECT_EQ(paramValue(d, findParam("curvature.beta_r")), 1.25);
  EXPECT_EQ(paramText(d, findParam("split.rule")), "robust");
  EXPECT_EQ(paramText(d, findParam("split.log_m_threshold")), "none");
  EXPECT_EQ(paramText(d, findParam("typing.merge")), "true");
  EXPECT_EQ(findParam("sparse.alpha_p").symbol, "α_p");
  EXPECT_EQ(findParam("sparse.accept_votes").flag, "--hough-votes");
  EXPECT_TRUE(keys.count("pipeline.threads"));
  EXPECT_TRUE(keys.count("meanshift.max_seeds"));
  // Deleted on another branch: not registered.
  for (const char* gone : {"typing.merge_refit", "typing.merge_refit_blends_only", "typing.facet_curved_max_faces",
                           "typing.absorb_area"})
    EXPECT_EQ(keys.count(gone), 0u) << gone;
  EXPECT_GE(keys.size(), 95u);
}

TEST(Params, EveryDefaultPassesValidate) {
  EXPECT_NO_THROW(validate(PipelineParams{}));
  const PipelineParams d;
  for (const ParamInfo& i : paramRegistry()) {
    // Each default also parses back from its own text.
    PipelineParams p;
    EXPECT_NO_THROW(setParam(p, i.key(), paramText(d, i))) << i.key();
    EXPECT_EQ(paramText(p, i), paramText(d, i)) << i.key();
  }
}

// Each numeric field set just outside its range (and to NaN, for reals) is
// refused by validate with the field's key, the value and the range.
TEST(Params, EachFieldOutOfRangeIsRefusedByName) {
  size_t tested = 0, numeric = 0;
  for (const ParamInfo& i : paramRegistry()) {
    if (i.type != ParamType::Int && i.type != ParamType::Real && i.type != ParamType::OptionalReal) continue;
    ++numeric;
    std::vector<double> bad;
    if (i.max < std::numeric_limits<double>::max()) bad.push_back(i.max + std::max(1.0, std::abs(i.max) * 1e-3));
    if (i.min_open) bad.push_back(i.min);
    else if (i.min > std::numeric_limits<double>::lowest()) bad.push_back(i.min - std::max(1.0, std::abs(i.min) * 1e-3));
    if (i.type == ParamType::Real) bad.push_back(std::nan(""));
    if (i.type != ParamType::Int) bad.push_back(std::numeric_limits<double>::infinity());
    size_t mine = 0;
    for (double v : bad) {
      PipelineParams p;
      setParamValue(p, i, v);
      const double s = paramValue(p, i);
      // An unsigned field cannot hold a value below 0: it saturates into the range.
      if (std::isfinite(s) && s >= i.min && s <= i.max && !(i.min_open && s == i.min)) continue;
      const std::string msg = errorOf([&] { validate(p); });
      ASSERT_FALSE(msg.empty()) << i.key() << " = " << v << " accepted";
      EXPECT_NE(msg.find(i.key()), std::string::npos) << msg;
      EXPECT_NE(msg.find(i.range()), std::string::npos) << msg;
      ++mine;
    }
    EXPECT_GE(mine, 1u) << i.key() << ": no out-of-range value tried";
    tested += mine;
  }
  EXPECT_GE(numeric, 60u);
  EXPECT_GT(tested, numeric);
}

TEST(Params, ValidateMessageNamesFieldValueAndRange) {
  PipelineParams p;
  p.typing.fit_rel_tol = 0;
  const std::string msg = errorOf([&] { validate(p); });
  EXPECT_NE(msg.find("typing.fit_rel_tol"), std::string::npos) << msg;
  EXPECT_NE(msg.find("= 0 "), std::string::npos) << msg;
  EXPECT_NE(msg.find("(0, 1]"), std::string::npos) << msg;
  p = {};
  p.meanshift.crease_angle_deg = 181;
  EXPECT_NE(errorOf([&] { validate(p); }).find("[0, 180] degrees"), std::string::npos);
}

TEST(Params, JsonRoundTripIsExact) {
  PipelineParams p;
  p.sparse.seed = 123456789012345ull;
  p.sparse.alpha_p = 0.1 + 0.2;  // not a short decimal
  p.split.rule = SplitRule::Paper;
  p.split.log_m_threshold = -3.25;
  p.curvature.method = CurvatureMethod::PaperSphere;
  p.typing.merge = false;
  p.meanshift.max_seeds = 77;
  const std::string j = paramsToJson(p);
  PipelineParams q;
  paramsFromJson(j, q, "test");
  EXPECT_EQ(paramsToJson(q), j);
  EXPECT_EQ(q.sparse.seed, p.sparse.seed);
  EXPECT_EQ(q.sparse.alpha_p, p.sparse.alpha_p);
  EXPECT_EQ(q.split.rule, SplitRule::Paper);
  EXPECT_EQ(q.split.log_m_threshold, -3.25);
  EXPECT_EQ(q.curvature.method, CurvatureMethod::PaperSphere);
  EXPECT_FALSE(q.typing.merge);
  // A partial file changes only its keys; null unsets the optional.
  PipelineParams r = p;
  paramsFromJson(R"({"sparse": {"seed": 5}, "split": {"log_m_threshold": null}})", r, "test");
  EXPECT_EQ(r.sparse.seed, 5u);
  EXPECT_FALSE(r.split.log_m_threshold);
  EXPECT_EQ(r.sparse.alpha_p, p.sparse.alpha_p);
  // Execution settings stay out of files.
  EXPECT_EQ(j.find("threads"), std::string::npos);
}

TEST(Params, JsonUnknownKeysWrongTypesAndRangesAreRefused) {
  PipelineParams p;
  const std::string before = paramsToJson(p);
  auto refuse = [&](const char* json, const char* needle) {
    const std::string msg = errorOf([&] { paramsFromJson(json, p, "f.json"); });
    EXPECT_NE(msg.find(needle), std::string::npos) << json << " -> " << msg;
    EXPECT_NE(msg.find("f.json"), std::string::npos) << msg;
    EXPECT_EQ(paramsToJson(p), before) << "a refused file must change nothing";
  };
  refuse(R"({"sparse": {"sed": 3}})", "sparse.sed");
  refuse(R"({"sprase": {}})", "sprase");
  refuse(R"({"typing": {"absorb_area": 0}})", "typing.absorb_area");
  refuse(R"({"pipeline": {"threads": 2}})", "pipeline.threads");
  refuse(R"({"sparse": {"seed": 1, "min_points": 2.5}})", "sparse.min_points");
  refuse(R"({"sparse": {"seed": "3"}})", "sparse.seed");
  refuse(R"({"typing": {"merge": 1}})", "typing.merge");
  refuse(R"({"split": {"rule": "fast"}})", "paper or robust");
  refuse(R"({"meanshift": {"beta_g": -1}})", "meanshift.beta_g");
  refuse(R"({"sparse": [1]})", "sparse");
  refuse("[]", "object");
  refuse("{", "not valid JSON");
}

TEST(Params, SetParamParsesStrictly) {
  PipelineParams p;
  setParam(p, "sparse.seed", "42");
  EXPECT_EQ(p.sparse.seed, 42u);
  setParam(p, "curvature.beta_r", "1.5e0");
  EXPECT_EQ(p.curvature.beta_r, 1.5);
  setParam(p, "typing.merge", "false");
  EXPECT_FALSE(p.typing.merge);
  setParam(p, "split.log_m_threshold", "-2");
  EXPECT_EQ(p.split.log_m_threshold, -2.0);
  setParam(p, "split.log_m_threshold", "none");
  EXPECT_FALSE(p.split.log_m_threshold);
  setParam(p, "split.rule", "paper");
  EXPECT_EQ(p.split.rule, SplitRule::Paper);
  const PipelineParams kept = p;
  for (const char* bad : {"1abc", "0x10", "abc", "nan", "inf", "", " 1", "1 ", "+1", "2.5", "1e3", "-1"}) {
    const std::string msg = errorOf([&] { setParam(p, "sparse.seed", bad); });
    EXPECT_NE(msg.find("sparse.seed"), std::string::npos) << "'" << bad << "' -> " << msg;
    EXPECT_NE(msg.find("[0, 9007199254740992]"), std::string::npos) << msg;
  }
  for (const char* bad : {"1abc", "0x10", "abc", "nan", "-inf", "", "2"}) {
    const std::string msg = errorOf([&] { setParam(p, "split.tiny_area", bad); });
    EXPECT_NE(msg.find("split.tiny_area"), std::string::npos) << "'" << bad << "' -> " << msg;
    EXPECT_NE(msg.find("[0, 1]"), std::string::npos) << msg;
  }
  EXPECT_NE(errorOf([&] { setParam(p, "typing.merge", "maybe"); }).find("true or false"), std::string::npos);
  EXPECT_NE(errorOf([&] { setParam(p, "split.rule", "Paper"); }).find("paper or robust"), std::string::npos);
  EXPECT_NE(errorOf([&] { setParam(p, "sparse.nope", "1"); }).find("sparse.nope"), std::string::npos);
  EXPECT_EQ(paramsToJson(p), paramsToJson(kept));
}
