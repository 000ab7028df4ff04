// plant/crosstalk_code_table.hpp: e(R) per DAC code in register units (2 pi = 2^48), over the architecture's code
// range, for each phase-domain model of PHYSICS.md section 4:
//   units[code + offset] = round(e(code LSB) 2^48 / 2 pi),  LSB = 2 pi / 2^N.
// Linear: e = k R gives round(k code 2^(48 - N)), an integer with no rounding when k is a power of two.
// Sine: e = A sin(R + theta). Table: samples over [0, 2 pi), linear between them, periodic in R.
#include "foglab/plant/crosstalk_code_table.hpp"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "test_gyro.hpp"

namespace foglab {
namespace {

constexpr long double kTwoPiL = 6.283185307179586476925286766559L;

struct Range {
  std::int64_t first, count;  // codes [first, first + count)
};
Range codes_of(RampReset a, int n) {
  const std::int64_t m = std::int64_t{1} << n;
  switch (a) {
    case RampReset::kWrap: return {0, m};
    case RampReset::kCentered: return {-m / 2, m};
    case RampReset::kBipolar: break;
  }
  return {-m, 2 * m};
}

std::int64_t at(const CrosstalkCodeTable& t, std::int64_t code) {
  return t.units[static_cast<std::size_t>(code + t.offset)];
}

TEST(CrosstalkCodeTable, LinearIsKTimesTheCodeExactly) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    for (int n : {4, 12, 15, 18}) {
      // k = 2^-10: e = 2^-10 code 2^(48 - N) units, an exact integer.
      const CrosstalkCodeTable t(test::linear_gyro(0x1.0p-10, a, n));
      const Range r = codes_of(a, n);
      ASSERT_TRUE(t.active);
      ASSERT_EQ(static_cast<std::int64_t>(t.units.size()), r.count) << static_cast<int>(a) << " " << n;
      ASSERT_EQ(t.offset, -r.first);
      std::int64_t wrong = 0;
      for (std::int64_t code = r.first; code < r.first + r.count; ++code) {
        wrong += at(t, code) != code * (std::int64_t{1} << (38 - n));
      }
      EXPECT_EQ(wrong, 0) << static_cast<int>(a) << " N " << n;
    }
  }
}

TEST(CrosstalkCodeTable, LinearWithAnyKIsRoundedToTheNearestUnit) {
  // k code 2^(48 - N) evaluated in long double: the table may differ from its nearest integer only where the double
  // product lands within a few ulps of a half unit, so by at most one unit (2.2e-14 rad).
  for (double k : {1e-4, 3.7e-7, 2.2e-3}) {
    for (RampReset a : {RampReset::kCentered, RampReset::kBipolar}) {
      const int n = 14;
      const CrosstalkCodeTable t(test::linear_gyro(k, a, n));
      const Range r = codes_of(a, n);
      for (std::int64_t code = r.first; code < r.first + r.count; code += 7) {
        const long double want = static_cast<long double>(k) * code * std::ldexp(1.0L, 48 - n);
        ASSERT_LE(std::abs(static_cast<long double>(at(t, code)) - std::round(want)), 1.0L) << k << " " << code;
      }
    }
  }
}

TEST(CrosstalkCodeTable, ExtendedForTheInjectorRunsTwoToTheNCodesFurther) {
  // With crosstalk from the summed drive the table covers c + J, J in [0, 2^N): 2^N more codes above the range,
  // the same linear law continued.
  const int n = 10;
  const CrosstalkCodeTable t(test::linear_gyro(0x1.0p-8, RampReset::kCentered, n), /*extend_for_injector=*/true);
  const Range r = codes_of(RampReset::kCentered, n);
  ASSERT_EQ(static_cast<std::int64_t>(t.units.size()), r.count + (std::int64_t{1} << n));
  for (std::int64_t code = r.first; code < r.first + r.count + (std::int64_t{1} << n); ++code) {
    ASSERT_EQ(at(t, code), code * (std::int64_t{1} << (40 - n))) << code;
  }
}

