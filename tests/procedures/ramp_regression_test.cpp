// The ramp regression (procedures/ramp_regression.hpp) on records of the phase engine: the identity it rests on
// (block output = rate bias + the block's mean crosstalk on the ramp the output implies + white noise) holds for the
// discrete loop, so on a noiseless record only the path within a block is approximated, and its neglected term is
// second order in the ramp's speed variation: relative to the model, at most (A T_b / tau)^2 / 12 where the ramp
// cycles (the first-order term, the speed correction, is A T_b / (12 tau) dR of it).
#include "foglab/procedures/ramp_regression.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

// A fast sine gyro (15-bit, the paper's coil, 4000 Hz output) swept over +-2.5 A in 60 lock time constants tau / A,
// blocks of `block_to_lock` tau / A; sigma_R sets the ARW (sigma_phi = sigma_R sqrt(2 A) per transit time).
struct SineRecord {
  GyroConfig config;
  SweepRecord record;
};

SineRecord sine_record(double amplitude, double phase, RampReset reset, double block_to_lock, double sigma_r = 0.0,
                       std::int64_t seed = 1) {
  GyroConfig c = test::sine_gyro(amplitude, phase, reset, 15);
  c.loop.output_rate_hz = 4000.0;
  const DerivedQuantities d = derive(c);
  c.noise.arw_deg_per_sqrt_h =
      sigma_r * std::sqrt(2.0 * amplitude) * std::sqrt(d.tau_s) / d.sagnac_scale_s * kDegPerRad * 60.0;
  c.noise.seed = seed;
  const double t_lock = d.tau_s / amplitude;
  DeadbandOptions o;
  o.method = DeadbandMethod::kInjected;
  o.from_rad_per_s = -2.5 * amplitude / d.sagnac_scale_s;
  o.to_rad_per_s = 2.5 * amplitude / d.sagnac_scale_s;
  o.sweep_rate_rad_per_s2 = (o.to_rad_per_s - o.from_rad_per_s) / (60.0 * t_lock);
  o.block_s = block_to_lock * t_lock;
  return {c, run_deadband(c, o).record};
}

TEST(RampRegression, ReadsTheSineOfANoiselessRecordInEachArchitecture) {
  struct Point {
    double amplitude;
    double phase;
    RampReset reset;
  };
  for (const Point p : {Point{5e-4, 0.7, RampReset::kBipolar}, Point{2e-4, -1.2, RampReset::kBipolar},
                        Point{5e-4, 2.0, RampReset::kCentered}, Point{3e-4, 0.3, RampReset::kWrap}}) {
    SCOPED_TRACE(p.amplitude);
    SCOPED_TRACE(p.phase);
    constexpr double kBlockToLock = 0.25;
    const SineRecord s = sine_record(p.amplitude, p.phase, p.reset, kBlockToLock);
    const DerivedQuantities d = derive(s.config);
    const RampRegression r = fit_ramp_regression(s.record, d.sagnac_scale_s, d.tau_s);
    ASSERT_TRUE(r.ok);
    const double tol = kBlockToLock * kBlockToLock / 12.0;  // 0.5 % of A
    EXPECT_NEAR(r.amplitude_rad, p.amplitude, tol * p.amplitude);
    // No bias in the simulation: b within the same fraction of the half width A / K_s.
    EXPECT_NEAR(r.bias_rad_per_s, 0.0, tol * p.amplitude / d.sagnac_scale_s);
    // theta' is theta plus the record's unknown start: here the engine's R_0 = 0 (and the code's floor, half an LSB).
    EXPECT_NEAR(std::remainder(r.phase_rad - p.phase, kTwoPi), 0.0, 1e-2);
  }
}

TEST(RampRegression, ARateBiasIsTheIntercept) {
  // The record's input reads delta low (an input-rate error): the output's excess over it is a bias b = delta, so
  // the band the lock rule gives, [-b - A / K_s, -b + A / K_s], moves by -delta; A does not move.
  SineRecord s = sine_record(5e-4, 0.7, RampReset::kBipolar, 0.25);
  const DerivedQuantities d = derive(s.config);
  const RampRegression before = fit_ramp_regression(s.record, d.sagnac_scale_s, d.tau_s);
  const double delta = 0.3 * 5e-4 / d.sagnac_scale_s;
  for (double& x : s.record.input_rad_per_s) x -= delta;
  const RampRegression after = fit_ramp_regression(s.record, d.sagnac_scale_s, d.tau_s);
  ASSERT_TRUE(before.ok && after.ok);
  EXPECT_NEAR(after.bias_rad_per_s - before.bias_rad_per_s, delta, 1e-9 * delta);
  EXPECT_NEAR(after.amplitude_rad, before.amplitude_rad, 1e-9 * before.amplitude_rad);
}

TEST(RampRegression, RefusesBlocksLongerThanTheLockTimeConstant) {
  // Blocks of 2 tau / A: the ramp's path within a block is not known (ok = false, the procedure falls back).
  const SineRecord s = sine_record(5e-4, 0.7, RampReset::kBipolar, 2.0);
  const DerivedQuantities d = derive(s.config);
  EXPECT_FALSE(fit_ramp_regression(s.record, d.sagnac_scale_s, d.tau_s).ok);
}

TEST(RampRegression, ReadsTheNoiseAndTheAmplitudeOfANoisyRecord) {
  // sigma_R = 0.05 rad in the bipolar range: the residuals give D = sigma_phi^2 / (2 tau), sigma_R = sqrt(D tau / A),
  // from about 240 blocks: a sample sd's relative sd 1 / sqrt(2 * 240) = 4.6 %, 3 of it; A within 4 of its sds.
  constexpr double kSigmaR = 0.05;
  const SineRecord s = sine_record(5e-4, 0.7, RampReset::kBipolar, 0.25, kSigmaR, 3);
  const DerivedQuantities d = derive(s.config);
  const RampRegression r = fit_ramp_regression(s.record, d.sagnac_scale_s, d.tau_s);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(std::sqrt(r.diffusion_rad2_per_s * d.tau_s / r.amplitude_rad), kSigmaR, 0.14 * kSigmaR);
  EXPECT_GT(r.amplitude_sd_rad, 0.0);
  EXPECT_NEAR(r.amplitude_rad, 5e-4, 4.0 * r.amplitude_sd_rad);
  // The sd is a few per cent of A at most: the check has teeth.
  EXPECT_LT(r.amplitude_sd_rad, 0.05 * 5e-4);
}

}  // namespace
}  // namespace foglab
