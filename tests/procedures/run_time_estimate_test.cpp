// The long-run policy of procedures/run_time_estimate.hpp: the estimate from the stated throughputs, refusal beyond
// the consent limit naming the option, an announcement for a long run that was allowed, none for a short one.
#include "foglab/procedures/run_time_estimate.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

TEST(RunTimeEstimate, IsStepsOverThroughput) {
  const GyroConfig c = test::paper_gyro();
  EXPECT_DOUBLE_EQ(estimated_run_s(kPhaseStepsPerS, EngineKind::kPhase, c), 1.0);
  EXPECT_DOUBLE_EQ(estimated_run_s(2e7, EngineKind::kSample, c), static_cast<double>(c.sample.samples_per_tau));
}

TEST(RunTimeEstimate, RefusesBeyondTheConsentLimitUnlessAllowed) {
  const GyroConfig c = test::paper_gyro();
  const double too_long = 1.01 * kMaxRunWithoutConsent_s * kPhaseStepsPerS;
  try {
    (void)check_run_time_consent("--duration", too_long, EngineKind::kPhase, c, false);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--duration: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("--allow-long"), std::string::npos) << e.what();
  }
  const auto said = check_run_time_consent("--duration", too_long, EngineKind::kPhase, c, true);
  ASSERT_TRUE(said);
  EXPECT_NE(said->find("estimated run time 60.6 min"), std::string::npos) << *said;
  EXPECT_EQ(std::count(said->begin(), said->end(), '\n'), 0);
}

TEST(RunTimeEstimate, ShortRunsAreSilent) {
  const GyroConfig c = test::paper_gyro();
  const double short_run = 0.9 * kAnnounceRun_s * kPhaseStepsPerS;
  EXPECT_FALSE(check_run_time_consent("--duration", short_run, EngineKind::kPhase, c, false));
}

}  // namespace
}  // namespace foglab
