// Resets counted as ramp periods (loop/ramp.hpp period()): chatter across the wrap point is no reset, a full sweep
// of the range is one, with its sign; and on both engines the counted resets are the ramp's net travel in periods.
//
// The claims checked (loop/ramp.hpp): chatter across the wrap point counts nothing; over a one-way sweep the signed
// count P is the unwrapped travel U / 2 pi to a period at each end (on an engine's run from the start: one period,
// 1.5 centered); every bipolar reset counts; and the first wrap after the ramp reverses is counted.
#include <cmath>
#include <cstdint>
#include <memory>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/rng.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

template <RampReset A>
struct Counts {
  std::int64_t periods = 0;  // signed
  std::int64_t counted = 0;  // |periods| summed
  std::int64_t jumps = 0;
};

template <RampReset A>
void step(RampAccumulator<A>& r, std::int64_t s, Counts<A>& c) {
  const std::int64_t jump = r.step(s);
  const std::int64_t p = r.period(jump);
  c.periods += p;
  c.counted += (p != 0);
  c.jumps += (jump != 0);
}

// The wrap point at the top of the range, register units (wrap: 2 pi = 0; bipolar: its +2 pi end).
template <RampReset A>
std::int64_t wrap_point() {
  if constexpr (A == RampReset::kWrap) return kTwoPiUnits;
  else if constexpr (A == RampReset::kCentered) return kPiUnits;
  else return kTwoPiUnits;
}

template <RampReset A>
void chatter_is_no_period() {
  RampAccumulator<A> r({15});
  Counts<A> c;
  // Sweep up through the far half and across the wrap, then stop 2 LSB below the wrap point, then cross it back
  // and forth 1000 times by +-5 LSB steps.
  const std::int64_t lsb = std::int64_t{1} << (kPhaseBits - 15);
  for (int i = 0; i < 20; ++i) step(r, kPiUnits / 8, c);
  const std::int64_t target = wrap_point<A>() - 2 * lsb;
  while (!(r.ramp >= target - kPiUnits / 8 && r.ramp < target)) step(r, kPiUnits / 8, c);
  step(r, target - r.ramp, c);
  const Counts<A> before = c;
  for (int i = 0; i < 1000; ++i) step(r, (i % 2 == 0 ? 5 : -5) * lsb, c);
  if constexpr (A == RampReset::kBipolar) {
    // A bipolar reset puts the ramp at 0, far from +-2 pi: no chatter possible, every reset a period.
    EXPECT_EQ(c.counted - before.counted, c.jumps - before.jumps);
  } else {
    // The first crossing completes the sweep that led there; the 999 after it are chatter.
    EXPECT_GE(c.jumps - before.jumps, 999);
    EXPECT_EQ(c.counted - before.counted, 1);
  }
}

TEST(RampPeriods, ChatterAcrossTheWrapIsNoPeriod) {
  chatter_is_no_period<RampReset::kWrap>();
  chatter_is_no_period<RampReset::kCentered>();
  chatter_is_no_period<RampReset::kBipolar>();
}

template <RampReset A>
void periods_follow_the_travel() {
  RampAccumulator<A> r({15});
  Counts<A> c;
  Xoshiro256pp rng(7);
  int128 unwrapped = 0;
  // Random walks with a drift of either sign and noise steps up to 0.05 pi (the regime of a loop: chatter far below the
  // pi/2 margin of the far half): sweeps, reversals and chatter mixed.
  for (int leg = 0; leg < 40; ++leg) {
    const double drift = (leg % 2 == 0 ? 1.0 : -1.0) * 0.01 * (1 + leg % 5);
    const std::int64_t p0 = c.periods;
    const int128 u0 = unwrapped;
    for (int i = 0; i < 20000; ++i) {
      const auto s = static_cast<std::int64_t>((drift + 0.1 * (rng.uniform01() - 0.5)) * static_cast<double>(kPiUnits));
      unwrapped += s;
      step(r, s, c);
    }
    // One leg is a one-way sweep between two reversals: its count is its travel to a period at each end.
    const double travel = static_cast<double>(unwrapped - u0) / static_cast<double>(kTwoPiUnits);
    ASSERT_LE(std::abs(static_cast<double>(c.periods - p0) - travel), 2.0) << "leg " << leg;
  }
  // Each counted period is a sweep: every count between sign changes of the travel is at least a period apart.
  EXPECT_LE(c.counted, c.jumps);
}

