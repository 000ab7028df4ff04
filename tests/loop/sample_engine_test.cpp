// The sample engine against the physics of PHYSICS.md sections 4-7 and against the phase-domain closed forms.
//
// Tolerances come from the theory of each check:
//  - open-loop e(R): without noise each level is deterministic; the ADC quantises a slot mean to LSB_ADC / (2 U0) of
//    demodulated phase (18-bit ADC here: 3.8e-6 rad), which bounds the per-level deviation from the closed form;
//  - closed loop: as tests/loop/phase_engine_test.cpp, the discrete map departs from the slow-time limit by O(k / K),
//    plus the pair demodulator's half-slot lag (another k / K at most);
//  - noise: the sample standard deviation of M independent means has relative standard error 1 / sqrt(2 (M - 1)).
#include "foglab/loop/sample_engine.hpp"

#include <cmath>
#include <memory>
#include <numeric>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/characterize.hpp"
#include "foglab/loop/lock_detector.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "lock_run.hpp"

namespace foglab {
namespace {

// The paper's gyro at 8 samples per tau, an 18-bit ADC and an 18-bit ramp: quantisation far below the effects tested.
GyroConfig sample_gyro(RampReset reset = RampReset::kBipolar) {
  GyroConfig c;
  c.name = "sample-test";
  c.loop.ramp_bits = 18;
  c.loop.ramp_reset = reset;
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 1;
  c.sample.adc_bits = 18;
  c.sample.gain_loop = false;
  return c;
}

// beta that gives the linear e = k R under square modulation: k = -beta Vpi^2 / (2 pi U0).
double beta_for_k(const GyroConfig& c, double k) {
  return -k * kTwoPi * c.sample.bias_level_v / (c.sample.v_pi_v * c.sample.v_pi_v);
}

GyroConfig beta_gyro(double k, RampReset reset = RampReset::kBipolar) {
  GyroConfig c = sample_gyro(reset);
  c.crosstalk.model = CrosstalkModel::kCircuit;
  c.crosstalk.beta_per_v = beta_for_k(c, k);
  return c;
}

double quantum_rad(const GyroConfig& c) {
  return c.sample.adc_full_scale_v / std::ldexp(1.0, c.sample.adc_bits) / (2.0 * c.sample.bias_level_v);
}

SampleEngine engine_at_phase(const GyroConfig& c, double phi_s) {
  return SampleEngine(c, std::make_shared<ConstantRate>(phi_s / derive(c).sagnac_scale_s));
}

// Least-squares slope of e against R.
double slope(const Characterization& ch) {
  const auto n = static_cast<double>(ch.error_rad.size());
  const double mx = std::accumulate(ch.ramp_phase_rad.begin(), ch.ramp_phase_rad.end(), 0.0) / n;
  const double my = std::accumulate(ch.error_rad.begin(), ch.error_rad.end(), 0.0) / n;
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t i = 0; i < ch.error_rad.size(); ++i) {
    sxy += (ch.ramp_phase_rad[i] - mx) * (ch.error_rad[i] - my);
    sxx += (ch.ramp_phase_rad[i] - mx) * (ch.ramp_phase_rad[i] - mx);
  }
  return sxy / sxx;
}

double peak_to_peak(const std::vector<double>& e) {
  const auto [mn, mx] = std::minmax_element(e.begin(), e.end());
  return *mx - *mn;
}

TEST(SampleEngineCrosstalk, QuadraticCouplingGivesTheLinearModel) {
  // beta V^2 with V = (Vpi / pi)(R + phi_m): the demodulated part is 2 beta (Vpi/pi)^2 R Delta phi_m r / (2 U0) = k R.
  for (RampReset reset : {RampReset::kBipolar, RampReset::kWrap, RampReset::kCentered}) {
    const double k = 1e-3;
    const GyroConfig c = beta_gyro(k, reset);
    const Characterization ch = characterize(c, EngineKind::kSample, {.points = 32, .taus_per_point = 4});
    EXPECT_NEAR(slope(ch) / k, 1.0, 0.05) << static_cast<int>(reset);
    for (std::size_t i = 0; i < ch.error_rad.size(); ++i) {
      EXPECT_NEAR(ch.error_rad[i], k * ch.ramp_phase_rad[i], 2.0 * quantum_rad(c) + 1e-3 * k * kTwoPi);
    }
  }
}

TEST(SampleEngineCrosstalk, LinearCouplingRectangularWithTotalWrapConstantWithRampWrap) {
  // gamma V: with only the ramp wrapping, the modulation step Vpi / 2 gives the constant bias -gamma Vpi / (4 U0);
  // ramp and modulation wrapping together add gamma V_2pi / (2 U0) over the pi/2 zone around the wrap point.
  GyroConfig c = sample_gyro(RampReset::kWrap);
  c.crosstalk.model = CrosstalkModel::kCircuit;
  c.crosstalk.gamma = 2e-4;
  const double u0 = c.sample.bias_level_v;
  const double bias = -c.crosstalk.gamma * c.sample.v_pi_v / (4.0 * u0);
  const double height = c.crosstalk.gamma * 2.0 * c.sample.v_pi_v / (2.0 * u0);
  const double tol = 2.0 * quantum_rad(c);
  c.sample.dac_wrap = DacWrap::kRamp;
  const Characterization ramp = characterize(c, EngineKind::kSample, {.points = 64, .taus_per_point = 4});
  for (double e : ramp.error_rad) EXPECT_NEAR(e, bias, tol);
  c.sample.dac_wrap = DacWrap::kTotal;
  const Characterization total = characterize(c, EngineKind::kSample, {.points = 64, .taus_per_point = 4});
  int in_zone = 0;
  for (std::size_t i = 0; i < total.error_rad.size(); ++i) {
    const double r = total.ramp_phase_rad[i];
    const bool zone = r < kPi / 4.0 || r >= kTwoPi - kPi / 4.0;
    in_zone += zone;
    EXPECT_NEAR(total.error_rad[i], bias + (zone ? height : 0.0), tol) << "R = " << r;
  }
  EXPECT_EQ(in_zone, 16);  // pi/2 of 2 pi
}

TEST(SampleEngineCrosstalk, RandomWalkModulationDecorrelatesAndFourStateDoesNot) {
  const double k = 1e-3;
  GyroConfig c = beta_gyro(k, RampReset::kBipolar);
  c.sample.dac_wrap = DacWrap::kRamp;
  const Characterization sq = characterize(c, EngineKind::kSample, {.points = 16, .taus_per_point = 4});
  const double square = peak_to_peak(sq.error_rad);
  EXPECT_NEAR(square / (k * peak_to_peak(sq.ramp_phase_rad)), 1.0, 0.05);
  // Four-state: sum_j r_j phi_m,j = pi over the four states, the same magnitude of slope with the opposite sign.
  c.sample.modulation = Modulation::kFourState;
  const Characterization four = characterize(c, EngineKind::kSample, {.points = 16, .taus_per_point = 8});
  EXPECT_NEAR(peak_to_peak(four.error_rad) / square, 1.0, 0.05);
  EXPECT_NEAR(slope(four) / -k, 1.0, 0.05);
  // Random walk: E[r_n (phi_m,n - phi_m,o)] = 0, so the R-linear part averages out; the per-slot residual is of the
  // order of 3 pi k |R| and averages as 1 / sqrt(taus): 2e5 slots leave about 1% of the square p-p.
  c.sample.modulation = Modulation::kRandomWalk;
  const Characterization walk = characterize(c, EngineKind::kSample, {.points = 16, .taus_per_point = 200000});
  EXPECT_LT(peak_to_peak(walk.error_rad), 0.02 * square);
}

TEST(SampleEngineCrosstalk, PhaseDomainModelsRunAsAnEquivalentError) {
  // model = "linear" in the sample engine: e(R) is the configured k R, the same in both engines' characterisation.
  GyroConfig c = sample_gyro(RampReset::kBipolar);
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.k = 1e-3;
  const Characterization s = characterize(c, EngineKind::kSample, {.points = 16, .taus_per_point = 4});
  const Characterization p = characterize(c, EngineKind::kPhase, {.points = 16, .taus_per_point = 4});
  for (std::size_t i = 0; i < s.error_rad.size(); ++i) {
    EXPECT_NEAR(s.error_rad[i], p.error_rad[i], 2.0 * quantum_rad(c));
  }
  const auto theory = lock_interval_phase(c);
  EXPECT_NEAR(p.predicted_phase.upper_rad, theory->upper_rad, 2.0 * kTwoPi / 16 * c.crosstalk.k);
}

// Steady-state mean feedback phase over whole reset cycles.
double measured_phase(SampleEngine& e, int cycles, double period_taus) {
  auto to_reset = [&] {
    const std::int64_t r = e.total_resets();
    for (int i = 0; i < 100000 && e.total_resets() == r; ++i) e.advance(1);
  };
  to_reset();
  to_reset();
  const double u0 = e.unwrapped_ramp_rad();
  const std::int64_t n0 = e.steps();
  for (int i = 0; i < cycles; ++i) {
    e.advance(static_cast<std::int64_t>(0.8 * period_taus));
    to_reset();
  }
  return -(e.unwrapped_ramp_rad() - u0) / static_cast<double>(e.steps() - n0);
}

bool locked_at(const GyroConfig& c, double phi, std::int64_t steps) {
  return test::locked_in_second_half(engine_at_phase(c, phi), steps);
}

TEST(SampleEngineClosedLoop, QuadraticCouplingMatchesTheLinearClosedForms) {
  // The circuit beta V^2 board against the phase-domain linear model with k = -beta Vpi^2 / (2 pi U0): the mean
  // output outside the band within 3% of the band width, and the lock edges +-2 pi k (bipolar) within 3% of it.
  const double k = 1e-3;
  const GyroConfig c = beta_gyro(k, RampReset::kBipolar);
  GyroConfig linear = sample_gyro(RampReset::kBipolar);
  linear.crosstalk.model = CrosstalkModel::kLinear;
  linear.crosstalk.k = k;
  const double band = 2.0 * kTwoPi * k;
  for (double phi_over_k : {9.0, -12.6, 30.0}) {
    const double phi = phi_over_k * k;
    const double theory = measured_phase_rad(linear, phi);
    SampleEngine e = engine_at_phase(c, phi);
    const double m = measured_phase(e, 10, kTwoPi / std::abs(theory));
    EXPECT_NEAR(m, theory, 0.03 * band) << "phi_s/k = " << phi_over_k;
  }
  const auto steps = static_cast<std::int64_t>(40.0 / k);
  EXPECT_TRUE(locked_at(c, 0.97 * kTwoPi * k, steps));
  EXPECT_TRUE(locked_at(c, -0.97 * kTwoPi * k, steps));
  EXPECT_FALSE(locked_at(c, 1.03 * kTwoPi * k, steps));
  EXPECT_FALSE(locked_at(c, -1.03 * kTwoPi * k, steps));
}

TEST(SampleEngineClosedLoop, LocksWhereItsOwnCharacterisedErrorSays) {
  // A board whose e(R) is not linear (beta V^2 with ramp and modulation wrapping together, plus gamma V): the lock
  // rule applied to the characterised e(R) predicts the band; the closed loop locks 3% inside it, not 3% outside.
  GyroConfig c = beta_gyro(1e-3, RampReset::kCentered);
  c.crosstalk.gamma = 1e-4;
  c.sample.dac_wrap = DacWrap::kTotal;
  const Characterization ch = characterize(c, EngineKind::kSample, {.points = 512, .taus_per_point = 2});
  const PhaseInterval band = ch.predicted_phase;
  const double width = band.upper_rad - band.lower_rad;
  ASSERT_GT(width, 0.0);
  const auto steps = static_cast<std::int64_t>(40.0 / 1e-3);
  EXPECT_TRUE(locked_at(c, band.lower_rad + 0.03 * width, steps));
  EXPECT_TRUE(locked_at(c, band.upper_rad - 0.03 * width, steps));
  EXPECT_FALSE(locked_at(c, band.lower_rad - 0.03 * width, steps));
  EXPECT_FALSE(locked_at(c, band.upper_rad + 0.03 * width, steps));
}

double mean_rate_deg_per_h(SampleEngine& e, std::int64_t steps) {
  const double u0 = e.unwrapped_ramp_rad();
  e.advance(steps);
  return rad_per_s_to_deg_per_h(-(e.unwrapped_ramp_rad() - u0) /
                                (static_cast<double>(steps) * e.derived().sagnac_scale_s));
}

TEST(SampleEngineGainLoop, RemovesATwoPercentDacFullScaleError) {
  // Without the gain loop the feedback phase is (1 + eps) s, so the output reads the rate / (1 + eps): -2%.
  // With it, reset slots trim eps out: below 100 ppm at 200 deg/h (51 resets per second).
  GyroConfig c = sample_gyro(RampReset::kBipolar);
  c.loop.ramp_bits = 15;
  c.sample.adc_bits = 24;  // the ADC dead zone (6e-8 rad) stays below 100 ppm of phi_s (3.5e-3 rad)
  c.sample.dac_gain_error = 0.02;
  c.sample.gain_loop_gain_per_reset = 0.2;
  const double rate = 200.0;
  const auto settle = static_cast<std::int64_t>(2.0 / derive(c).tau_s);
  const auto measure = static_cast<std::int64_t>(2.0 / derive(c).tau_s);
  for (bool on : {false, true}) {
    c.sample.gain_loop = on;
    SampleEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(rate)));
    e.advance(settle);
    const double sf_error = mean_rate_deg_per_h(e, measure) / rate - 1.0;
    if (on) {
      EXPECT_LT(std::abs(sf_error), 100e-6);
      EXPECT_NEAR(e.dac_gain_trim(), 1.0 / 1.02 - 1.0, 1e-4);
    } else {
      EXPECT_NEAR(sf_error, 1.0 / 1.02 - 1.0, 1e-4);
    }
  }
}

