// The phase engine against the closed forms of PHYSICS.md section 5 (loop/lock_theory.hpp).
//
// Tolerances. The engine is the discrete map; the closed forms are its slow-time limit. Between resets the linear
// loop's slow mode decays as lambda^n with lambda the root near 1 of lambda^2 - (2 - K - K k) lambda + (1 - K) = 0,
// lambda = 1 - k (1 + O(k/K)), and each reset's jump of e excites the fast mode (decay 1/K steps); the fixed point
// R* = -phi_s / k and the reset boundaries, hence the lock edges, are unchanged. So the mean differs from the closed
// form by a relative O(k/K): the integrator's lag of ~1/K steps against the ramp's time constant of 1/k steps.
// Tests compare with the closed form within 2 k / K plus the DAC quantisation of e (e is evaluated at the code floor: a shift of k LSB / 2 of the phase) and
// the cycle-count resolution (one step in the measured window).
#include "foglab/loop/phase_engine.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/lock_detector.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "lock_run.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

using test::linear_gyro;
using test::sine_gyro;

// A phase engine at a constant Sagnac phase phi_s (rad per transit time).
PhaseEngine engine_at_phase(const GyroConfig& c, double phi_s) {
  const double ks = derive(c).sagnac_scale_s;
  return PhaseEngine(c, std::make_shared<ConstantRate>(phi_s / ks));
}

void advance_to_next_reset(PhaseEngine& e, std::int64_t max_steps) {
  const std::int64_t r = e.total_resets();
  for (std::int64_t i = 0; i < max_steps && e.total_resets() == r; ++i) e.advance(1);
  ASSERT_NE(e.total_resets(), r) << "no reset within " << max_steps << " steps";
}

struct CycleMeasurement {
  double measured_phase_rad;  // mean feedback phase per step over whole reset cycles, as the gyro reads it
  double period_steps;        // mean reset period in transit times
};

// Settles, then measures over `cycles` whole reset cycles (reset to reset), so no partial cycle biases the mean.
CycleMeasurement measure_cycles(PhaseEngine& e, int cycles, double expected_period_steps) {
  const auto max_steps = static_cast<std::int64_t>(4.0 * expected_period_steps) + 1000;
  advance_to_next_reset(e, max_steps);
  advance_to_next_reset(e, max_steps);
  const double u0 = e.unwrapped_ramp_rad();
  const std::int64_t n0 = e.steps();
  for (int i = 0; i < cycles; ++i) {
    // Skip most of the cycle in one block, then find the reset step by step.
    e.advance(static_cast<std::int64_t>(0.8 * expected_period_steps));
    advance_to_next_reset(e, max_steps);
  }
  const double steps = static_cast<double>(e.steps() - n0);
  return {-(e.unwrapped_ramp_rad() - u0) / steps, steps / cycles};
}

double relative_tolerance_linear(const GyroConfig& c, double phi_s, double period_steps, int cycles) {
  const double k = c.crosstalk.k;
  const double lsb = derive(c).lsb_phase_rad;
  return 2.0 * k / c.loop.gain + k * lsb / std::abs(phi_s) + 2.0 / (period_steps * cycles);
}

struct LinearCase {
  RampReset reset;
  double phi_over_k;  // phi_s / k
};

class LinearClosedForm : public ::testing::TestWithParam<LinearCase> {};

TEST_P(LinearClosedForm, MeanOutputAndResetPeriodMatchTheory) {
  const double k = 1e-4;
  const auto [reset, phi_over_k] = GetParam();
  const GyroConfig c = linear_gyro(k, reset);
  const double phi = phi_over_k * k;
  const double theory = measured_phase_rad(c, phi);
  ASSERT_NE(theory, 0.0) << "case must lie outside the band";
  const double theory_period = kTwoPi / std::abs(theory);
  PhaseEngine e = engine_at_phase(c, phi);
  const int cycles = 20;
  const CycleMeasurement m = measure_cycles(e, cycles, theory_period);
  const double tol = relative_tolerance_linear(c, phi, theory_period, cycles);
  EXPECT_NEAR(m.measured_phase_rad / theory, 1.0, tol) << "phi_s/k = " << phi_over_k;
  EXPECT_NEAR(m.period_steps / theory_period, 1.0, tol) << "phi_s/k = " << phi_over_k;
  const double ts = reset_period_s(c, phi) / derive(c).tau_s;
  EXPECT_NEAR(ts / theory_period, 1.0, 1e-12);
}

