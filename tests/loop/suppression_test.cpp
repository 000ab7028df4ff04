// Dead-band suppression in the engines (loop/suppression.hpp, PHYSICS.md section 9) against its closed forms.
//
// Measured Sagnac phase = -(mean feedback step) = -(change of the integrated feedback) / steps. Tolerances:
//  - phase jumps: each interval's travel (R* - R0)(1 - e^-x) has R0 uniform on a 2 pi window, independent from
//    interval to interval, so the mean over N intervals of J steps has the standard error
//    (2 pi / sqrt 12)(1 - e^-x) / (J sqrt N) rad per step; the discrete loop departs from the slow-time limit by
//    O(k / K) relatively (tests/loop/phase_engine_test.cpp), and the DAC quantisation by at most 2 LSB over the run;
//  - zero-mean 2 pi: the crosstalk becomes a zero-mean white error of at most k 2 pi / 2 per step (P(1 - P) <= 1/4),
//    which the loop passes to the output sum unfiltered: standard error k pi / sqrt(n); the code quantisation of x
//    leaves a bias of at most k LSB;
//  - random dither and random-walk modulation: batch means give the standard error of the run itself (40 batches
//    of the long-correlated output), plus each method's residual bias where the theory bounds it.
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/loop/suppression.hpp"
#include "lock_run.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

PhaseEngine engine_at(const GyroConfig& c, double phi_s) {
  PhaseEngineOptions o;
  o.include_earth_rate = false;
  return PhaseEngine(c, std::make_shared<ConstantRate>(phi_s / derive(c).sagnac_scale_s), o);
}

template <class Engine>
double measured_phase(Engine& e, std::int64_t steps) {
  const double u0 = e.unwrapped_ramp_rad();
  e.advance(steps);
  return -(e.unwrapped_ramp_rad() - u0) / static_cast<double>(steps);
}

// Mean and standard error over `batches` consecutive batches of `steps` each.
template <class Engine>
std::pair<double, double> batch_mean(Engine& e, int batches, std::int64_t steps) {
  std::vector<double> m;
  for (int b = 0; b < batches; ++b) m.push_back(measured_phase(e, steps));
  const double mean = std::accumulate(m.begin(), m.end(), 0.0) / batches;
  double ss = 0.0;
  for (double x : m) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / (batches - 1) / batches)};
}

GyroConfig jump_gyro(double k, RampReset reset, std::int64_t interval_taus) {
  GyroConfig c = test::linear_gyro(k, reset);
  c.suppression.method = SuppressionMethod::kPhaseJumps;
  c.suppression.jump_interval_s = static_cast<double>(interval_taus) * derive(c).tau_s;
  return c;
}

