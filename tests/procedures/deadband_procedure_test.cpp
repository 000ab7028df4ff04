// The dead-band procedures against the closed forms of PHYSICS.md section 5 and the paper's experiment.
//
// Tolerances. The fit's model is the slow-time limit of the engine's discrete loop, which differs from it by a
// relative O(k/K) (tests/loop/phase_engine_test.cpp: within 2 k / K); blocks resolve the exit reset to one block;
// so a fitted edge may sit 2 k / K of the half-width plus one block's sweep (S block) from the closed form.
#include "foglab/procedures/deadband_procedure.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/stimulus/rate_profile.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

// A fast gyro: k = 1e-4 gives tau/k = 0.11 s; tests sweep +-2.5 half-widths in 60 tau/k (6.5 s of gyro time).
GyroConfig fast_gyro(RampReset reset) {
  GyroConfig c = test::linear_gyro(1e-4, reset, 15);
  c.loop.output_rate_hz = 4000.0;
  return c;
}

DeadbandOptions injected_over(const GyroConfig& c, double sweep_time_s) {
  DeadbandOptions o;
  o.method = DeadbandMethod::kInjected;
  o = with_defaults(c, o);
  o.sweep_rate_rad_per_s2 = std::abs(o.to_rad_per_s - o.from_rad_per_s) / sweep_time_s;
  return o;
}

void expect_band(const GyroConfig& c, const DeadbandResult& r, const DeadbandOptions& o) {
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(band.has_value());
  ASSERT_TRUE(r.fit_ok) << r.fit_failure;
  EXPECT_EQ(r.source, BandSource::kFit);
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  const double k_rel = c.crosstalk.model == CrosstalkModel::kLinear ? c.crosstalk.k : c.crosstalk.amplitude_rad;
  const double tol = 2.0 * k_rel / c.loop.gain * half + o.sweep_rate_rad_per_s2 * r.record.block_s;
  EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, tol);
  EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, tol);
}

TEST(InjectedSelfTest, FindsTheClosedFormBandOfEachArchitecture) {
  // Bipolar (-2 pi k, 2 pi k), centered [-pi k, pi k), wrap (-2 pi k, 0]: the wrapping ramp's band is one-sided.
  for (RampReset reset : {RampReset::kBipolar, RampReset::kCentered, RampReset::kWrap}) {
    const GyroConfig c = fast_gyro(reset);
    const DeadbandOptions o = injected_over(c, 60.0 * derive(c).tau_s / c.crosstalk.k);
    const DeadbandResult r = run_deadband(c, o);
    SCOPED_TRACE(static_cast<int>(reset));
    expect_band(c, r, o);
    EXPECT_NEAR(r.k_estimate, c.crosstalk.k, 2.0 * c.crosstalk.k * c.crosstalk.k / c.loop.gain + 1e-3 * c.crosstalk.k);
    // The raw zero-output reading lags the static edges by about the plateau, tau/k dOmega/dt, at most.
    ASSERT_TRUE(r.raw.found);
    const double plateau = derive(c).tau_s / c.crosstalk.k * o.sweep_rate_rad_per_s2;
    EXPECT_NEAR(r.raw.plateau_rad_per_s, plateau, 0.1 * plateau);
    ASSERT_TRUE(r.k_plateau.has_value());
    EXPECT_NEAR(*r.k_plateau, c.crosstalk.k, 0.1 * c.crosstalk.k);
  }
}

TEST(InjectedSelfTest, FindsTheSineBand) {
  // Sine: |phi_s| < A, whatever the phase theta.
  GyroConfig c = test::sine_gyro(5e-4, 0.7, RampReset::kBipolar, 15);
  c.loop.output_rate_hz = 4000.0;
  const DeadbandOptions o = injected_over(c, 60.0 * derive(c).tau_s / 5e-4);
  const DeadbandResult r = run_deadband(c, o);
  expect_band(c, r, o);
}

