// The ramp accumulator's header claims: ranges, reset jumps of exactly 2 pi, DAC code ranges; and the DAC step and
// rate integrator kernels.
#include "foglab/loop/ramp.hpp"

#include <gtest/gtest.h>

#include "foglab/core/rng.hpp"
#include "foglab/loop/dac_step.hpp"

namespace foglab {
namespace {

template <RampReset A>
void check_architecture(std::int64_t lo, std::int64_t hi) {
  RampAccumulator<A> r({15});
  Xoshiro256pp rng(3);
  std::int64_t unwrapped = 0;
  std::int64_t net = 0;
  for (int i = 0; i < 200000; ++i) {
    // Steps of either sign up to 0.9 pi.
    const auto s = static_cast<std::int64_t>((rng.uniform01() - 0.5) * 1.8 * static_cast<double>(kPiUnits));
    unwrapped += s;
    net += r.step(s);
    ASSERT_GE(r.ramp, lo);
    ASSERT_LT(r.ramp, hi);
    // The register is the unwrapped ramp less a whole number of 2 pi resets.
    ASSERT_EQ(r.ramp + net * kTwoPiUnits, unwrapped);
    ASSERT_GE(r.code() + r.code_offset(), 0);
    ASSERT_LT(r.code() + r.code_offset(), r.code_count());
  }
}

TEST(RampAccumulator, WrapStaysInZeroToTwoPi) { check_architecture<RampReset::kWrap>(0, kTwoPiUnits); }
TEST(RampAccumulator, CenteredStaysInMinusPiToPi) {
  check_architecture<RampReset::kCentered>(-kPiUnits, kPiUnits);
}
TEST(RampAccumulator, BipolarStaysInsideMinusTwoPiToTwoPi) {
  check_architecture<RampReset::kBipolar>(-kTwoPiUnits + 1, kTwoPiUnits);
}

TEST(RampAccumulator, BipolarResetsTowardZeroWhenTwoPiIsReached) {
  RampAccumulator<RampReset::kBipolar> r({15});
  r.ramp = kTwoPiUnits - 10;
  EXPECT_EQ(r.step(10), 1);  // reaching 2 pi resets
  EXPECT_EQ(r.ramp, 0);
  r.ramp = -kTwoPiUnits + 5;
  EXPECT_EQ(r.step(-5), -1);
  EXPECT_EQ(r.ramp, 0);
  r.ramp = kTwoPiUnits - 10;
  EXPECT_EQ(r.step(9), 0);  // just below: no reset, the DAC needs its N+1th bit
  EXPECT_EQ(r.code(), (std::int64_t{1} << 15) - 1);
}

TEST(RampAccumulator, CodeIsTheTopBits) {
  RampAccumulator<RampReset::kWrap> r({12});
  r.ramp = (std::int64_t{5} << (kPhaseBits - 12)) + 123;
  EXPECT_EQ(r.code(), 5);
  RampAccumulator<RampReset::kCentered> c({12});
  c.ramp = -1;  // just below zero: floor gives code -1
  EXPECT_EQ(c.code(), -1);
}

TEST(RampAccumulator, CopiesContinueIdentically) {
  RampAccumulator<RampReset::kBipolar> a({15});
  for (int i = 0; i < 100; ++i) a.step(kPiUnits / 7);
  RampAccumulator<RampReset::kBipolar> b = a;
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.step(kPiUnits / 3 + i), b.step(kPiUnits / 3 + i));
  EXPECT_EQ(a.ramp, b.ramp);
}

TEST(DacStep, ResetsAreInvisible) {
  DacStep d({15});
  d.reset((std::int64_t{1} << 15) - 2);
  // From code 2^15 - 2 to code 1 after a wrap: a step of +3 codes, not -32765.
  EXPECT_EQ(d.step(1), 3 * (std::int64_t{1} << (kPhaseBits - 15)));
  // Bipolar reset from +2^15 - 1 to 0 (R dropped by 2 pi while rising one code).
  d.reset((std::int64_t{1} << 15) - 1);
  EXPECT_EQ(d.step(0), 1 * (std::int64_t{1} << (kPhaseBits - 15)));
  EXPECT_EQ(d.step(-4), -4 * (std::int64_t{1} << (kPhaseBits - 15)));
}

}  // namespace
}  // namespace foglab