TEST(SuppressionKernels, DrawWhatTheHeaderStates) {
  // PhaseJumper: due every J steps; R0 = lo + u LSB + frac(R), u uniform on 2^N codes: the mean code of M reloads
  // is (2^N - 1) / 2 within 4 standard errors 2^N / sqrt(12 M).
  const int n_bits = 10;
  const std::int64_t lsb_units = std::int64_t{1} << (kPhaseBits - n_bits);
  PhaseJumper jumper({.interval_steps = 7, .window_lo_units = -kPiUnits, .dac_bits = n_bits, .seed = 3});
  int due = 0;
  for (int i = 0; i < 70; ++i) due += jumper.due();
  EXPECT_EQ(due, 10);
  const std::int64_t fraction = 12345;  // below one LSB
  const int m = 200000;
  double sum_code = 0.0;
  for (int i = 0; i < m; ++i) {
    const std::int64_t r0 = jumper.reload(5 * lsb_units + fraction);
    ASSERT_EQ((r0 + kPiUnits) % lsb_units, fraction);
    ASSERT_GE(r0, -kPiUnits);
    ASSERT_LT(r0, kPiUnits);
    sum_code += static_cast<double>((r0 + kPiUnits) / lsb_units);
  }
  const double codes = std::ldexp(1.0, n_bits);
  EXPECT_NEAR(sum_code / m, (codes - 1.0) / 2.0, 4.0 * codes / std::sqrt(12.0 * m));
  // ZeroMean2Pi: code or code - 2^N, the latter with P = x / 2 pi (binomial error sqrt(P (1 - P) / M)).
  ZeroMean2Pi zero_mean({.dac_bits = n_bits, .seed = 3});
  for (double p : {0.1, 0.5, 0.93}) {
    const auto x = static_cast<std::int64_t>(p * static_cast<double>(kTwoPiUnits));
    int low = 0;
    for (int i = 0; i < m; ++i) {
      const std::int64_t c = zero_mean.code(x);
      ASSERT_TRUE(c == (x >> (kPhaseBits - n_bits)) || c == (x >> (kPhaseBits - n_bits)) - (1 << n_bits));
      low += c < 0;
    }
    EXPECT_NEAR(static_cast<double>(low) / m, p, 4.0 * std::sqrt(p * (1.0 - p) / m)) << p;
  }
  // DitherSource: random D uniform in [-A, A] (variance A^2 / 3, its sample variance within 4 standard errors
  // A^2 sqrt(4/45 / M)); periodic A sin(2 pi f n tau) to the rounding.
  DitherSource random({.periodic = false, .amplitude_rad = 0.5, .seed = 3});
  std::vector<std::int64_t> d(m);
  random.fill(0, d);
  const double a = static_cast<double>(random.amplitude_units);
  double sum = 0.0;
  double sum2 = 0.0;
  for (std::int64_t v : d) {
    ASSERT_LE(std::abs(v), random.amplitude_units);
    sum += static_cast<double>(v) / a;
    sum2 += (static_cast<double>(v) / a) * (static_cast<double>(v) / a);
  }
  EXPECT_NEAR(sum / m, 0.0, 4.0 / std::sqrt(3.0 * m));
  EXPECT_NEAR(sum2 / m, 1.0 / 3.0, 4.0 * std::sqrt(4.0 / 45.0 / m));
  DitherSource periodic({.periodic = true, .amplitude_rad = 0.5, .frequency_hz = 1000.0, .tau_s = 1e-5, .seed = 3});
  std::vector<std::int64_t> q(400);
  periodic.fill(1000, q);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double expected = a * std::sin(kTwoPi * 1000.0 * 1e-5 * static_cast<double>(1000 + i));
    EXPECT_NEAR(static_cast<double>(q[i]), expected, 1.0);
  }
}

TEST(PhaseJumps, InsideTheFormerBandTheOutputFollowsTheClosedForm) {
  struct Point {
    RampReset reset;
    double k;
    std::int64_t jump_taus;
    double phi_over_2pi_k;  // inside the unsuppressed band
  };
  for (const Point p : {Point{RampReset::kBipolar, 1e-3, 500, 0.5}, Point{RampReset::kBipolar, 1e-3, 1000, -0.8},
                        Point{RampReset::kBipolar, 2e-4, 1000, 0.6}, Point{RampReset::kCentered, 1e-3, 300, 0.3},
                        Point{RampReset::kWrap, 1e-3, 500, -0.6}}) {
    const GyroConfig c = jump_gyro(p.k, p.reset, p.jump_taus);
    const double phi = p.phi_over_2pi_k * kTwoPi * p.k;
    ASSERT_EQ(measured_phase_rad(c, phi), 0.0);  // locked without suppression
    const double lsb = derive(c).lsb_phase_rad;
    // e_mean over the reload window [lo, lo + 2 pi) of codes: k (lo + pi - LSB / 2).
    const double lo = p.reset == RampReset::kWrap ? 0.0 : -kPi;
    const double e_mean = p.k * (lo + kPi - 0.5 * lsb);
    const double x = p.k * static_cast<double>(p.jump_taus);
    const double theory = (phi + e_mean) * -std::expm1(-x) / x;
    const std::int64_t intervals = 8'000'000 / p.jump_taus;
    PhaseEngine e = engine_at(c, phi);
    e.advance(10 * p.jump_taus);  // ends on a jump
    const std::int64_t n = intervals * p.jump_taus;
    const double m = measured_phase(e, n);
    const double se = kTwoPi / std::sqrt(12.0) * -std::expm1(-x) / (static_cast<double>(p.jump_taus) *
                                                                      std::sqrt(static_cast<double>(intervals)));
    // + LSB / J: a blanked slot's quantised step, which the loop does not see, is within one LSB of s.
    const double tol = 4.0 * se + 3.0 * p.k / c.loop.gain * std::abs(theory) + lsb / static_cast<double>(p.jump_taus) +
                       2.0 * lsb / static_cast<double>(n);
    EXPECT_NEAR(m, theory, tol) << "k " << p.k << " J " << p.jump_taus << " phi/2pi k " << p.phi_over_2pi_k;
    // The theory must be distinguishable from both the locked (0) and the ideal (phi + e_mean) reading.
    EXPECT_GT(std::abs(theory - (phi + e_mean)), 2.0 * tol);
  }
}