// With white noise the locked ramp fluctuates by sigma_R = sigma_phi / sqrt(2 k) and leaves lock early, at a random
// time; the fit of the ramp's density (swept_loop_model.hpp) models that. Over M seeds the mean fitted half width
// and centre must match the closed form within t_{M-1, 0.995} = 4.03 standard errors of the seeds' own scatter (plus
// the noise-free model's tolerance), and the fit's reported standard deviation must agree with that scatter within
// the 99 % range of a sample standard deviation from M = 6 values (ratio 0.4 to 2.5).
// model: the fit the procedure must choose (the noise-aware one; the ramp regression for a sine in the bipolar range).
void expect_noisy_band(GyroConfig c, double sigma_r_rad, FitModel model = FitModel::kNoiseAware) {
  const DerivedQuantities d = derive(c);
  const double sigma_phi = sigma_r_rad * std::sqrt(2.0 * c.crosstalk.k);
  c.noise.arw_deg_per_sqrt_h = sigma_phi * std::sqrt(d.tau_s) / d.sagnac_scale_s * kDegPerRad * 60.0;
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(band.has_value());
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  const double center = 0.5 * (band->upper_rad + band->lower_rad);
  DeadbandOptions o = injected_over(c, 60.0 * d.tau_s / c.crosstalk.k);
  o.block_s = 60.0 * d.tau_s / c.crosstalk.k / 1000.0;
  constexpr int kSeeds = 6;
  std::vector<double> halves;
  std::vector<double> centers;
  double reported_sd = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    c.noise.seed = seed;
    const DeadbandResult r = run_deadband(c, o);
    ASSERT_TRUE(r.fit_ok) << seed;
    EXPECT_EQ(r.fit_model, model);
    // D read from the record's noise: a MAD estimate of sigma_b from at least ~200 of the 1000 blocks (those outside
    // the locked core and away from resets) has a relative sd of about 1.17 / sqrt(200) = 8 %: 3 sd.
    EXPECT_NEAR(r.locked_spread_rad, sigma_r_rad, 0.25 * sigma_r_rad);
    halves.push_back(0.5 * (r.upper_rad_per_s - r.lower_rad_per_s));
    centers.push_back(0.5 * (r.upper_rad_per_s + r.lower_rad_per_s));
    reported_sd += r.fit_half_width_sd_rad_per_s / kSeeds;
  }
  auto mean_sd = [](const std::vector<double>& v, double& mean, double& sd) {
    mean = 0.0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v) ss += (x - mean) * (x - mean);
    sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  };
  double h_mean = 0.0;
  double h_sd = 0.0;
  double c_mean = 0.0;
  double c_sd = 0.0;
  mean_sd(halves, h_mean, h_sd);
  mean_sd(centers, c_mean, c_sd);
  const double model_tol = 2.0 * c.crosstalk.k / c.loop.gain * half + o.sweep_rate_rad_per_s2 * o.block_s;
  EXPECT_NEAR(h_mean, half, 4.03 * h_sd / std::sqrt(kSeeds) + model_tol) << "sd " << h_sd / half;
  EXPECT_NEAR(c_mean, center, 4.03 * c_sd / std::sqrt(kSeeds) + model_tol) << "sd " << c_sd / half;
  EXPECT_GT(reported_sd, 0.4 * h_sd);
  EXPECT_LT(reported_sd, 2.5 * h_sd);
  // The scatter itself is a few per cent of the band: the test has teeth.
  EXPECT_LT(h_sd, 0.1 * half);
}

TEST(InjectedSelfTest, FindsTheBipolarBandWithNoise) { expect_noisy_band(fast_gyro(RampReset::kBipolar), 0.15); }
TEST(InjectedSelfTest, FindsTheCenteredBandWithNoise) { expect_noisy_band(fast_gyro(RampReset::kCentered), 0.1); }
TEST(InjectedSelfTest, FindsTheWrapBandWithNoise) { expect_noisy_band(fast_gyro(RampReset::kWrap), 0.1); }
// The sine on a circle (centered): a slip of the ramp is a reset. In the bipolar range, which holds two sine
// periods, noise makes the ramp slip by 2 pi to the next lock point without a reset, and a fit of the expected output
// to one record is biased there (docs/self-test.md); the procedure reads it by the ramp regression instead
// (ramp_regression.hpp), which needs no model of the lock.
TEST(InjectedSelfTest, FindsTheSineBandWithNoise) {
  GyroConfig c = test::sine_gyro(5e-4, 0.7, RampReset::kCentered, 15);
  c.loop.output_rate_hz = 4000.0;
  c.crosstalk.k = 5e-4;  // for expect_noisy_band's scales: the sine's slope at its lock point is at most A
  expect_noisy_band(c, 0.04);
}
TEST(InjectedSelfTest, FindsTheBipolarSineBandWithNoise) {
  GyroConfig c = test::sine_gyro(5e-4, 0.7, RampReset::kBipolar, 15);
  c.loop.output_rate_hz = 4000.0;
  c.crosstalk.k = 5e-4;
  expect_noisy_band(c, 0.04, FitModel::kRampRegression);
}