TEST(SampleEngineGainLoop, FourStateGainSignalIsOrthogonalToTheRateSignal) {
  // Open loop: a gain error leaves the rate signal at 0 and gives G = -pi eps; a Sagnac phase leaves G at 0.
  GyroConfig c = sample_gyro(RampReset::kBipolar);
  c.sample.modulation = Modulation::kFourState;
  c.sample.skip_samples = 1;
  const double q = quantum_rad(c);
  for (double eps : {0.01, -0.02}) {
    c.sample.dac_gain_error = eps;
    SampleEngine e(c, std::make_shared<ConstantRate>(0.0), {.include_earth_rate = false, .injected_rate = nullptr});
    const OpenLoopResult r = e.open_loop(0.3, 4, 8);
    // G = ((S1+S3)-(S2+S4))/(4 U0) = (cos(3 pi/2 (1+eps)) ... ) exactly -(sin(pi eps/2) + sin(3 pi eps/2)) / 2.
    EXPECT_NEAR(r.gain_signal_rad, -(std::sin(kPi * eps / 2) + std::sin(3 * kPi * eps / 2)) / 2.0, q);
    EXPECT_NEAR(r.error_rad, 0.0, q);
  }
  c.sample.dac_gain_error = 0.0;
  for (double phi : {1e-3, -0.05}) {
    SampleEngine e(c, std::make_shared<ConstantRate>(phi / derive(c).sagnac_scale_s), {.include_earth_rate = false, .injected_rate = nullptr});
    const OpenLoopResult r = e.open_loop(0.3, 4, 8);
    EXPECT_NEAR(r.error_rad, std::sin(phi), q);
    EXPECT_NEAR(r.gain_signal_rad, 0.0, q);
  }
}