TEST(PhaseJumps, AreInvisibleWithoutCrosstalk) {
  // No crosstalk: the reloads and the blanked slots must not move the output (the jump is kept out of s; a leak
  // would be of order pi / J per step). What remains: the loop reads the rate from the J - 1 seen slots, and the
  // quantised DAC step of each blanked slot, which it does not see, lies within one LSB of s: at most LSB / J per
  // step, plus 2 LSB over the run.
  const std::int64_t j = 97;
  GyroConfig c = jump_gyro(0.0, RampReset::kBipolar, j);
  c.crosstalk.model = CrosstalkModel::kNone;
  const double lsb = derive(c).lsb_phase_rad;
  for (double phi : {3e-4, -1.7e-3, 2.5e-6}) {
    PhaseEngine e = engine_at(c, phi);
    const std::int64_t n = 1'000'000;
    EXPECT_NEAR(measured_phase(e, n), phi, lsb / static_cast<double>(j) + 2.0 * lsb / static_cast<double>(n)) << phi;
  }
}

TEST(ZeroMean2Pi, RemovesTheLinearLockAndItsScaleFactorError) {
  // E[e] = (1 - x / 2 pi) k x + (x / 2 pi) k (x - 2 pi) = 0: the output is the input inside the former band and
  // outside it (where the unsuppressed loop reads -2 pi k / ln(1 - 2 pi k / phi)).
  struct Point {
    RampReset reset;
    double phi_over_2pi_k;
  };
  const double k = 1e-3;
  for (const Point p : {Point{RampReset::kBipolar, 0.5}, Point{RampReset::kBipolar, -0.9},
                        Point{RampReset::kWrap, -0.5}, Point{RampReset::kCentered, 0.25},
                        Point{RampReset::kBipolar, 3.0}}) {
    GyroConfig c = test::linear_gyro(k, p.reset);
    const double phi = p.phi_over_2pi_k * kTwoPi * k;
    c.suppression.method = SuppressionMethod::kZeroMean2Pi;
    PhaseEngine e = engine_at(c, phi);
    e.advance(100000);
    const std::int64_t n = 4'000'000;
    const double tol = 4.0 * k * kPi / std::sqrt(static_cast<double>(n)) + k * derive(c).lsb_phase_rad +
                       2.0 * derive(c).lsb_phase_rad / static_cast<double>(n);
    EXPECT_NEAR(measured_phase(e, n), phi, tol) << p.phi_over_2pi_k;
    EXPECT_GT(std::abs(measured_phase_rad(test::linear_gyro(k, p.reset), phi) - phi), 10.0 * tol);
  }
}

