// The soak (issue 11): 24 h of gyro time on the phase engine, 8.0e9 transit times of the paper's gyro (2200 m,
// 15-bit bipolar ramp, K = 0.25), at a rate outside the band, with the accumulated angle held against the closed
// form at the end. Run by `make soak` (not by ctest: a few minutes).
//
// The angle is read at a reset, where the ramp is back near 0: over n transit times the loop fed back
// -sum s = -R_unwrapped (rad of phase), the angle (-R_unwrapped) tau / K_s. One LSB-angle = LSB tau / K_s
// (5.8e-10 rad): the angle one DAC LSB of ramp stands for. The registers must hold 8e9 steps without overflow
// (the count of steps and resets is exact) and the angle must not drift.
//
// 1. No crosstalk, 58.3 deg/h: the loop's mean error is 0, so it feeds back exactly the drive, round(phi_s 2^48 /
//    2 pi) register units per transit time, less a bounded offset (|s| and one LSB: the DAC's 0/1-LSB dithering);
//    only the integrator's floor drifts, mean d = E[frac(d K_q / 2^32)] / K < 1/K register units per transit time,
//    below 0.15 LSB-angle per hour here. Criterion: below one LSB-angle per hour (measured: -0.056).
// 2. Linear crosstalk k = 1.6e-7 (band +-0.0583 deg/h), 1000 half-widths out: the closed form of PHYSICS.md
//    section 5, m = -2 pi k / ln(1 - 2 pi k / phi) (the continuous limit, exact in k), at the phi the loop sees on
//    average: the rounded drive less k LSB / 2 (the crosstalk acts on the DAC code c = floor(R / LSB), so
//    e = k R - k LSB / 2 on average over the fractions of the LSB the ramp sweeps). Criteria: the reset count within
//    one of the closed form's, |m_sim / m - 1| <= k (the discrete map's own correction is O(k) of the crosstalk's
//    share), and the drift below one LSB-angle per hour. Measured (make soak): relative -3.5e-11, drift
//    0.62 LSB-angle/h, i.e. 3.6e-13 rad per transit time, 2 % of the DAC floor's k LSB / 2: what remains is not yet
//    explained (the visited fractions of an LSB are not exactly uniform; the discrete map's O(k^2) terms).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/core/phase_units.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {
namespace {

// The phase fed back, -R_unwrapped = -sum s (rad), read at the first reset after `hours` of gyro time (R back near 0).
struct Reading {
  std::int64_t steps = 0;
  std::int64_t resets = 0;
  double fed_back_rad = 0.0;
};

Reading run_to(PhaseEngine& engine, double hours) {
  engine.advance(static_cast<std::int64_t>(std::llround(hours * 3600.0 / engine.derived().tau_s)) - engine.steps());
  const std::int64_t before = engine.total_resets();
  while (engine.total_resets() == before) engine.advance(1);
  return {engine.steps(), engine.total_resets(), -engine.unwrapped_ramp_rad()};
}

// The drift against a closed-form mean phase m per transit time, from the deviations at 12 h and at 24 h (the
// start-up transient, (1 - K) / K of the input's phase while s climbs from 0, is a constant and drops out).
struct Soak {
  Reading end;
  double hours = 0.0;
  double deviation_rad = 0.0;          // phase fed back less n m at 24 h
  double drift_lsb_angle_per_h = 0.0;  // (deviation at 24 h - at 12 h) / 12 h, in LSB-angles
};

Soak soak(const GyroConfig& c, double rate_rad_per_s, double m) {
  PhaseEngineOptions options;
  options.include_earth_rate = false;
  PhaseEngine engine(c, std::make_shared<ConstantRate>(rate_rad_per_s), options);
  const DerivedQuantities& d = engine.derived();
  const Reading half = run_to(engine, 12.0);
  const Reading end = run_to(engine, 24.0);
  auto deviation = [&](const Reading& r) { return r.fed_back_rad - static_cast<double>(r.steps) * m; };
  Soak s;
  s.end = end;
  s.hours = static_cast<double>(end.steps) * d.tau_s / 3600.0;
  s.deviation_rad = deviation(end);
  const double hours = static_cast<double>(end.steps - half.steps) * d.tau_s / 3600.0;
  // An LSB-angle is one LSB of ramp phase: the angle LSB tau / K_s.
  s.drift_lsb_angle_per_h = (deviation(end) - deviation(half)) / d.lsb_phase_rad / hours;
  return s;
}

GyroConfig paper_gyro(double k) {
  GyroConfig c;
  c.loop.ramp_reset = RampReset::kBipolar;
  c.crosstalk.model = k > 0.0 ? CrosstalkModel::kLinear : CrosstalkModel::kNone;
  c.crosstalk.k = k;
  return c;
}

constexpr double kRate = 58.3 * kRadPerDeg / 3600.0;  // 58.3 deg/h in rad/s

TEST(PhaseEngineSoak, NoCrosstalkNoDrift) {
  const GyroConfig c = paper_gyro(0.0);
  const DerivedQuantities d = derive(c);
  const double phi = units_to_phase(phase_to_units(kRate * d.sagnac_scale_s));
  const Soak s = soak(c, kRate, phi);
  const double angle = s.end.fed_back_rad * d.tau_s / d.sagnac_scale_s;
  std::printf("soak, no crosstalk, %.4g deg/h: %lld transit times (%.4f h), %lld resets, angle %.12f rad, deviation "
              "%.3g rad of phase, drift %.3g LSB-angle/h\n",
              rad_per_s_to_deg_per_h(kRate), static_cast<long long>(s.end.steps), s.hours,
              static_cast<long long>(s.end.resets), angle, s.deviation_rad, s.drift_lsb_angle_per_h);
  EXPECT_GE(s.hours, 24.0);
  // The floor of the rate register leaves mean d = E[frac(d K)] / K < 1/K register units per transit time: below
  // 4 units here, 0.15 LSB-angle per hour.
  EXPECT_LT(std::abs(s.drift_lsb_angle_per_h), 1.0);
  // One reset per 2 pi of fed-back phase.
  EXPECT_NEAR(static_cast<double>(s.end.resets), s.end.fed_back_rad / kTwoPi, 1.0);
}

TEST(PhaseEngineSoak, LinearCrosstalkAgainstTheClosedForm) {
  const double k = 1.6e-7;
  const GyroConfig c = paper_gyro(k);
  const DerivedQuantities d = derive(c);
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(band.has_value());
  const double rate = 1000.0 * band->upper_rad;
  const double phi = units_to_phase(phase_to_units(rate * d.sagnac_scale_s)) - 0.5 * k * d.lsb_phase_rad;
  const double x = kTwoPi * k / phi;
  const double m = -kTwoPi * k / std::log1p(-x);
  const Soak s = soak(c, rate, m);
  // One reset per closed-form period T = (tau / k) ln(1 / (1 - x)).
  const double resets = static_cast<double>(s.end.steps) * k / -std::log1p(-x);
  std::printf("soak, k = %g at %.4g deg/h: %lld transit times (%.4f h), %lld resets (closed form %.2f), relative "
              "deviation %.3g (k = %.3g), drift %.3g LSB-angle/h\n",
              k, rad_per_s_to_deg_per_h(rate), static_cast<long long>(s.end.steps), s.hours,
              static_cast<long long>(s.end.resets), resets,
              s.deviation_rad / (static_cast<double>(s.end.steps) * m), k, s.drift_lsb_angle_per_h);
  EXPECT_LE(std::abs(s.deviation_rad / (static_cast<double>(s.end.steps) * m)), k);
  EXPECT_NEAR(static_cast<double>(s.end.resets), resets, 1.0);
  EXPECT_LT(std::abs(s.drift_lsb_angle_per_h), 1.0);
}

}  // namespace
}  // namespace foglab