// Edges: bipolar +-2 pi k, centered +-pi k, wrap (-2 pi k, 0]. Points near, at twice and far outside the edge.
INSTANTIATE_TEST_SUITE_P(
    Architectures, LinearClosedForm,
    ::testing::Values(LinearCase{RampReset::kBipolar, 6.6}, LinearCase{RampReset::kBipolar, -7.5},
                      LinearCase{RampReset::kBipolar, 12.6}, LinearCase{RampReset::kBipolar, -30.0},
                      LinearCase{RampReset::kBipolar, 200.0}, LinearCase{RampReset::kCentered, 3.3},
                      LinearCase{RampReset::kCentered, -4.0}, LinearCase{RampReset::kCentered, 6.3},
                      LinearCase{RampReset::kCentered, -20.0}, LinearCase{RampReset::kCentered, 150.0},
                      LinearCase{RampReset::kWrap, 0.3}, LinearCase{RampReset::kWrap, 3.0},
                      LinearCase{RampReset::kWrap, -6.6}, LinearCase{RampReset::kWrap, -12.6},
                      LinearCase{RampReset::kWrap, 100.0}, LinearCase{RampReset::kWrap, -100.0}));

TEST(PhaseEngine, LinearBipolarSeriesAndPaperEq6) {
  // PHYSICS.md: the exact result expands as phi - pi k - pi^2 k^2 / (3 phi); the paper's eq. (6) is off by 11% of
  // the deviation at twice the edge. Check the closed form (and hence what the engine is tested against) on both.
  const GyroConfig c = linear_gyro(1e-4, RampReset::kBipolar);
  const double k = 1e-4;
  for (double x : {0.02, 0.05}) {  // x = 2 pi k / phi
    const double phi = kTwoPi * k / x;
    const double series = phi - kPi * k - kPi * kPi * k * k / (3.0 * phi);
    EXPECT_NEAR(measured_phase_rad(c, phi), series, 2.0 * std::pow(kPi * k, 3) / (phi * phi));
  }
}

TEST(PhaseEngine, DeviationFromSlowTimeLimitIsOrderK) {
  // PHYSICS.md: the discrete map has the same edges and a mean that differs from the continuous result by O(k).
  // Quartering k must shrink the deviation at least twofold (linearly: fourfold), and it stays inside 2 k / K.
  for (double phi_over_k : {9.0, -40.0}) {
    double previous = 0.0;
    for (double k : {4e-3, 1e-3}) {
      const GyroConfig c = linear_gyro(k, RampReset::kBipolar);
      const double phi = phi_over_k * k;
      const double theory = measured_phase_rad(c, phi);
      PhaseEngine e = engine_at_phase(c, phi);
      const CycleMeasurement m = measure_cycles(e, 40, kTwoPi / std::abs(theory));
      const double deviation = std::abs(m.measured_phase_rad / theory - 1.0);
      EXPECT_LT(deviation, 2.0 * k / c.loop.gain) << "k = " << k;
      if (previous > 0.0) {
        EXPECT_LT(deviation, 0.5 * previous) << "phi_s/k = " << phi_over_k;
      }
      previous = deviation;
    }
  }
}

struct SineCase {
  RampReset reset;
  double phi_over_a;
};
class SineClosedForm : public ::testing::TestWithParam<SineCase> {};

TEST_P(SineClosedForm, MeanOutputMatchesTheory) {
  // Sine: measured = sgn(phi) sqrt(phi^2 - A^2), T = 2 pi tau / sqrt(phi^2 - A^2). The discrete map's correction is
  // of the order of the slope of e, A, over K (as k / K for the linear model).
  const double a = 2e-4;
  const auto [reset, phi_over_a] = GetParam();
  const GyroConfig c = sine_gyro(a, 0.3, reset);
  const double phi = phi_over_a * a;
  const double theory = measured_phase_rad(c, phi);
  EXPECT_DOUBLE_EQ(theory, std::copysign(std::sqrt(phi * phi - a * a), phi));
  const double period = kTwoPi / std::abs(theory);
  PhaseEngine e = engine_at_phase(c, phi);
  const int cycles = 10;
  const CycleMeasurement m = measure_cycles(e, cycles, period);
  const double lsb = derive(c).lsb_phase_rad;
  const double tol = 2.0 * a / c.loop.gain + a * lsb / std::abs(theory) + 2.0 / (period * cycles);
  EXPECT_NEAR(m.measured_phase_rad / theory, 1.0, tol) << "phi_s/A = " << phi_over_a;
  EXPECT_NEAR(m.period_steps / period, 1.0, tol);
}