TEST(RandomDither, RemovesTheLockWhenItsRandomWalkCoversTheRampRangeQuickly) {
  // The ramp random-walks with variance D = A^2 / 3 per step and crosses the bipolar range L = 4 pi in L^2 / D
  // steps; the crosstalk seen averages to its mean over the range, with a residual pull of the order k L^2 / D
  // per crossing, a relative bias of order k L / D on the reading. Tolerance: 4 batch-means standard errors plus
  // 3 k L / D |phi| (an order-of-magnitude bound: factor 3 for the unknown O(1) coefficient).
  const double k = 1e-4;
  for (double a : {1.0, 2.0}) {
    GyroConfig c = test::linear_gyro(k, RampReset::kBipolar);
    c.suppression.method = SuppressionMethod::kRandomDither;
    c.suppression.dither_amplitude_rad = a;
    const double phi = 0.5 * kTwoPi * k;
    PhaseEngine e = engine_at(c, phi);
    e.advance(200000);
    const auto [mean, se] = batch_mean(e, 40, 100000);
    const double bias = 3.0 * k * 4.0 * kPi / (a * a / 3.0) * std::abs(phi);
    EXPECT_NEAR(mean, phi, 4.0 * se + bias) << "A = " << a;
    EXPECT_LT(4.0 * se + bias, 0.2 * phi);  // the test tells the unlocked loop (phi) from the locked one (0)
  }
}

// The beta V^2 board of tests/loop/sample_engine_test.cpp: k = -beta Vpi^2 / (2 pi U0) = 1e-3.
GyroConfig beta_board(double k) {
  GyroConfig c;
  c.loop.ramp_bits = 18;
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 1;
  c.sample.adc_bits = 18;
  c.sample.gain_loop = false;
  c.crosstalk.model = CrosstalkModel::kCircuit;
  c.crosstalk.beta_per_v = -k * kTwoPi * c.sample.bias_level_v / (c.sample.v_pi_v * c.sample.v_pi_v);
  return c;
}

TEST(RandomWalkModulation, SuppressionMethodSelectsTheSampleEnginesRandomWalk) {
  // [suppression] method = "random-walk-modulation" runs exactly sample.modulation = "random-walk" (same seed, same
  // stream), and it changes the run against the square modulation.
  GyroConfig by_method = beta_board(1e-3);
  by_method.suppression.method = SuppressionMethod::kRandomWalkModulation;
  GyroConfig by_modulation = beta_board(1e-3);
  by_modulation.sample.modulation = Modulation::kRandomWalk;
  const auto rate = std::make_shared<ConstantRate>(0.5 * kTwoPi * 1e-3 / derive(by_method).sagnac_scale_s);
  SampleEngine a(by_method, rate);
  SampleEngine b(by_modulation, rate);
  SampleEngine square(beta_board(1e-3), rate);
  a.advance(30000);
  b.advance(30000);
  square.advance(30000);
  EXPECT_EQ(a.unwrapped_ramp_rad(), b.unwrapped_ramp_rad());
  EXPECT_NE(a.unwrapped_ramp_rad(), square.unwrapped_ramp_rad());
  // four-state and random-walk-modulation contradict each other: a config error.
  by_method.sample.modulation = Modulation::kFourState;
  EXPECT_THROW(validate_config(by_method), InputError);
}

// PHYSICS.md section 9: the random-walk modulation removes the dead band. The drive's beta V^2 term demodulates to
// r_n 2 beta V_R Delta V_m: +k R on the three quarters of slots where the modulation steps by +-pi/2 without
// wrapping, -3 k R on the quarter where it wraps (Delta V_m = -+3 pi/2 against the reference's +-pi/2), so zero on
// average. The engine must therefore feed the wrap slots to the first loop (it holds only for the ramp's own
// 2 pi jumps); holding them out, as it first did, leaves +k R and the full band.
TEST(RandomWalkModulation, RemovesTheDeadBandInTheSampleEngine) {
  const double k = 1e-3;
  GyroConfig c = beta_board(k);
  const double phi = 0.5 * kTwoPi * k;
  const auto rate = std::make_shared<ConstantRate>(phi / derive(c).sagnac_scale_s);
  SampleEngineOptions o;
  o.include_earth_rate = false;
  EXPECT_TRUE(test::locked_in_second_half(SampleEngine(c, rate, o), static_cast<std::int64_t>(20.0 / k)));
  c.suppression.method = SuppressionMethod::kRandomWalkModulation;
  EXPECT_FALSE(test::locked_in_second_half(SampleEngine(c, rate, o), static_cast<std::int64_t>(20.0 / k)));
  SampleEngine e(c, rate, o);
  e.advance(20000);
  // A zero-mean per-slot residual of at most 3 pi k 2 pi: 4 standard errors over n slots are 4 (6 pi^2 k) / sqrt(n).
  const int batches = 40;
  const std::int64_t steps = 50000;
  const auto [mean, se] = batch_mean(e, batches, steps);
  const double bound = 6.0 * kPi * kPi * k / std::sqrt(static_cast<double>(batches * steps));
  EXPECT_LT(se, bound);
  EXPECT_NEAR(mean, phi, 4.0 * bound);
}

