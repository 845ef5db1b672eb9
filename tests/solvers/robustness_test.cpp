// Robustness suite (issue 9, item 6): a fixed seeded subset of the random variations of
// build/bin/stress_random (benchmarks/stress/variations.cpp), 30 per scenario, each
// scenario its own test so that ctest runs them in parallel. Every failure is reported
// with its seed and the `hydromech run ...` command reproducing it from the source root;
// the same runs: build/bin/stress_random --scenario NAME --runs 30 --seed 1.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "benchmarks/stress/variations.hpp"

namespace hydromech::stress {
namespace {

constexpr int kRuns = 30;
constexpr std::uint64_t kFirstSeed = 1;
// Per run, as stress_random's default. With the reduction (on by default) estop seed 21
// takes 20 s alone and 26 s beside a build: at rtol 1e-6 it rings at order 1 and 1 us steps
// through seconds of simulated time (docs/performance.md, "The reduction, on by default").
// A run chattering without end still fails here.
constexpr double kWallLimitSeconds = 60.0;

void ExpectNoFailures(const std::string& scenario) {
  const RunOptions options{HYDROMECH_SOURCE_DIR, kWallLimitSeconds};
  const std::string why = Unavailable(scenario, options.source_dir);
  if (!why.empty()) GTEST_SKIP() << scenario << ": " << why;
  int failures = 0;
  for (int k = 0; k < kRuns; ++k) {
    const Variation v = DrawVariation(scenario, kFirstSeed + k);
    const RunResult r = RunVariation(v, options);
    if (r.ok) continue;
    ++failures;
    ADD_FAILURE() << scenario << " seed " << v.seed << " (" << ExitKindName(r.kind)
                  << "): " << r.message.substr(0, r.message.find('\n')) << "\n    " << r.command;
  }
  EXPECT_EQ(failures, 0) << failures << " of " << kRuns << " variations of " << scenario << " failed";
}

// Emergency stops that failed in 1000 variations and what each now exercises:
// 210, 462, 530: IDA_CONV_FAIL at h ~ 5e-13 where flow control valve 8's compensator
// began to close with the C1 smoothed clamp (its exact clamp with events is the default
// now); 19: a stall at steps of 1e-7 s (BDF order 3-5 next to a turbulent orifice into a
// passage volume): 860 000 steps in the 0.3 s after the stop without the low-order dwell,
// about 200 000 for the whole run with it.
TEST(Robustness, EmergencyStopsThatOnceFailed) {
  const RunOptions options{HYDROMECH_SOURCE_DIR, 60.0};
  for (const std::uint64_t seed : {19, 210, 462, 530}) {
    const Variation v = DrawVariation("estop", seed);
    const RunResult r = RunVariation(v, options);
    EXPECT_TRUE(r.ok) << "estop seed " << seed << " (" << ExitKindName(r.kind) << "): " << r.message << "\n    "
                      << r.command;
    EXPECT_LT(r.steps, 500000) << "estop seed " << seed << " stalled: " << r.command;
  }
}

TEST(Robustness, ReducedBrakeSystemRandomVariations) { ExpectNoFailures("reduced"); }
TEST(Robustness, BrakeChannelEmergencyStopRandomVariations) { ExpectNoFailures("estop"); }
TEST(Robustness, FullCaliperRandomVariations) { ExpectNoFailures("full_caliper"); }

}  // namespace
}  // namespace hydromech::stress
