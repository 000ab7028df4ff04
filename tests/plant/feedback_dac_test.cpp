#include "foglab/plant/feedback_dac.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace foglab {
namespace {

FeedbackDac::Params params() {
  return {.ramp_bits = 8, .bits = 10, .v_pi_v = 2.0, .gain_error = 0.0, .sample_period_s = 1e-8,
          .settling_time_constant_s = 0.0, .glitch_v_s = 0.0};
}

TEST(FeedbackDac, RejectsBadParameters) {
  auto p = params();
  p.bits = 6;
  EXPECT_THROW(FeedbackDac{p}, InputError);
  p = params();
  p.v_pi_v = 0.0;
  EXPECT_THROW(FeedbackDac{p}, InputError);
  p = params();
  p.settling_time_constant_s = -1.0;
  EXPECT_THROW(FeedbackDac{p}, InputError);
}

TEST(FeedbackDac, TwoPiFullScaleWithGainErrorAndTrim) {
  // V = c (2 Vpi / 2^N)(1 + gain_error)(1 + trim): 2^N codes are V_2pi = 2 Vpi.
  auto p = params();
  p.gain_error = 0.02;
  FeedbackDac dac(p);
  dac.set_code(256);
  EXPECT_DOUBLE_EQ(dac.step(), 4.0 * 1.02);
  dac.set_trim(1.0 / 1.02 - 1.0);
  dac.set_code(-128);
  EXPECT_NEAR(dac.step(), -2.0, 1e-15);
}

TEST(FeedbackDac, FirstOrderSettling) {
  // v_i = v_{i-1} + a (V - v_{i-1}), a = 1 - exp(-dt / tau): after i samples V (1 - exp(-i dt / tau)).
  auto p = params();
  p.settling_time_constant_s = 3e-8;
  FeedbackDac dac(p);
  dac.set_code(100);
  const double target = 100 * 4.0 / 256;
  for (int i = 1; i <= 10; ++i) EXPECT_NEAR(dac.step(), target * (1.0 - std::exp(-i * 1e-8 / 3e-8)), 1e-12);
}

TEST(FeedbackDac, GlitchIsLargestAtTheMajorCarry) {
  // First sample after a change: + G w / dt, w = ((c XOR c_prev) mod 2^B) / (2^B - 1).
  auto p = params();
  p.glitch_v_s = 1e-9;
  FeedbackDac dac(p);
  dac.set_code(511);
  dac.step();
  dac.set_code(512);  // 0111111111 -> 1000000000: every bit of B = 10 toggles
  const double v = 512 * 4.0 / 256;
  EXPECT_NEAR(dac.step(), v + 1e-9 / 1e-8, 1e-12);
  EXPECT_DOUBLE_EQ(dac.step(), v);  // only the first sample
  dac.set_code(513);                // one LSB toggles
  EXPECT_NEAR(dac.step() - 513 * 4.0 / 256, 1e-9 / 1e-8 / 1023.0, 1e-12);
  FeedbackDac copy = dac;
  copy.set_code(7);
  dac.set_code(7);
  EXPECT_EQ(copy.step(), dac.step());
}

}  // namespace
}  // namespace foglab