TEST(Suppression, AnIntervalTooShortIsRejectedWithItsFileLine) {
  // [suppression] on lines 5-7 after a 4-line [optics]: the engine's check names the key's line.
  const GyroConfig c = parse_gyro_config("[optics]\ncoil_length_m = 2200\ncoil_diameter_m = 0.12\nwavelength_nm = 1550\n"
                                         "[suppression]\nmethod = \"phase-jumps\"\njump_interval_s = 1e-6\n",
                                         "g.toml");
  try {
    PhaseEngine e(c, std::make_shared<ConstantRate>(0.0));
    FAIL() << "a 1 us jump interval was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("g.toml:7: suppression.jump_interval_s"), std::string::npos) << err.what();
  }
}

TEST(Suppression, EachEngineRejectsTheMethodsItDoesNotRun) {
  GyroConfig c = test::linear_gyro(1e-3, RampReset::kBipolar);
  const auto rate = std::make_shared<ConstantRate>(0.0);
  c.suppression.method = SuppressionMethod::kRandomWalkModulation;
  try {
    PhaseEngine e(c, rate);
    FAIL() << "the phase engine accepted random-walk-modulation";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("suppression.method"), std::string::npos) << err.what();
  }
  for (SuppressionMethod m :
       {SuppressionMethod::kPhaseJumps, SuppressionMethod::kZeroMean2Pi, SuppressionMethod::kRandomDither}) {
    c.suppression.method = m;
    EXPECT_THROW(SampleEngine(c, rate), InputError) << enum_to_name(m);
  }
  c.suppression.method = SuppressionMethod::kPhaseJumps;
  c.suppression.jump_interval_s = 1.2 * derive(c).tau_s;  // rounds to one transit time
  EXPECT_THROW(PhaseEngine(c, rate), InputError);
}

TEST(Suppression, SameSeedSameOutputAndCopiesContinueIdentically) {
  for (SuppressionMethod m :
       {SuppressionMethod::kPhaseJumps, SuppressionMethod::kZeroMean2Pi, SuppressionMethod::kRandomDither}) {
    GyroConfig c = test::linear_gyro(1e-3, RampReset::kBipolar);
    c.suppression.method = m;
    c.suppression.jump_interval_s = 333 * derive(c).tau_s;
    PhaseEngine a = engine_at(c, 1e-3);
    PhaseEngine b = engine_at(c, 1e-3);
    a.advance(12345);
    b.advance(12345);
    PhaseEngine copy = a;
    a.advance(54321);
    copy.advance(54321);
    b.advance(54321);
    EXPECT_EQ(a.unwrapped_ramp_rad(), copy.unwrapped_ramp_rad()) << enum_to_name(m);
    EXPECT_EQ(a.unwrapped_ramp_rad(), b.unwrapped_ramp_rad()) << enum_to_name(m);
    c.noise.seed = 2;
    PhaseEngine other = engine_at(c, 1e-3);
    other.advance(12345 + 54321);
    EXPECT_NE(a.unwrapped_ramp_rad(), other.unwrapped_ramp_rad()) << enum_to_name(m);
  }
}

}  // namespace
}  // namespace foglab
