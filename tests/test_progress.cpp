// Progress and cancel (include/cadseg/progress.h) through segment(): the
// stages come in order with non-decreasing shares ending at 1, a false
// return cancels at that stage (Cancelled, nothing returned), and the
// callback never changes the result.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cadseg/pipeline.h"
#include "cadseg/progress.h"
#include "cadseg/synth.h"

using namespace cadseg;

namespace {

const std::vector<std::string> kStages = {"split", "sparse", "curvature", "meanshift", "typing", "done"};

struct Call {
  std::string stage;
  double share;
};

// A part with planes, cylinders and blends: every stage has work.
const Mesh& part() {
  static const Mesh m = makeFixture("filleted_block").mesh;
  return m;
}

std::vector<Call> record(const PipelineParams& p = {}) {
  std::vector<Call> calls;
  segment(part(), p, [&](std::string_view s, double f) {
    calls.push_back({std::string(s), f});
    return true;
  });
  return calls;
}

}  // namespace

TEST(Progress, StagesInOrderSharesNonDecreasingEndingAtOne) {
  const std::vector<Call> calls = record();
  ASSERT_FALSE(calls.empty());
  size_t pos = 0;  // index of the current stage in kStages
  std::vector<size_t> per_stage(kStages.size(), 0);
  for (size_t k = 0; k < calls.size(); ++k) {
    const auto it = std::find(kStages.begin() + pos, kStages.end(), calls[k].stage);
    ASSERT_NE(it, kStages.end()) << "stage '" << calls[k].stage << "' out of order at call " << k;
    pos = size_t(it - kStages.begin());
    ++per_stage[pos];
    EXPECT_GE(calls[k].share, 0.0);
    EXPECT_LE(calls[k].share, 1.0);
    if (k) {
      EXPECT_GE(calls[k].share, calls[k - 1].share) << calls[k].stage;
    }
  }
  for (size_t s = 0; s < kStages.size(); ++s) EXPECT_GE(per_stage[s], 1u) << kStages[s] << " never reported";
  EXPECT_EQ(calls.back().stage, "done");
  EXPECT_EQ(calls.back().share, 1.0);
  // The long passes report from inside: more than one call each, with
  // shares inside their planned range (curvature [0.4, 0.6]).
  EXPECT_GE(per_stage[1], 2u);  // Hough loop
  EXPECT_GE(per_stage[2], 2u);  // curvature chunks
  for (const Call& c : calls) {
    if (c.stage == "curvature") {
      EXPECT_TRUE(c.share >= 0.4 && c.share <= 0.6) << c.share;
    }
  }
}

TEST(Progress, CancelAtEachStageThrowsCancelled) {
  for (const std::string& stop : kStages) {
    SCOPED_TRACE(stop);
    std::vector<std::string> seen;
    bool returned = false;
    try {
      const Segmentation seg = segment(part(), {}, [&](std::string_view s, double) {
        seen.emplace_back(s);
        return s != stop;
      });
      returned = true;
    } catch (const Cancelled& e) {
      EXPECT_NE(std::string(e.what()).find(stop), std::string::npos) << e.what();
    }
    EXPECT_FALSE(returned) << "no result may come back after a cancel";
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back(), stop) << "the callback is not asked again after it cancelled";
  }
}

// A cancel in the middle of a parallel pass (curvature chunks on several
// threads) comes back as Cancelled from segment(), also with one thread.
TEST(Progress, CancelInsideAParallelPass) {
  const Mesh fine = sphere(10, 1.0).mesh;  // all dense, several curvature chunks
  ASSERT_GT(fine.numFaces(), 2000u);
  for (int threads : {0, 1}) {
    PipelineParams p;
    p.threads = threads;
    int after = 0;
    EXPECT_THROW(segment(fine, p,
                         [&](std::string_view s, double) {
                           if (s == "curvature") ++after;
                           return after < 3;
                         }),
                 Cancelled)
        << threads;
    EXPECT_EQ(after, 3);
  }
  // Cancelled is a cadseg::Error: front ends that catch Error see it.
  EXPECT_THROW(segment(part(), {}, [](std::string_view, double) { return false; }), Error);
}

TEST(Progress, ResultIdenticalWithAndWithoutCallback) {
  const Segmentation plain = segment(part());
  PipelineParams one;
  one.threads = 1;
  for (const PipelineParams& p : {PipelineParams{}, one}) {
    size_t n = 0;
    const Segmentation seen = segment(part(), p, [&](std::string_view, double) { return ++n > 0; });
    EXPECT_GT(n, 6u);
    EXPECT_EQ(seen.region_of_face, plain.region_of_face);
    ASSERT_EQ(seen.regions.size(), plain.regions.size());
    for (size_t r = 0; r < plain.regions.size(); ++r) EXPECT_EQ(seen.regions[r].type, plain.regions[r].type) << r;
    EXPECT_EQ(seen.neighbours, plain.neighbours);
  }
}

TEST(Progress, MonitorMapsStageFractionsToPlannedShares) {
  std::vector<Call> calls;
  ProgressMonitor m([&](std::string_view s, double f) {
    calls.push_back({std::string(s), f});
    return true;
  });
  m.plan("a", 0.0, 0.5);
  m.plan("b", 0.5, 1.0);
  m.at("a", 0.5);
  m.add("b", 1, 4);
  m.add("b", 1, 4);
  m.at("a", 1.0);  // a late report never moves the share back
  m.poll();
  ASSERT_EQ(calls.size(), 5u);
  EXPECT_EQ(calls[0].share, 0.25);
  EXPECT_EQ(calls[1].share, 0.625);
  EXPECT_EQ(calls[2].share, 0.75);
  EXPECT_EQ(calls[3].share, 0.75);
  EXPECT_EQ(calls[4].stage, "a");
  EXPECT_FALSE(m.cancelled());
  ProgressMonitor stop([](std::string_view, double) { return false; });
  EXPECT_THROW(stop.at("x", 0), Cancelled);
  EXPECT_TRUE(stop.cancelled());
  EXPECT_THROW(stop.poll(), Cancelled);  // stays cancelled
}