TEST(SampleEngineGainLoop, FourStateTracksContinuouslyAtZeroRate) {
  // At zero rate there are no resets, but four-state modulation still trims the 2 pi error (time constant T_g).
  GyroConfig c = sample_gyro(RampReset::kBipolar);
  c.sample.modulation = Modulation::kFourState;
  c.sample.dac_gain_error = 0.02;
  c.sample.gain_loop = true;
  c.sample.gain_loop_time_constant_s = 0.01;
  SampleEngine e(c, std::make_shared<ConstantRate>(0.0));
  e.advance(static_cast<std::int64_t>(0.15 / derive(c).tau_s));  // 15 time constants
  EXPECT_NEAR(e.dac_gain_trim(), 1.0 / 1.02 - 1.0, 1e-5);
}

TEST(SampleEngineNoise, TargetArwGivesItsAllanDeviation) {
  // A 20 km coil (tau = 98 us) keeps a second of gyro time cheap. For white rate noise the Allan deviation at T
  // equals the standard deviation of T-means, N / sqrt(T); from the 100 Hz outputs: the 0.01 s means (3000 of them,
  // band 4 / sqrt(2 (M - 1))) and the overlapping Allan deviation at 1 s over 60 s (band 4 / sqrt(2 (60 - 1))).
  GyroConfig c = sample_gyro(RampReset::kBipolar);
  c.optics.coil_length_m = 20000.0;
  c.noise.arw_deg_per_sqrt_h = 0.01;
  c.noise.seed = 11;
  SampleEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(3.0)));
  e.advance(2000);
  std::vector<double> y;
  for (int i = 0; i < 6000; ++i) y.push_back(rad_per_s_to_deg_per_h(e.next_output().rate_rad_per_s));
  const double period_h = e.derived().output_period_s / 3600.0;
  const int m = 3000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < m; ++i) {
    sum += y[static_cast<std::size_t>(i)];
    sum2 += y[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i)];
  }
  const double mean = sum / m;
  const double sd = std::sqrt((sum2 - m * mean * mean) / (m - 1));
  EXPECT_NEAR(sd / (c.noise.arw_deg_per_sqrt_h / std::sqrt(period_h)), 1.0, 4.0 / std::sqrt(2.0 * (m - 1)));
  // Overlapping ADEV at T = 1 s (cluster of 100 outputs) on the integrated angle.
  const auto cluster = static_cast<std::size_t>(std::llround(1.0 / e.derived().output_period_s));
  std::vector<double> angle(y.size() + 1, 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) angle[i + 1] = angle[i] + y[i];
  double acc = 0.0;
  std::size_t terms = 0;
  for (std::size_t i = 0; i + 2 * cluster < angle.size(); ++i, ++terms) {
    const double dd = angle[i + 2 * cluster] - 2.0 * angle[i + cluster] + angle[i];
    acc += dd * dd;
  }
  const double t = static_cast<double>(cluster);
  const double adev_1s = std::sqrt(acc / (2.0 * t * t * static_cast<double>(terms)));
  const double expected_1s = c.noise.arw_deg_per_sqrt_h / std::sqrt(1.0 / 3600.0);
  const double clusters = static_cast<double>(y.size()) / t;
  EXPECT_NEAR(adev_1s / expected_1s, 1.0, 4.0 / std::sqrt(2.0 * (clusters - 1.0)));
  EXPECT_NEAR(mean, 3.0, 4.0 * c.noise.arw_deg_per_sqrt_h / std::sqrt(period_h) / std::sqrt(m));
}