INSTANTIATE_TEST_SUITE_P(Points, SineClosedForm,
                         ::testing::Values(SineCase{RampReset::kBipolar, 1.1}, SineCase{RampReset::kBipolar, -1.5},
                                           SineCase{RampReset::kBipolar, 3.0}, SineCase{RampReset::kWrap, -10.0},
                                           SineCase{RampReset::kCentered, 40.0},
                                           SineCase{RampReset::kWrap, 1.2}));

// Runs at phi_s = factor * (lock edge) and reports the lock detector's verdict over the second half.
bool locked_at(const GyroConfig& c, double phi, std::int64_t steps) {
  return test::locked_in_second_half(engine_at_phase(c, phi), steps);
}

TEST(PhaseEngine, LockEdgesOfEachArchitecture) {
  // 2% inside an edge the ramp converges (time constant 1/k steps); 2% outside it resets every
  // (1/k) ln(1/(1 - 1/1.02)) = 3.9/k steps. 40/k steps settle the first and show ~5 resets of the second per half.
  const double k = 1e-3;
  const auto steps = static_cast<std::int64_t>(40.0 / k);
  struct Edge {
    RampReset reset;
    double lower_over_k, upper_over_k;
  };
  for (const Edge& edge : {Edge{RampReset::kBipolar, -kTwoPi, kTwoPi}, Edge{RampReset::kCentered, -kPi, kPi},
                           Edge{RampReset::kWrap, -kTwoPi, 0.0}}) {
    const GyroConfig c = linear_gyro(k, edge.reset);
    const auto band = lock_interval_phase(c);
    ASSERT_TRUE(band.has_value());
    EXPECT_DOUBLE_EQ(band->lower_rad, edge.lower_over_k * k);
    EXPECT_DOUBLE_EQ(band->upper_rad, edge.upper_over_k * k);
    const double width = (edge.upper_over_k - edge.lower_over_k) * k;
    const double in = 0.02 * width;
    EXPECT_TRUE(locked_at(c, band->lower_rad + in, steps)) << static_cast<int>(edge.reset);
    EXPECT_TRUE(locked_at(c, band->upper_rad - in, steps)) << static_cast<int>(edge.reset);
    EXPECT_FALSE(locked_at(c, band->lower_rad - in, steps)) << static_cast<int>(edge.reset);
    EXPECT_FALSE(locked_at(c, band->upper_rad + in, steps)) << static_cast<int>(edge.reset);
  }
}

TEST(PhaseEngine, LockedRampSitsAtFixedPointAndOutputsZero) {
  // Inside the band the ramp settles at R* = -phi_s / k and the mean output is zero.
  const double k = 1e-3;
  const GyroConfig c = linear_gyro(k, RampReset::kBipolar);
  for (double phi_over_k : {-5.0, -1.0, 2.5, 6.0}) {
    PhaseEngine e = engine_at_phase(c, phi_over_k * k);
    e.advance(static_cast<std::int64_t>(30.0 / k));
    const double lsb = derive(c).lsb_phase_rad;
    EXPECT_NEAR(e.ramp_phase_rad(), -phi_over_k, 3.0 * lsb + 1e-9 * std::abs(phi_over_k));
    const double u0 = e.unwrapped_ramp_rad();
    e.advance(100000);
    EXPECT_LT(std::abs(e.unwrapped_ramp_rad() - u0), 3.0 * lsb);  // no travel: zero mean output
    EXPECT_EQ(e.total_resets(), 0);
  }
}

