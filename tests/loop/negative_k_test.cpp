// Negative k (PHYSICS.md section 5's lock rule; loop/lock_theory.hpp): e = k R with k = -m < 0, what every beta > 0
// circuit board has (k = -beta Vpi^2 / (2 pi U0)).
//
// The slow-time loop tau dR/dt = -(phi_s - m R) has its fixed point R* = phi_s / m unstable: the ramp runs away from
// it, upward above R* and downward below. Derived here from that flow, not from the header:
//  - wrap [0, 2 pi): for 0 < phi_s < 2 pi m, R* lies inside the range; below it the ramp falls to 0 and wraps to
//    2 pi, above it, where it rises to 2 pi and wraps to 0: trapped at the wrap, chattering across it with a bounded
//    unwrapped ramp (zero output). Outside, phi_s - m R keeps one sign over the range and the ramp sweeps it all.
//  - centered [-pi, pi): the same at the +-pi wrap for |phi_s| < pi m.
//  - bipolar (-2 pi, 2 pi): a reset puts R at 0, where the flow is continuous; from 0 the ramp runs down to -2 pi
//    (phi_s > 0, R* > 0) or up to 2 pi (phi_s < 0) and is put back at 0: it never locks, sweeping [-2 pi, 0] or
//    [0, 2 pi] once per period whatever |phi_s|.
// The reading outside lock is sgn 2 pi tau / T with T = tau * integral over the swept span of dR / |phi_s - m R|,
// integrated here by Simpson's rule with its error bound (as tests/loop/lock_theory_test.cpp).
// The engines are checked at points 1 % of the band's width inside and outside each edge (lock by the ramp: no
// counted reset and travel below pi / 2 over the second half; loop/ramp.hpp counts chatter across the wrap as no
// reset), and their mean output against the closed form to 2 m / K + m LSB / |phi_s| (the discrete map's lag, as in
// lock_theory_test) plus one ramp span (2 pi) over the window's travel.
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "lock_run.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Span {
  double lo, hi;
};

// The band the flow above gives, for m = -k > 0; nullopt (empty) for bipolar.
std::optional<PhaseInterval> derived_band(RampReset a, double m) {
  switch (a) {
    case RampReset::kWrap: return PhaseInterval{0.0, kTwoPi * m};
    case RampReset::kCentered: return PhaseInterval{-kPi * m, kPi * m};
    case RampReset::kBipolar: break;
  }
  return std::nullopt;
}

// The span swept between resets outside lock.
Span swept_span(RampReset a, double phi) {
  switch (a) {
    case RampReset::kWrap: return {0.0, kTwoPi};
    case RampReset::kCentered: return {-kPi, kPi};
    case RampReset::kBipolar: break;
  }
  return phi > 0.0 ? Span{-kTwoPi, 0.0} : Span{0.0, kTwoPi};
}

struct Reading {
  double phase_rad;  // sgn 2 pi / (T / tau)
  double rel_error;  // Simpson's bound on T / tau, relative
};

// T / tau = integral of dR / |phi - m R| over the span (Simpson, n intervals): |error| <= (b - a) h^4 max|f''''| / 180,
// f'''' = 24 m^4 / |phi - m R|^5.
Reading slow_time_reading(RampReset a, double m, double phi) {
  const Span s = swept_span(a, phi);
  const int n = 1 << 16;
  const double h = (s.hi - s.lo) / n;
  double sum = 0.0;
  double min_v = kInf;
  for (int i = 0; i <= n; ++i) {
    const double v = std::abs(phi - m * (s.lo + h * i));
    min_v = std::min(min_v, v);
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += w / v;
  }
  const double t = sum * h / 3.0;
  const double bound = (s.hi - s.lo) * std::pow(h, 4) * 24.0 * std::pow(m, 4) / (180.0 * std::pow(min_v, 5));
  // Outside lock the ramp moves down (R decreasing) when phi - m R > 0 over the span: the reading is positive.
  const double sign = phi - m * 0.5 * (s.lo + s.hi) > 0.0 ? 1.0 : -1.0;
  return {sign * kTwoPi / t, bound / t + 1e-12};
}

TEST(NegativeK, LockIntervalIsTheJumpOfEAcrossTheWrap) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    for (double m : {1e-7, 3e-3}) {
      const GyroConfig c = test::linear_gyro(-m, a, 14);
      const auto band = lock_interval_phase(c);
      const auto want = derived_band(a, m);
      ASSERT_EQ(band.has_value(), want.has_value()) << static_cast<int>(a);
      if (!want) continue;
      EXPECT_NEAR(band->lower_rad, want->lower_rad, 1e-15 * m);
      EXPECT_NEAR(band->upper_rad, want->upper_rad, 1e-15 * m);
    }
  }
}