TEST(InjectedSelfTest, ATrueRateShiftsTheInjectedBandByItself) {
  // lower/upper are input rates (true + injected): a true rotation inside the test leaves them where they were.
  const GyroConfig c = fast_gyro(RampReset::kBipolar);
  DeadbandOptions o;
  o.true_rate_rad_per_s = 0.3 * lock_interval_rate_rad_per_s(c)->upper_rad;
  o = with_defaults(c, o);
  o.sweep_rate_rad_per_s2 = std::abs(o.to_rad_per_s - o.from_rad_per_s) / (60.0 * derive(c).tau_s / c.crosstalk.k);
  const DeadbandResult r = run_deadband(c, o);
  expect_band(c, r, o);
}

TEST(InjectedSelfTest, InjectionIsRotationWhenCrosstalkIsOnTheFeedbackSide) {
  // The staircase of 0/1-LSB steps acts on the interferometer as a Sagnac phase: the same profile applied as a true
  // rate or injected gives the same output, up to the injector's quantisation (less than one LSB per window, as the
  // sigma-delta guarantees) and the loop's response to it.
  const GyroConfig c = fast_gyro(RampReset::kBipolar);
  const DerivedQuantities d = derive(c);
  const double edge = lock_interval_rate_rad_per_s(c)->upper_rad;
  auto profile = std::make_shared<SweepRate>(-2.0 * edge, 2.0 * edge, 4.0 * edge / (40.0 * d.tau_s / 1e-4));
  PhaseEngine rotated(c, profile);
  PhaseEngineOptions inj;
  inj.injected_rate = profile;
  PhaseEngine injected(c, std::make_shared<ConstantRate>(0.0), inj);
  const int per_window = static_cast<int>(profile->duration_s() / rotated.derived().output_period_s / 40.0);
  const double window_steps = static_cast<double>(per_window * rotated.steps_per_output());
  for (int w = 0; w < 40; ++w) {
    double a = 0.0;
    double b = 0.0;
    for (int i = 0; i < per_window; ++i) {
      a += rotated.next_output().rate_rad_per_s;
      b += injected.next_output().rate_rad_per_s;
    }
    EXPECT_NEAR(a / per_window, b / per_window, 3.0 * d.lsb_rate_rad_per_s / window_steps + 1e-3 * edge) << w;
  }
}

TEST(InjectedSelfTest, MisreportsCrosstalkFromTheSummedDrive) {
  // source = "drive": the loop locks the summed drive D = R_fb + R_inj, so the injected rate passes through the lock
  // (the feedback ramp just cancels the injector's) and the self-test misses the band, while the same gyro on a
  // turntable shows it.
  // k = 2e-5: a band of +-7.3 deg/h, inside the +-11.5 deg/h the earth gives a turntable at this latitude.
  GyroConfig c = test::linear_gyro(2e-5, RampReset::kBipolar, 15);
  c.loop.output_rate_hz = 4000.0;
  c.crosstalk.source = CrosstalkSource::kDrive;
  const double h = lock_interval_rate_rad_per_s(c)->upper_rad;
  const DeadbandResult injected = run_deadband(c, injected_over(c, 60.0 * derive(c).tau_s / c.crosstalk.k));
  const bool missed = !injected.raw.found || std::abs(injected.upper_rad_per_s - h) > 0.25 * h ||
                      std::abs(injected.lower_rad_per_s + h) > 0.25 * h;
  EXPECT_TRUE(missed) << injected.lower_rad_per_s / h << " " << injected.upper_rad_per_s / h;
  DeadbandOptions table;
  table.method = DeadbandMethod::kTurntable;
  table.table_rate_deg_per_s = 10.0;  // through east from 0 to 180 deg: +11.5 to -11.5 deg/h in 18 s
  table.span_deg = 180.0;
  const DeadbandResult turned = run_deadband(c, table);
  ASSERT_TRUE(turned.fit_ok);
  EXPECT_NEAR(turned.upper_rad_per_s, h, 0.01 * h);
  EXPECT_NEAR(turned.lower_rad_per_s, -h, 0.01 * h);
}