TEST(SampleEngineNoise, AdcQuantisationAloneMakesADeadZone) {
  // No noise, no crosstalk: the slot means round to the code of U0 while U0 |sin phi| < LSB / 2, so the error is 0
  // and the loop holds for |phi_s| < LSB_ADC / (2 U0); beyond it the loop tracks within that zone.
  GyroConfig c = sample_gyro(RampReset::kBipolar);
  c.loop.ramp_bits = 20;  // DAC steps (6e-6 rad) well below the zone (6.1e-5 rad with a 14-bit ADC)
  c.sample.adc_bits = 14;
  const double zone = quantum_rad(c);
  for (double f : {0.5, 0.9, -0.9}) {
    SampleEngine e = engine_at_phase(c, f * zone);
    e.advance(20000);
    EXPECT_EQ(e.unwrapped_ramp_rad(), 0.0) << f;
  }
  for (double f : {1.2, 3.0, -2.0}) {
    SampleEngine e = engine_at_phase(c, f * zone);
    e.advance(2000);
    const double u0 = e.unwrapped_ramp_rad();
    e.advance(100000);
    const double measured = -(e.unwrapped_ramp_rad() - u0) / 100000.0;
    EXPECT_GT(std::abs(measured), 0.0) << f;
    EXPECT_NEAR(measured, f * zone, 1.05 * zone) << f;
  }
}