TEST(NegativeK, ClosedFormsAgainstTheSlowTimeIntegral) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    for (double m : {1e-4, 2e-3}) {
      const GyroConfig c = test::linear_gyro(-m, a, 16);
      // In units of 2 pi m: just outside each edge, inside, far outside, and (bipolar) near 0.
      for (double f : {-0.01, 0.01, 0.5, 0.99, 1.01, 3.0, -3.0, -25.0, 0.52, -0.52, -0.49}) {
        const double phi = f * kTwoPi * m;
        const auto band = derived_band(a, m);
        const double got = measured_phase_rad(c, phi);
        if (band && phi >= band->lower_rad && phi <= band->upper_rad) {
          EXPECT_EQ(got, 0.0) << static_cast<int>(a) << " f " << f;
          EXPECT_EQ(reset_period_s(c, phi), kInf);
          continue;
        }
        const Reading want = slow_time_reading(a, m, phi);
        EXPECT_NEAR(got / want.phase_rad, 1.0, want.rel_error) << static_cast<int>(a) << " m " << m << " f " << f;
        EXPECT_GT(got * phi, 0.0);  // the reading keeps the input's sign
      }
    }
  }
}

// Gyros with a short and a long coil (as lock_theory_test), negative k.
GyroConfig short_gyro(RampReset a, double k) {
  GyroConfig c = test::linear_gyro(k, a, 12, 0.5);
  c.optics.coil_length_m = 400.0;
  c.optics.coil_diameter_m = 0.05;
  return c;
}
GyroConfig long_gyro(RampReset a, double k) {
  GyroConfig c = test::linear_gyro(k, a, 20, 0.125);
  c.optics.coil_length_m = 5000.0;
  c.optics.coil_diameter_m = 0.15;
  return c;
}

template <class Engine>
Engine engine_at(const GyroConfig& c, double phi) {
  return Engine(c, std::make_shared<ConstantRate>(phi / derive(c).sagnac_scale_s));
}

// Mean measured phase per tau over `window` steps after `settle`, and its tolerance against the slow-time reading.
template <class Engine>
double mean_phase(Engine e, std::int64_t settle, std::int64_t window) {
  e.advance(settle);
  const double u0 = e.unwrapped_ramp_rad();
  e.advance(window);
  return -(e.unwrapped_ramp_rad() - u0) / static_cast<double>(window);
}

TEST(NegativeK, PhaseEngineLocksAcrossTheWrapAndNeverOnABipolarRamp) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    for (const GyroConfig& c : {short_gyro(a, -3e-3), long_gyro(a, -1e-3)}) {
      const double m = -c.crosstalk.k;
      SCOPED_TRACE(::testing::Message() << "reset " << static_cast<int>(a) << ", " << c.loop.ramp_bits << " bits");
      // Near an edge T <= (tau / m) ln(1 + 1 / 0.01) = 4.6 tau / m: 40 / m steps give >= 4 periods per half.
      const auto steps = static_cast<std::int64_t>(40.0 / m);
      const auto band = lock_interval_phase(c);
      if (a == RampReset::kBipolar) {
        ASSERT_FALSE(band.has_value());
        for (double f : {-0.5, -0.01, 0.01, 0.5, 0.99}) {
          EXPECT_FALSE(test::locked_in_second_half(engine_at<PhaseEngine>(c, f * kTwoPi * m), steps)) << f;
        }
        continue;
      }
      ASSERT_TRUE(band.has_value());
      const double d = 0.01 * (band->upper_rad - band->lower_rad);
      EXPECT_TRUE(test::locked_in_second_half(engine_at<PhaseEngine>(c, band->lower_rad + d), steps));
      EXPECT_TRUE(test::locked_in_second_half(engine_at<PhaseEngine>(c, band->upper_rad - d), steps));
      EXPECT_FALSE(test::locked_in_second_half(engine_at<PhaseEngine>(c, band->lower_rad - d), steps));
      EXPECT_FALSE(test::locked_in_second_half(engine_at<PhaseEngine>(c, band->upper_rad + d), steps));
      // Locked, the output is 0: the chatter's net ramp travel stays bounded (below pi / 2 over the window).
      const auto window = static_cast<std::int64_t>(400.0 / m);
      const double inside = mean_phase(engine_at<PhaseEngine>(c, 0.5 * (band->lower_rad + band->upper_rad)),
                                       static_cast<std::int64_t>(20.0 / m), window);
      EXPECT_LT(std::abs(inside), kPi / 2.0 / static_cast<double>(window));
    }
  }
}