TEST(PhaseEngine, NoCrosstalkReadsTheRateExactly) {
  // Without crosstalk the loop is a perfect nulling loop: the mean feedback equals -phi_s, down to the DAC's 1 LSB
  // ramp resolution over the whole run.
  const GyroConfig c = test::paper_gyro();
  const DerivedQuantities d = derive(c);
  for (double rate_deg_per_h : {-500.0, -3.0, 0.01, 0.2, 45.0}) {
    PhaseEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(rate_deg_per_h)));
    e.advance(1000);  // past the integrator's start-up lag (the rate register converges within ~1/K steps)
    const double u0 = e.unwrapped_ramp_rad();
    const std::int64_t steps = 2'000'000;
    e.advance(steps);
    const double mean = -(e.unwrapped_ramp_rad() - u0) / (static_cast<double>(steps) * d.sagnac_scale_s);
    EXPECT_NEAR(rad_per_s_to_deg_per_h(mean), rate_deg_per_h, d.lsb_rate_deg_per_h * 2.0 / steps + 1e-9);
  }
}

TEST(PhaseEngine, ResetCountAndFrequency) {
  // Without crosstalk the ramp resets at f = K_s Omega / (2 pi tau): 0.256 Hz per deg/h on the paper's gyro.
  const GyroConfig c = test::paper_gyro();
  const DerivedQuantities d = derive(c);
  EXPECT_NEAR(d.reset_frequency_hz_per_deg_per_h, 0.256, 0.0005);
  const double rate = 200.0;  // deg/h: 51.1 resets per second
  PhaseEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(rate)));
  const auto steps = static_cast<std::int64_t>(2.0 / d.tau_s);
  e.advance(steps);
  const double expected = rate * d.reset_frequency_hz_per_deg_per_h * static_cast<double>(steps) * d.tau_s;
  EXPECT_NEAR(static_cast<double>(e.total_resets()), expected, 1.0);
  EXPECT_NEAR(static_cast<double>(-e.net_resets()), expected, 1.0);  // ramp runs down for positive rates
}

TEST(PhaseEngine, EarthRateProjection) {
  // A level axis pointing north reads Omega_e cos(lat); east reads 0; vertical reads Omega_e sin(lat).
  GyroConfig c = test::paper_gyro();
  c.loop.output_rate_hz = 10.0;
  struct Mount {
    double az, el, expected_rad_per_s;
  };
  const double lat = c.site.latitude_deg * kRadPerDeg;
  for (const Mount m : {Mount{0.0, 0.0, kEarthRate_rad_per_s * std::cos(lat)}, Mount{90.0, 0.0, 0.0},
                        Mount{0.0, 90.0, kEarthRate_rad_per_s * std::sin(lat)},
                        Mount{120.0, 30.0, kEarthRate_rad_per_s * (std::cos(lat) * std::cos(kPi / 6) * -0.5 +
                                                                     std::sin(lat) * 0.5)}}) {
    c.mount.axis_azimuth_deg = m.az;
    c.mount.axis_elevation_deg = m.el;
    PhaseEngine e(c, std::make_shared<ConstantRate>(0.0));
    OutputSample s;
    for (int i = 0; i < 10; ++i) s = e.next_output();
    EXPECT_NEAR(s.input_rad_per_s, m.expected_rad_per_s, 1e-15);
    // One output period of 0.1 s resolves 1 LSB / 9283 steps = 1.2e-3 deg/h.
    EXPECT_NEAR(rad_per_s_to_deg_per_h(s.rate_rad_per_s), rad_per_s_to_deg_per_h(m.expected_rad_per_s), 2.5e-3);
  }
  EXPECT_NEAR(rad_per_s_to_deg_per_h(kEarthRate_rad_per_s * std::cos(lat)), 11.525, 0.001);
}

TEST(PhaseEngine, WhiteNoiseGivesTheConfiguredArw) {
  // ARW N: the mean rate over T has standard deviation N / sqrt(T). With M independent output samples the sample
  // standard deviation has relative standard error 1 / sqrt(2 (M - 1)); accept 4 of those.
  GyroConfig c = test::paper_gyro();
  c.noise.arw_deg_per_sqrt_h = 0.05;  // well above the DAC's output quantisation (~1e-3 deg/h per 0.01 s)
  c.noise.seed = 7;
  c.loop.output_rate_hz = 100.0;
  PhaseEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(1.0)));
  const int m = 3000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < m; ++i) {
    const double r = rad_per_s_to_deg_per_h(e.next_output().rate_rad_per_s);
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / m;
  const double sd = std::sqrt((sum2 - m * mean * mean) / (m - 1));
  const double period_h = e.derived().output_period_s / 3600.0;
  const double expected_sd = c.noise.arw_deg_per_sqrt_h / std::sqrt(period_h);
  EXPECT_NEAR(sd / expected_sd, 1.0, 4.0 / std::sqrt(2.0 * (m - 1)));
  EXPECT_NEAR(mean, 1.0, 4.0 * expected_sd / std::sqrt(m));
}