TEST(CrosstalkCodeTable, SineAtEveryCode) {
  // A sin(code LSB + theta) 2^48 / 2 pi, in long double; the double evaluation is within one unit of it (A 2^48 / 2
  // pi < 2^39 units, so a double's relative 1e-16 is below 1e-4 units, plus the rounding to an integer).
  for (RampReset a : {RampReset::kWrap, RampReset::kBipolar}) {
    for (double theta : {0.0, 0.8, -2.2}) {
      const double amp = 3e-4;
      const int n = 12;
      const CrosstalkCodeTable t(test::sine_gyro(amp, theta, a, n));
      const Range r = codes_of(a, n);
      ASSERT_EQ(static_cast<std::int64_t>(t.units.size()), r.count);
      for (std::int64_t code = r.first; code < r.first + r.count; ++code) {
        const long double phase = kTwoPiL * code / std::ldexp(1.0L, n);
        const long double want = amp * std::sin(phase + theta) * std::ldexp(1.0L, 48) / kTwoPiL;
        ASSERT_LE(std::abs(static_cast<long double>(at(t, code)) - want), 1.0L) << theta << " " << code;
      }
    }
  }
}

TEST(CrosstalkCodeTable, TableIsInterpolatedLinearlyAndPeriodically) {
  // Samples at R = 0.5, 1.0, 3.0, 5.5 rad. Between two samples e is the chord; between 5.5 and 0.5 + 2 pi it is the
  // chord across the period's end; any R is read modulo 2 pi (the bipolar range runs over (-2 pi, 2 pi)).
  GyroConfig c = test::paper_gyro();
  c.loop.ramp_bits = 12;
  c.loop.ramp_reset = RampReset::kBipolar;
  c.crosstalk.model = CrosstalkModel::kTable;
  c.table_data.ramp_phase_rad = {0.5, 1.0, 3.0, 5.5};
  c.table_data.error_rad = {1e-4, -2e-4, 3e-4, 0.0};
  const CrosstalkCodeTable t(c);
  const auto& xs = c.table_data.ramp_phase_rad;
  const auto& ys = c.table_data.error_rad;
  auto chord = [&](long double r) {
    long double x = std::fmod(r, kTwoPiL);
    if (x < 0) x += kTwoPiL;
    if (x < 0.5L) x += kTwoPiL;  // before the first sample: on the chord from 5.5 to 0.5 + 2 pi
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      if (x >= xs[i] && x < xs[i + 1]) return ys[i] + (x - xs[i]) * (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]);
    }
    return ys[3] + (x - xs[3]) * (ys[0] - ys[3]) / (xs[0] + kTwoPiL - xs[3]);
  };
  const int n = 12;
  const Range r = codes_of(RampReset::kBipolar, n);
  ASSERT_EQ(static_cast<std::int64_t>(t.units.size()), r.count);
  // A unit is 2.2e-14 rad; the chord's double arithmetic is good to 1e-19 rad: one unit of rounding.
  for (std::int64_t code = r.first; code < r.first + r.count; ++code) {
    const long double phase = kTwoPiL * code / std::ldexp(1.0L, n);
    const long double want = chord(phase) * std::ldexp(1.0L, 48) / kTwoPiL;
    ASSERT_LE(std::abs(static_cast<long double>(at(t, code)) - want), 1.0L) << code;
  }
  // Codes one period apart read the same, to the unit of rounding of R mod 2 pi.
  for (std::int64_t code : {std::int64_t{5}, std::int64_t{1955}, std::int64_t{4000}}) {
    EXPECT_LE(std::abs(at(t, code) - at(t, code - (std::int64_t{1} << n))), 1) << code;
  }
}

TEST(CrosstalkCodeTable, NoCrosstalkIsInactive) {
  const CrosstalkCodeTable t(test::paper_gyro());
  EXPECT_FALSE(t.active);
  EXPECT_TRUE(t.units.empty());
  const CrosstalkCodeTable zero(test::linear_gyro(0.0, RampReset::kBipolar));
  EXPECT_FALSE(zero.active);
}

}  // namespace
}  // namespace foglab