TEST(InjectedSelfTest, AGyroWithoutCrosstalkHasNoBand) {
  // No crosstalk: the output follows the injected input everywhere. Near zero rate the ramp resets rarely
  // (0.256 Hz per deg/h), which must not be read as a lock: no band is reported.
  GyroConfig c = test::paper_gyro();
  c.loop.output_rate_hz = 4000.0;
  DeadbandOptions o;
  o.from_rad_per_s = deg_per_h_to_rad_per_s(-40.0);
  o.to_rad_per_s = deg_per_h_to_rad_per_s(40.0);
  o.sweep_rate_rad_per_s2 = deg_per_h_to_rad_per_s(80.0 / 5.0);
  const DeadbandResult r = run_deadband(c, o);
  EXPECT_FALSE(r.raw.found);
  EXPECT_FALSE(r.fit_ok);
  EXPECT_EQ(r.source, BandSource::kNone);
}

TEST(InjectedSelfTest, OnTheSampleEngine) {
  // The same self-test sample by sample: the injector's DAC drives the adder before the Y-waveguide. Beyond the
  // phase engine's tolerance the noiseless ADC adds its own dead zone, LSB_ADC / (2 U0) of phase (PHYSICS.md
  // section 6): 3.5 deg/h of input here.
  GyroConfig c = fast_gyro(RampReset::kBipolar);
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 1;
  DeadbandOptions o = injected_over(c, 60.0 * derive(c).tau_s / c.crosstalk.k);
  o.engine = EngineKind::kSample;
  const DeadbandResult r = run_deadband(c, o);
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(r.fit_ok) << r.fit_failure;
  const double adc_zone = c.sample.adc_full_scale_v / std::ldexp(1.0, c.sample.adc_bits) /
                          (2.0 * c.sample.bias_level_v) / derive(c).sagnac_scale_s;
  const double half = band->upper_rad;
  const double tol = 2.0 * c.crosstalk.k / c.loop.gain * half + o.sweep_rate_rad_per_s2 * r.record.block_s + adc_zone;
  EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, tol);
  EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, tol);
}

TEST(InjectedSelfTest, AnInjectorThatDoesNotTrackVpiMisreadsByTheDacError) {
  // A 3 % DAC full-scale error that the gyro's gain loop trims away: an injector built like the gyro's DAC but not
  // tracking that trim steps 3 % too large, so the band it reports shrinks to h / 1.03; tracking, it reads h.
  GyroConfig c = fast_gyro(RampReset::kBipolar);
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 1;
  c.sample.dac_gain_error = 0.03;
  DeadbandOptions o = injected_over(c, 60.0 * derive(c).tau_s / c.crosstalk.k);
  o.engine = EngineKind::kSample;
  const double h = lock_interval_rate_rad_per_s(c)->upper_rad;
  c.injector.track_vpi = true;
  const DeadbandResult tracked = run_deadband(c, o);
  c.injector.track_vpi = false;
  const DeadbandResult untracked = run_deadband(c, o);
  ASSERT_TRUE(tracked.fit_ok) << tracked.fit_failure;
  const double hw_tracked = 0.5 * (tracked.upper_rad_per_s - tracked.lower_rad_per_s);
  const double hw_untracked = 0.5 * (untracked.upper_rad_per_s - untracked.lower_rad_per_s);
  EXPECT_NEAR(hw_tracked / h, 1.0, 0.1);
  // Untracked, the swept model (which takes the injected rate as nominal) leaves residuals of ~20 % of h: the fit is
  // reported failed, and the model-free reading, lagging as the tracked one does, shows the shrink.
  EXPECT_FALSE(untracked.fit_ok);
  EXPECT_EQ(untracked.source, BandSource::kZeroOutput);
  const double raw_tracked = 0.5 * (tracked.raw.upper_rad_per_s - tracked.raw.lower_rad_per_s);
  EXPECT_NEAR(hw_untracked / raw_tracked, 1.0 / 1.03, 0.01) << hw_untracked / raw_tracked;
}