TEST(PhaseEngine, WhiteNoiseDoesNotUnlockTheLoop) {
  // PHYSICS.md section 6: in lock the ramp's variance stays bounded (R_{n+1} ~ (1 - k) R_n - w_n: sd sigma/sqrt(2k)),
  // so the angle output is bounded: no resets, and the mean over the run tends to zero instead of the input.
  GyroConfig c = linear_gyro(1e-3, RampReset::kBipolar);
  c.noise.arw_deg_per_sqrt_h = 0.002;
  const DerivedQuantities d = derive(c);
  const double sigma = deg_per_sqrt_h_to_rad_per_sqrt_s(0.002) * d.sagnac_scale_s / std::sqrt(d.tau_s);
  const double ramp_sd = sigma / std::sqrt(2.0 * 1e-3);
  ASSERT_LT(6.0 * ramp_sd, kPi);  // the ramp stays far from the reset boundaries
  PhaseEngine e = engine_at_phase(c, 0.0);
  e.advance(5'000'000);
  EXPECT_EQ(e.total_resets(), 0);
  EXPECT_LT(std::abs(e.unwrapped_ramp_rad()), 6.0 * ramp_sd);
}

TEST(PhaseEngine, SameSeedSameTraceAndCopiesContinueIdentically) {
  GyroConfig c = linear_gyro(1e-4, RampReset::kBipolar, 15);
  c.noise.arw_deg_per_sqrt_h = 0.01;
  auto src = std::make_shared<LinearRate>(deg_per_h_to_rad_per_s(-50.0), deg_per_h_to_rad_per_s(40.0));
  PhaseEngine a(c, src);
  PhaseEngine b(c, src);
  for (int i = 0; i < 50; ++i) {
    const OutputSample sa = a.next_output();
    const OutputSample sb = b.next_output();
    ASSERT_EQ(sa.rate_rad_per_s, sb.rate_rad_per_s);
    ASSERT_EQ(sa.ramp_phase_rad, sb.ramp_phase_rad);
  }
  a.advance(12345);  // stop mid-period, mid-block
  PhaseEngine copy = a;
  for (int i = 0; i < 50; ++i) {
    const OutputSample sa = a.next_output();
    const OutputSample sc = copy.next_output();
    ASSERT_EQ(sa.rate_rad_per_s, sc.rate_rad_per_s);
    ASSERT_EQ(sa.resets, sc.resets);
    ASSERT_EQ(sa.ramp_phase_rad, sc.ramp_phase_rad);
  }
  GyroConfig other = c;
  other.noise.seed = 2;
  PhaseEngine d(other, src);
  PhaseEngine e(c, src);
  EXPECT_NE(d.next_output().rate_rad_per_s, e.next_output().rate_rad_per_s);
}

TEST(PhaseEngine, CircuitCrosstalkIsRejected) {
  GyroConfig c = test::paper_gyro();
  c.crosstalk.model = CrosstalkModel::kCircuit;
  EXPECT_THROW(PhaseEngine(c, std::make_shared<ConstantRate>(0.0)), InputError);
}

}  // namespace
}  // namespace foglab