// A sweep down the range, then back up: the first wrap after the reversal completes a sweep and counts.
template <RampReset A>
void reversal_counts() {
  RampAccumulator<A> r({15});
  Counts<A> c;
  for (int i = 0; i < 40; ++i) step(r, -kPiUnits / 8, c);  // 5 pi down
  const std::int64_t down = c.counted;
  for (int i = 0; i < 24; ++i) step(r, kPiUnits / 8, c);  // 3 pi up: across the wrap at least once
  EXPECT_GE(down, 2);
  EXPECT_GE(c.counted - down, 1);
  EXPECT_LE(std::abs(static_cast<double>(c.periods) - static_cast<double>(-40 + 24) / 16.0), 2.0);
}

TEST(RampPeriods, TheFirstWrapAfterAReversalCounts) {
  reversal_counts<RampReset::kWrap>();
  reversal_counts<RampReset::kCentered>();
}

TEST(RampPeriods, CountedPeriodsAreTheNetTravel) {
  periods_follow_the_travel<RampReset::kWrap>();
  periods_follow_the_travel<RampReset::kCentered>();
  periods_follow_the_travel<RampReset::kBipolar>();
}

// On an engine outside lock, with white noise that makes the ramp dither across its wrap point: resets equal the
// net travel in periods (to the header's bound), while the wraps count the chatter too.
template <class Engine>
void engine_counts(const GyroConfig& c, double phi, std::int64_t steps, bool expect_chatter) {
  Engine e(c, std::make_shared<ConstantRate>(phi / derive(c).sagnac_scale_s));
  e.advance(steps);
  const double travel = e.unwrapped_ramp_rad() / kTwoPi;
  // A one-way sweep: the counted resets are |P|, within the header's bound of the travel.
  const double bound = c.loop.ramp_reset == RampReset::kCentered ? 1.5 : 1.0;
  EXPECT_NEAR(static_cast<double>(e.total_resets()), std::abs(travel), bound + 1e-9);
  if (c.loop.ramp_reset == RampReset::kBipolar) {
    EXPECT_EQ(e.total_wraps(), e.total_resets());
  }
  if (expect_chatter) {
    EXPECT_GT(e.total_wraps(), e.total_resets() + 10);
  }
}

TEST(RampPeriods, PhaseEngineResetsAreRampPeriodsInEachArchitecture) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    SCOPED_TRACE(static_cast<int>(a));
    // The compact gyro of examples/compact500.toml: 12-bit ramp, k = 2e-5, ARW 0.003 deg/sqrt(h) (sigma_phi per tau
    // far above the reading per tau near the edge, so the ramp dithers across its wrap point many times).
    GyroConfig c = test::linear_gyro(2e-5, a, 12);
    c.optics.coil_length_m = 500.0;
    c.optics.coil_diameter_m = 0.07;
    c.noise.arw_deg_per_sqrt_h = 0.003;
    const double band = a == RampReset::kCentered ? kPi * 2e-5 : kTwoPi * 2e-5;
    const bool chatter = a != RampReset::kBipolar;
    engine_counts<PhaseEngine>(c, 1.3 * band, 4'000'000, chatter);
    engine_counts<PhaseEngine>(c, -1.3 * band - (a == RampReset::kWrap ? band : 0.0), 4'000'000, chatter);
    c.noise.arw_deg_per_sqrt_h = 0.0;
    engine_counts<PhaseEngine>(c, 3.0 * band, 2'000'000, false);
  }
}

TEST(RampPeriods, SampleEngineResetsAreRampPeriodsInEachArchitecture) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    SCOPED_TRACE(static_cast<int>(a));
    GyroConfig c = test::sample_gyro(a, 12);
    c.noise.arw_deg_per_sqrt_h = 0.05;
    c.crosstalk.model = CrosstalkModel::kLinear;
    c.crosstalk.k = 1e-3;
    engine_counts<SampleEngine>(c, 3.0 * kTwoPi * 1e-3, 100'000, false);
    engine_counts<SampleEngine>(c, -4.0 * kTwoPi * 1e-3, 100'000, false);
  }
}

}  // namespace
}  // namespace foglab