TEST(TurntableTest, ThePapersExperiment) {
  // PHYSICS.md: 0.001 deg/s through east at 39.98 deg; static edges 577 s apart; the output reads zero for about
  // 580 s and eq. 10 gives +-0.06 deg/h; the fit recovers the static edges +-0.0581 deg/h.
  const GyroConfig c = load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
  DeadbandOptions o;
  o.method = DeadbandMethod::kTurntable;
  o.table_rate_deg_per_s = 0.001;  // the paper's (the default is the gyro's: a lag of 2 % of h)
  const DeadbandResult r = run_deadband(c, o);
  const DerivedQuantities d = derive(c);
  const double h = lock_interval_rate_rad_per_s(c)->upper_rad;
  const double sweep = kEarthRate_rad_per_s * std::cos(c.site.latitude_deg * kRadPerDeg) * 0.001 * kRadPerDeg;
  EXPECT_NEAR(2.0 * h / sweep, 577.0, 1.0);
  // The swept closed form of the zero-output time: the exit lags the static edge by T = tau/k (the plateau over the
  // sweep rate); the entry waits, after the last reset at the edge, for the output to decay from h to the reading's
  // limit |p| + max(4 sigma, |p|/10): t_in = T ln((h + |p|) / (2 |p| + |p|/10)).
  const double t_lock = d.tau_s / c.crosstalk.k;
  const double p = t_lock * sweep;
  const double t_in = t_lock * std::log((h + p) / (2.1 * p));
  const double expected = 2.0 * h / sweep + t_lock - t_in;
  ASSERT_TRUE(r.raw.found);
  EXPECT_NEAR(r.raw.end_s - r.raw.start_s, expected, 0.03 * expected);
  EXPECT_NEAR(rad_per_s_to_deg_per_h(r.eq10_half_width_rad_per_s), 0.06, 0.003);
  ASSERT_TRUE(r.fit_ok) << r.fit_failure;
  EXPECT_NEAR(r.upper_rad_per_s, h, 0.01 * h);
  EXPECT_NEAR(r.lower_rad_per_s, -h, 0.01 * h);
  EXPECT_NEAR(r.k_estimate, 1.6e-7, 0.016e-7);
}

TEST(InjectedSelfTest, ThePapersGyroSelfTestFindsTheTurntableBand) {
  const GyroConfig c = load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
  const DeadbandResult r = run_deadband(c, DeadbandOptions{});
  const double h = lock_interval_rate_rad_per_s(c)->upper_rad;
  EXPECT_NEAR(rad_per_s_to_deg_per_h(h), 0.0581, 0.0001);
  ASSERT_TRUE(r.fit_ok) << r.fit_failure;
  EXPECT_NEAR(r.upper_rad_per_s, h, 0.01 * h);
  EXPECT_NEAR(r.lower_rad_per_s, -h, 0.01 * h);
  // The default sweep (the gyro's, not the paper's 2400 s): the lag S tau/k is 2 % of h over c +- 2.5 h, so the
  // sweep lasts 5 h / S = 250 tau/k of gyro time.
  const double t_lock = derive(c).tau_s / c.crosstalk.k;
  EXPECT_NEAR(r.lag_rad_per_s, 0.02 * h, 1e-4 * h);
  EXPECT_NEAR(r.gyro_time_s, 250.0 * t_lock, 1.0);
  EXPECT_TRUE(r.resolved);
  EXPECT_LE(std::abs(r.half_width_rad_per_s() - h), 3.0 * r.half_width_sd_rad_per_s);
}

TEST(RateProfiles, SweepStepsAndCsv) {
  SweepRate s(-1.0, 3.0, 2.0);
  EXPECT_DOUBLE_EQ(s.duration_s(), 2.0);
  EXPECT_DOUBLE_EQ(s.at(0.5), 0.0);
  EXPECT_DOUBLE_EQ(s.at(5.0), 3.0);
  StepsRate st({{1.0, 5.0}, {2.0, -1.0}});
  EXPECT_DOUBLE_EQ(st.at(0.5), 5.0);
  EXPECT_DOUBLE_EQ(st.at(2.5), -1.0);
  EXPECT_DOUBLE_EQ(st.at(10.0), -1.0);
  EXPECT_THROW(StepsRate({}), InputError);
  EXPECT_THROW(SweepRate(0.0, 1.0, 0.0), InputError);
}

}  // namespace
}  // namespace foglab