TEST(NegativeK, PhaseEngineMeanOutputFollowsTheClosedForms) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    for (const GyroConfig& c : {short_gyro(a, -3e-3), long_gyro(a, -1e-3)}) {
      const double m = -c.crosstalk.k;
      const double lsb = kTwoPi / std::ldexp(1.0, c.loop.ramp_bits);
      for (double f : {-2.0, -0.05, 1.05, 4.0, 0.3, -0.3}) {
        const double phi = f * kTwoPi * m;
        const double theory = measured_phase_rad(c, phi);
        if (theory == 0.0) continue;  // inside the band (wrap, centered): the lock test above
        const double period_taus = kTwoPi / std::abs(theory);
        const auto window = static_cast<std::int64_t>(50.0 * period_taus);
        const double got = mean_phase(engine_at<PhaseEngine>(c, phi), static_cast<std::int64_t>(10.0 / m + 2.0 * period_taus),
                                      window);
        // The discrete map lags the slow-time loop by about 1 / K steps, which acts as phi_s and k perturbed by a
        // relative eps = 2 m / K (plus e read at the code floor, m LSB / |phi_s|): the tolerance is the closed form's
        // change under those perturbations (large near an edge, where the reading is steep in phi_s). And at each
        // reset e jumps by 2 pi m, which the rate register follows over 1 / K steps: the ramp overshoots the start of
        // its sweep by up to dR = 2 pi m / K, so the period loses the slow-time travel time over that first dR (large
        // next to phi_s = 0, where the sweep starts slowly).
        const double eps = 2.0 * m / c.loop.gain + m * lsb / std::abs(phi);
        double tol = kTwoPi / static_cast<double>(window);
        const Span span = swept_span(a, phi);
        const double start = theory > 0.0 ? span.hi : span.lo;  // reading > 0: the ramp sweeps downward
        const double dr = (theory > 0.0 ? -1.0 : 1.0) * kTwoPi * m / c.loop.gain;
        const double lost_taus = std::abs(std::log(std::abs(phi - m * (start + dr)) / std::abs(phi - m * start))) / m;
        tol += std::abs(kTwoPi / (period_taus - lost_taus) - std::abs(theory));
        for (double sp : {1.0 - eps, 1.0 + eps}) {
          GyroConfig p = c;
          p.crosstalk.k = c.crosstalk.k * sp;
          tol += 0.5 * (std::abs(measured_phase_rad(c, phi * sp) - theory) + std::abs(measured_phase_rad(p, phi) - theory));
        }
        EXPECT_NEAR(got, theory, tol) << "reset " << static_cast<int>(a) << ", " << c.loop.ramp_bits << " bits, f " << f;
      }
    }
  }
}

// The sample engine with circuit crosstalk beta > 0: k = -beta Vpi^2 / (2 pi U0) < 0 (plant/circuit_equivalent.hpp).
GyroConfig circuit_gyro(RampReset a, double beta_per_v) {
  GyroConfig c = test::sample_gyro(a, 18, 18);
  c.crosstalk.model = CrosstalkModel::kCircuit;
  c.crosstalk.beta_per_v = beta_per_v;
  return c;
}

TEST(NegativeK, SampleEngineWithPositiveBetaLocksOnThePositiveSideOfAWrapRamp) {
  // beta for m = 1e-3. The tolerance of the edges is 3 % of the band's width: the ADC's dead zone
  // (LSB_ADC / (2 U0) = 3.8e-6 rad, 0.06 % of 2 pi m) and the pair demodulator's half-slot lag (m / K = 0.4 %).
  const double m = 1e-3;
  GyroConfig probe = circuit_gyro(RampReset::kWrap, 0.0);
  const double beta = m * kTwoPi * probe.sample.bias_level_v / (probe.sample.v_pi_v * probe.sample.v_pi_v);
  const auto steps = static_cast<std::int64_t>(40.0 / m);
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered}) {
    const GyroConfig c = circuit_gyro(a, beta);
    const auto band = lock_interval_phase(c);  // the circuit's linear equivalent
    ASSERT_TRUE(band.has_value());
    const auto want = derived_band(a, m);
    EXPECT_NEAR(band->lower_rad, want->lower_rad, 1e-12 * m);
    EXPECT_NEAR(band->upper_rad, want->upper_rad, 1e-12 * m);
    const double w = band->upper_rad - band->lower_rad;
    SCOPED_TRACE(::testing::Message() << "reset " << static_cast<int>(a));
    EXPECT_TRUE(test::locked_in_second_half(engine_at<SampleEngine>(c, band->lower_rad + 0.03 * w), steps));
    EXPECT_TRUE(test::locked_in_second_half(engine_at<SampleEngine>(c, band->upper_rad - 0.03 * w), steps));
    EXPECT_FALSE(test::locked_in_second_half(engine_at<SampleEngine>(c, band->lower_rad - 0.03 * w), steps));
    EXPECT_FALSE(test::locked_in_second_half(engine_at<SampleEngine>(c, band->upper_rad + 0.03 * w), steps));
  }
  // Bipolar: no lock on either side, and the mean output is the closed form's to 3 % of 2 pi m plus a span per window.
  const GyroConfig c = circuit_gyro(RampReset::kBipolar, beta);
  EXPECT_FALSE(lock_interval_phase(c).has_value());
  for (double f : {0.5, -0.5, 2.0}) {
    const double phi = f * kTwoPi * m;
    EXPECT_FALSE(test::locked_in_second_half(engine_at<SampleEngine>(c, phi), steps)) << f;
    const double theory = measured_phase_rad(c, phi);
    const auto window = static_cast<std::int64_t>(20.0 * kTwoPi / std::abs(theory));
    const double got = mean_phase(engine_at<SampleEngine>(c, phi), static_cast<std::int64_t>(10.0 / m), window);
    EXPECT_NEAR(got, theory, 0.03 * kTwoPi * m + kTwoPi / static_cast<double>(window)) << f;
  }
}

}  // namespace
}  // namespace foglab