namespace foglab {
namespace {

TEST(PhaseEngine, TableModelFollowsItsNumericTheory) {
  // A table sampled from e = A sin(R) at 256 points: its lock interval is [-max e, -min e] of the samples, and
  // outside it the engine reads the numerically integrated closed form 2 pi tau / T (T = tau integral dR/|phi + e|).
  const double a = 2e-4;
  GyroConfig c = test::sine_gyro(a, 0.0, RampReset::kBipolar);
  c.crosstalk.model = CrosstalkModel::kTable;
  for (int i = 0; i < 256; ++i) {
    const double r = kTwoPi * i / 256.0;
    c.table_data.ramp_phase_rad.push_back(r);
    c.table_data.error_rad.push_back(a * std::sin(r));
  }
  const auto band = lock_interval_phase(c);
  ASSERT_TRUE(band.has_value());
  EXPECT_DOUBLE_EQ(band->upper_rad, a);
  EXPECT_DOUBLE_EQ(band->lower_rad, -a);
  const double lsb = derive(c).lsb_phase_rad;
  for (double phi_over_a : {1.3, -2.0, 5.0}) {
    const double phi = phi_over_a * a;
    const double theory = measured_phase_rad(c, phi);
    // Linear interpolation of 256 samples of a sine departs from it by at most eps = A (2 pi / 256)^2 / 8, which
    // changes integral dR/|phi + e| by a relative eps / (|phi| - A) at most: the table's closed form lies that close
    // to the sine's.
    const double eps = a * std::pow(kTwoPi / 256.0, 2) / 8.0;
    const double sine = std::copysign(std::sqrt(phi * phi - a * a), phi);
    EXPECT_NEAR(theory / sine, 1.0, 2.0 * eps / (std::abs(phi) - a) + 1e-6);
    PhaseEngine e = engine_at_phase(c, phi);
    const CycleMeasurement m = measure_cycles(e, 10, kTwoPi / std::abs(theory));
    EXPECT_NEAR(m.measured_phase_rad / theory, 1.0, 2.0 * a / c.loop.gain + a * lsb / std::abs(theory) + 1e-3);
  }
  EXPECT_TRUE(locked_at(c, 0.9 * a, 400000));
  EXPECT_FALSE(locked_at(c, 1.1 * a, 400000));
}

// An affine source (the engine computes the drive base + floor(i slope_q / 2^32) per step, loop/drive_block.hpp
// AffineLine) and the same input as a sampled source (drive rounded per step) differ by a few register units per
// step. The DAC then dithers on the same codes, give or take one: over an output period of M steps the outputs
// differ by at most 2 LSB / (M K_s).
void expect_affine_matches_sampled(double accel_rad_per_s2) {
  const GyroConfig c = test::paper_gyro();
  const DerivedQuantities d = derive(c);
  PhaseEngine affine(c, std::make_shared<LinearRate>(0.0, accel_rad_per_s2));
  PhaseEngine sampled(c, std::make_shared<FunctionRate>([accel_rad_per_s2](double t) { return accel_rad_per_s2 * t; }));
  const double tol = 2.0 * d.lsb_phase_rad / (static_cast<double>(d.steps_per_output) * d.sagnac_scale_s);
  for (int i = 0; i < 20; ++i) {
    ASSERT_NEAR(affine.next_output().rate_rad_per_s, sampled.next_output().rate_rad_per_s, tol) << i;
  }
  affine.advance(2048 * 20);  // whole blocks of 2048 transit times
  sampled.advance(2048 * 20);
  EXPECT_NEAR(affine.unwrapped_ramp_rad(), sampled.unwrapped_ramp_rad(), 2.0 * d.lsb_phase_rad);
}

TEST(PhaseEngine, AffineAndSampledSourcesAgree) {
  // 1e-4 and 5e-4 rad/s^2: the drive grows by 4e-9 and 2e-8 rad per transit time on the paper's gyro.
  expect_affine_matches_sampled(1e-4);
  expect_affine_matches_sampled(5e-4);
}

// The affine drive's accumulator i slope_q, an int64 with 32 fractional bits, once overflowed over a block of
// n = 2048 steps (undefined behaviour, seen by UBSan) when the drive grew by more than 2^63 / (2^32 n) register units
// per step: 2.3e-8 rad per transit time, 6e-4 rad/s^2 on the paper's gyro; at 2e-3 rad/s^2 the output was off by
// about 2 deg/h. Beyond that bound the block's drive is now filled from 128 bits. 2e-3 and 2e-2 rad/s^2 are 3x and 30x it.
TEST(PhaseEngine, AffineAndSampledSourcesAgreeOnSteepSweeps) {
  expect_affine_matches_sampled(2e-3);
  expect_affine_matches_sampled(2e-2);
}

}  // namespace
}  // namespace foglab