TEST(SampleEngine, NoCrosstalkReadsTheRateLikeThePhaseEngine) {
  // A nulling loop, exact down to the ADC dead zone LSB_ADC / (2 U0) (the loop may rest anywhere inside it) and the
  // DAC's one LSB over the run.
  GyroConfig c = sample_gyro(RampReset::kBipolar);
  c.loop.ramp_bits = 15;
  const DerivedQuantities d = derive(c);
  for (double rate : {-300.0, 45.0, 2000.0}) {
    SampleEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(rate)));
    e.advance(2000);
    const double phi = d.sagnac_scale_s * deg_per_h_to_rad_per_s(rate);
    const double tol = quantum_rad(c) / std::abs(phi) + 2.0 * d.lsb_phase_rad / (200000 * std::abs(phi));
    EXPECT_NEAR(mean_rate_deg_per_h(e, 200000) / rate, 1.0, tol) << rate;
  }
}

TEST(SampleEngine, SeedsDetermineTheOutputAndCopiesContinueIdentically) {
  GyroConfig c = beta_gyro(1e-4, RampReset::kBipolar);
  c.noise.arw_deg_per_sqrt_h = 0.01;
  c.sample.modulation = Modulation::kRandomWalk;
  c.sample.dac_settling_time_constant_s = 50e-9;
  c.sample.front_end_lowpass_hz = 5e6;
  c.crosstalk.coupling_time_constant_s = 100e-9;
  auto src = std::make_shared<LinearRate>(deg_per_h_to_rad_per_s(-50.0), deg_per_h_to_rad_per_s(40.0));
  c.loop.output_rate_hz = 1000.0;
  SampleEngine a(c, src);
  SampleEngine b(c, src);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(a.next_output().rate_rad_per_s, b.next_output().rate_rad_per_s);
  a.advance(1234);
  SampleEngine copy = a;
  for (int i = 0; i < 20; ++i) {
    const OutputSample sa = a.next_output();
    const OutputSample sc = copy.next_output();
    ASSERT_EQ(sa.rate_rad_per_s, sc.rate_rad_per_s);
    ASSERT_EQ(sa.ramp_phase_rad, sc.ramp_phase_rad);
  }
  // One seed twice: bit-identical. Two seeds: different detector noise and random-walk modulation streams, so every
  // output differs (the rate register keeps 48-bit fractions of the noise: equal sums by chance have probability
  // of the order of 2^-30 per sample).
  c.noise.seed = 1;
  GyroConfig other = c;
  other.noise.seed = 2;
  SampleEngine d(other, src);
  SampleEngine f(GyroConfig(other), src);
  SampleEngine g(c, src);
  int differing = 0;
  for (int i = 0; i < 20; ++i) {
    const OutputSample sd = d.next_output();
    const OutputSample sf = f.next_output();
    const OutputSample sg = g.next_output();
    ASSERT_EQ(sd.rate_rad_per_s, sf.rate_rad_per_s) << i;
    ASSERT_EQ(sd.ramp_phase_rad, sf.ramp_phase_rad) << i;
    differing += sd.rate_rad_per_s != sg.rate_rad_per_s;
  }
  EXPECT_EQ(differing, 20);
}

TEST(SampleEngine, RejectsInconsistentSampleParameters) {
  GyroConfig c = sample_gyro();
  c.sample.modulation = Modulation::kFourState;
  c.sample.samples_per_tau = 9;
  c.sample.skip_samples = 1;
  EXPECT_THROW(SampleEngine(c, std::make_shared<ConstantRate>(0.0)), InputError);
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 4;
  EXPECT_THROW(SampleEngine(c, std::make_shared<ConstantRate>(0.0)), InputError);
  c = sample_gyro();
  c.sample.bias_level_v = 2.5;
  EXPECT_THROW(SampleEngine(c, std::make_shared<ConstantRate>(0.0)), InputError);
}

}  // namespace
}  // namespace foglab
