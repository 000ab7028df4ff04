// The long-run policy of cli/run_time_estimate.hpp: the estimate from the stated throughputs, refusal beyond the
// consent limit naming the option, the estimate on stderr for a long run that was allowed, silence for a short one.
#include "foglab/cli/run_time_estimate.hpp"

#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "test_gyro.hpp"

namespace foglab::cli {
namespace {

// The stderr text of `f`.
template <class F>
std::string stderr_of(F f) {
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  try {
    f();
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  return captured.str();
}

TEST(RunTimeEstimate, IsStepsOverThroughput) {
  const GyroConfig c = test::paper_gyro();
  EXPECT_DOUBLE_EQ(estimated_run_s(2e7, EngineKind::kPhase, c), 1.0);
  EXPECT_DOUBLE_EQ(estimated_run_s(2e7, EngineKind::kSample, c), static_cast<double>(c.sample.samples_per_tau));
}

TEST(RunTimeEstimate, RefusesBeyondTheConsentLimitUnlessAllowed) {
  const GyroConfig c = test::paper_gyro();
  const double too_long = 1.01 * kMaxRunWithoutConsent_s * kPhaseStepsPerS;
  try {
    check_run_time("simulate", "--duration", too_long, EngineKind::kPhase, c, false, false);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--duration: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("--allow-long"), std::string::npos) << e.what();
  }
  const std::string said =
      stderr_of([&] { check_run_time("simulate", "--duration", too_long, EngineKind::kPhase, c, true, false); });
  EXPECT_NE(said.find("estimated run time 60.6 min"), std::string::npos) << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1);
  EXPECT_TRUE(
      stderr_of([&] { check_run_time("simulate", "--duration", too_long, EngineKind::kPhase, c, true, true); })
          .empty());
}

TEST(RunTimeEstimate, ShortRunsAreSilent) {
  const GyroConfig c = test::paper_gyro();
  const double short_run = 0.9 * kAnnounceRun_s * kPhaseStepsPerS;
  EXPECT_TRUE(
      stderr_of([&] { check_run_time("simulate", "--duration", short_run, EngineKind::kPhase, c, false, false); })
          .empty());
}

}  // namespace
}  // namespace foglab::cli
