// The progress line of io/progress.hpp with an injected clock: silent for the first 2 s, then at most one line per
// 0.2 s, each "label: f %, rate unit/s, t s left" with f = done / total, rate = done / elapsed and
// t = (total - done) / rate; finish() ends the line only when one was drawn; a fit's phase after the run on the
// same line. And when it shows at all.
#include "foglab/io/progress.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace foglab {
namespace {

TEST(Progress, LineHasFractionRateAndTimeLeft) {
  // 300 of 1200 gyro s in 2.5 s: 25 %, 120 gyro s/s, 900 / 120 = 7.5 s left.
  EXPECT_EQ(progress_line("foglab deadband", 300.0, 1200.0, "gyro s", 2.5),
            "foglab deadband:  25.0 %, 120 gyro s/s, 7.5 s left");
  EXPECT_EQ(progress_line("x", 1200.0, 1200.0, "gyro s", 4.0), "x: 100.0 %, 300 gyro s/s");
  EXPECT_EQ(progress_line("x", 0.0, 1200.0, "gyro s", 3.0), "x:   0.0 %, 0 gyro s/s");
}

TEST(Progress, SilentForTwoSecondsThenThrottled) {
  double now = 100.0;
  std::ostringstream out;
  Progress p("foglab simulate", 1000.0, "gyro s", out, [&] { return now; });
  for (int i = 1; i <= 19; ++i) {  // up to 1.9 s: nothing
    now = 100.0 + 0.1 * i;
    p.update(50.0 * i);
  }
  EXPECT_EQ(out.str(), "");
  EXPECT_FALSE(p.drawn());
  now = 102.0;
  p.update(500.0);  // 50 %, 250 gyro s/s, 2 s left
  EXPECT_EQ(out.str(), "\rfoglab simulate:  50.0 %, 250 gyro s/s, 2.0 s left");
  now = 102.1;
  p.update(550.0);  // 0.1 s later: throttled
  EXPECT_EQ(out.str(), "\rfoglab simulate:  50.0 %, 250 gyro s/s, 2.0 s left");
  now = 102.5;
  p.update(625.0);  // 62.5 %, 250 gyro s/s, 1.5 s left
  EXPECT_EQ(out.str(), "\rfoglab simulate:  50.0 %, 250 gyro s/s, 2.0 s left"
                       "\rfoglab simulate:  62.5 %, 250 gyro s/s, 1.5 s left");
  now = 104.0;
  p.finish();
  // The last line (39 characters) is padded to the longest drawn (50) so none of the previous one is left over.
  EXPECT_TRUE(out.str().ends_with("\rfoglab simulate: 100.0 %, done in 4.0 s" + std::string(11, ' ') + "\n"));
  p.update(900.0);  // after finish: nothing
  EXPECT_TRUE(out.str().ends_with("\n"));
}

TEST(Progress, AShortRunPrintsNothingAtAll) {
  double now = 0.0;
  std::ostringstream out;
  Progress p("foglab allan", 10.0, "samples", out, [&] { return now; });
  for (int i = 0; i <= 10; ++i) {
    now = 0.15 * i;
    p.update(i);
  }
  p.finish();
  EXPECT_EQ(out.str(), "");
}

// After the run, a fit's phase: "label: fitting <fit>, <part> i of n, iteration j, t s" with t the time since the
// phase began; a new phase is drawn at once (past the delay), its updates throttled as the run's.
TEST(Progress, FitPhaseFollowsTheRunOnTheSameLine) {
  EXPECT_EQ(phase_line("foglab deadband", "fitting the swept loop", "pass 1 of 2, iteration 3", 2.14),
            "foglab deadband: fitting the swept loop, pass 1 of 2, iteration 3, 2.1 s");
  EXPECT_EQ(phase_line("x", "sizing", "", 0.0), "x: sizing, 0.0 s");
  EXPECT_EQ(Progress::fit_phase_name({"the swept loop", "pass", 1, 2, 3}), "fitting the swept loop");
  EXPECT_EQ(Progress::fit_phase_detail({"the swept loop", "pass", 1, 2, 3}), "pass 1 of 2, iteration 3");
  EXPECT_EQ(Progress::fit_phase_detail({"the swept loop", "", 1, 1, 7}), "iteration 7");

  double now = 0.0;
  std::ostringstream out;
  Progress p("foglab deadband", 100.0, "gyro s", out, [&] { return now; });
  now = 2.5;
  p.update(50.0);  // 50 %, 20 gyro s/s, 2.5 s left
  const std::string run = "\rfoglab deadband:  50.0 %, 20 gyro s/s, 2.5 s left";
  EXPECT_EQ(out.str(), run);
  now = 2.55;  // 0.05 s later the fit starts: its phase shows at once (the run's line is 49 characters)
  p.fit({"the swept loop", "pass", 1, 2, 0});
  const std::string pass1 = "\rfoglab deadband: fitting the swept loop, pass 1 of 2, iteration 0, 0.0 s";
  EXPECT_EQ(out.str(), run + pass1);
  now = 2.6;  // an iteration 0.05 s later: throttled
  p.fit({"the swept loop", "pass", 1, 2, 1});
  EXPECT_EQ(out.str(), run + pass1);
  now = 3.85;  // 1.3 s into the phase
  p.fit({"the swept loop", "pass", 1, 2, 2});
  const std::string iter2 = "\rfoglab deadband: fitting the swept loop, pass 1 of 2, iteration 2, 1.3 s";
  EXPECT_EQ(out.str(), run + pass1 + iter2);
  now = 3.9;  // a new phase: drawn at once (0.05 s after the last line), its clock from 0
  p.fit({"the noise-aware model", "pass", 2, 2, 0});
  const std::string pass2 = "\rfoglab deadband: fitting the noise-aware model, pass 2 of 2, iteration 0, 0.0 s";
  EXPECT_EQ(out.str(), run + pass1 + iter2 + pass2);
  now = 6.0;
  p.finish();  // the run's end, padded to the longest line drawn (79 characters, the last phase's)
  EXPECT_TRUE(out.str().ends_with("\rfoglab deadband: 100.0 %, done in 6.0 s" + std::string(79 - 39, ' ') + "\n"))
      << out.str();
}

TEST(Progress, AFitWithinTheDelayPrintsNothing) {
  double now = 0.0;
  std::ostringstream out;
  Progress p("foglab analyze", 0.0, "samples", out, [&] { return now; });
  for (int i = 0; i < 19; ++i) {
    now = 0.1 * i;
    p.fit({"the swept model", "stage", 1 + i / 5, 4, i % 5});
  }
  p.finish();
  EXPECT_EQ(out.str(), "");
  EXPECT_FALSE(p.drawn());
}

TEST(Progress, ShownOnATerminalUnlessJsonOrQuietOrForced) {
  EXPECT_TRUE(progress_enabled(false, false, false, true));
  EXPECT_FALSE(progress_enabled(false, false, false, false));  // stderr not a terminal
  EXPECT_FALSE(progress_enabled(false, false, true, true));    // --json
  EXPECT_FALSE(progress_enabled(false, true, false, true));    // --quiet
  EXPECT_TRUE(progress_enabled(true, false, true, false));     // --progress asks for it
}

}  // namespace
}  // namespace foglab
