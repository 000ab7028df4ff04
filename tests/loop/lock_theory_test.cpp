// loop/lock_theory.hpp against PHYSICS.md section 5, computed here from its equations and not from the header's
// closed forms, and against what the phase engine does at the predicted edges.
//
// The slow-time loop is tau dR/dt = -(phi_s + e(R)) (PHYSICS.md section 3).
//  - Lock rule: the loop locks iff -phi_s lies in [min e, max e] over the ramp range of the architecture:
//    wrap [0, 2 pi), centered [-pi, pi), bipolar (-2 pi, 2 pi).
//  - Outside lock the ramp sweeps its reset span once per period T = tau * integral over the span of
//    dR / |phi_s + e(R)|, and the loop reads the Sagnac phase sgn(phi_s + e) 2 pi tau / T. The span is the whole range
//    for wrap and centered; bipolar sweeps [-2 pi, 0] downward (phi_s + e > 0: it jumps from -2 pi back to 0) and
//    [0, 2 pi] upward.
// Here T is integrated numerically (composite Simpson for the linear model, trapezoid for the periodic sine), with
// the quadrature's own error bound as the tolerance.
#include "foglab/loop/lock_theory.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "lock_run.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Sagnac scale K_s = 2 pi L D / (lambda c) (PHYSICS.md section 2), from the optics alone.
double sagnac_scale_s(const GyroConfig& c) {
  return kTwoPi * c.optics.coil_length_m * c.optics.coil_diameter_m /
         (c.optics.wavelength_nm * 1e-9 * kSpeedOfLight_m_per_s);
}
double tau_s(const GyroConfig& c) { return c.optics.group_index * c.optics.coil_length_m / kSpeedOfLight_m_per_s; }

// e(R) of PHYSICS.md section 4.
double e_of(const GyroConfig& c, double r) {
  if (c.crosstalk.model == CrosstalkModel::kLinear) return c.crosstalk.k * r;
  return c.crosstalk.amplitude_rad * std::sin(r + c.crosstalk.phase_rad);
}

struct Span {
  double lo, hi;
};
// The ramp range of the architecture, and the span it sweeps between two resets when moving down or up.
Span range_of(RampReset a) {
  switch (a) {
    case RampReset::kWrap: return {0.0, kTwoPi};
    case RampReset::kCentered: return {-kPi, kPi};
    case RampReset::kBipolar: break;
  }
  return {-kTwoPi, kTwoPi};
}
Span sweep_of(RampReset a, bool downward) {
  if (a != RampReset::kBipolar) return range_of(a);
  return downward ? Span{-kTwoPi, 0.0} : Span{0.0, kTwoPi};
}

struct Quadrature {
  double periods_in_tau;  // T / tau, +infinity in lock
  double sign;            // sgn(phi_s + e) over the span: the sign of the reading
  double error_bound;     // bound on the quadrature error of T / tau
};

// T / tau = integral of dR / |phi_s + e(R)| over the span the ramp sweeps. Lock when phi_s + e changes sign on the
// ramp range (the nodes are 2 pi / 2^16 apart; test points lie at least 1% of the band width from an edge).
Quadrature integrate(const GyroConfig& c, double phi) {
  const Span range = range_of(c.loop.ramp_reset);
  const int n = 1 << 16;
  double lo_v = kInf;
  double hi_v = -kInf;
  for (int i = 0; i <= n; ++i) {
    const double v = phi + e_of(c, range.lo + (range.hi - range.lo) * i / n);
    lo_v = std::min(lo_v, v);
    hi_v = std::max(hi_v, v);
  }
  if (lo_v <= 0.0 && hi_v >= 0.0) return {kInf, 0.0, 0.0};
  const bool downward = lo_v > 0.0;  // phi_s + e > 0: dR/dt < 0
  const Span s = sweep_of(c.loop.ramp_reset, downward);
  const double h = (s.hi - s.lo) / n;
  const double m = downward ? lo_v : -hi_v;  // min |phi_s + e|
  double sum = 0.0;
  if (c.crosstalk.model == CrosstalkModel::kLinear) {
    // Simpson: |error| <= (b - a) h^4 max|f''''| / 180, f = 1 / |phi + k R|, f'''' = 24 k^4 / |phi + k R|^5.
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += w / std::abs(phi + e_of(c, s.lo + h * i));
    }
    const double k = c.crosstalk.k;
    const double bound = (s.hi - s.lo) * std::pow(h, 4) * 24.0 * std::pow(k, 4) / (180.0 * std::pow(m, 5));
    return {sum * h / 3.0, downward ? 1.0 : -1.0, bound + 1e-13 * sum * h};
  }
  // The sine's integrand is periodic over the span (2 pi): the trapezoid rule converges geometrically, with error
  // about 2 (T/tau) exp(-n y), y = acosh(|phi| / A) the distance of the integrand's poles from the real axis.
  for (int i = 0; i < n; ++i) sum += 1.0 / std::abs(phi + e_of(c, s.lo + h * i));
  const double y = std::acosh(std::abs(phi) / c.crosstalk.amplitude_rad);
  const double t = sum * h;
  return {t, downward ? 1.0 : -1.0, 2.0 * t * std::exp(-n * y) + 1e-13 * t};
}

// The band [-max e, -min e] from the architecture's range (the extremes of e = k R are at its ends).
PhaseInterval linear_band(const GyroConfig& c) {
  const Span r = range_of(c.loop.ramp_reset);
  return {-c.crosstalk.k * r.hi, -c.crosstalk.k * r.lo};
}

TEST(LockTheory, LinearBandIsTheRangeOfKRForEachArchitecture) {
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    for (double k : {1e-7, 2e-5, 3e-3}) {
      GyroConfig c = test::linear_gyro(k, a, 14);
      c.optics.coil_length_m = 700.0;
      const auto band = lock_interval_phase(c);
      ASSERT_TRUE(band.has_value());
      const PhaseInterval want = linear_band(c);
      EXPECT_NEAR(band->lower_rad, want.lower_rad, 1e-15 * k) << static_cast<int>(a) << " k " << k;
      EXPECT_NEAR(band->upper_rad, want.upper_rad, 1e-15 * k);
      // The rate interval is the phase interval over K_s = 2 pi L D / (lambda c).
      const auto rate = lock_interval_rate_rad_per_s(c);
      ASSERT_TRUE(rate.has_value());
      const double ks = sagnac_scale_s(c);
      EXPECT_NEAR(rate->lower_rad * ks, want.lower_rad, 1e-12 * kTwoPi * k);
      EXPECT_NEAR(rate->upper_rad * ks, want.upper_rad, 1e-12 * kTwoPi * k);
    }
  }
  // Sine: [-A, A] whatever theta and architecture, since every range covers a whole period of the sine.
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    for (double theta : {0.0, 1.1, -2.5}) {
      const auto band = lock_interval_phase(test::sine_gyro(4e-4, theta, a, 14));
      ASSERT_TRUE(band.has_value());
      EXPECT_DOUBLE_EQ(band->lower_rad, -4e-4);
      EXPECT_DOUBLE_EQ(band->upper_rad, 4e-4);
    }
  }
  // No crosstalk: never locks.
  EXPECT_FALSE(lock_interval_phase(test::paper_gyro()).has_value());
  // The paper's gyro (PHYSICS.md section 5): bipolar, k = 1.6e-7 gives the +-0.0583 deg/h band of its turntable test,
  // to the 3% that k's two digits carry.
  const auto paper = lock_interval_rate_rad_per_s(test::linear_gyro(1.6e-7, RampReset::kBipolar, 15));
  ASSERT_TRUE(paper.has_value());
  const double deg_per_h = 3600.0 * 180.0 / kPi;
  EXPECT_NEAR(paper->upper_rad * deg_per_h / 0.0583, 1.0, 0.05 / 1.6);
  EXPECT_NEAR(paper->lower_rad * deg_per_h / -0.0583, 1.0, 0.05 / 1.6);
}

// Points in units of the band: phi = centre + f * half width, |f| > 1 outside.
using TheoryCase = std::tuple<RampReset, CrosstalkModel, double /* k or A (rad) */, double /* f */>;

class ClosedFormVersusQuadrature : public ::testing::TestWithParam<TheoryCase> {};

TEST_P(ClosedFormVersusQuadrature, MeasuredPhaseAndResetPeriod) {
  const auto [reset, model, strength, f] = GetParam();
  GyroConfig c = model == CrosstalkModel::kLinear ? test::linear_gyro(strength, reset, 16)
                                                  : test::sine_gyro(strength, 0.9, reset, 16);
  c.optics.coil_length_m = 1300.0;
  const PhaseInterval band = model == CrosstalkModel::kLinear ? linear_band(c) : PhaseInterval{-strength, strength};
  const double centre = 0.5 * (band.lower_rad + band.upper_rad);
  const double half = 0.5 * (band.upper_rad - band.lower_rad);
  const double phi = centre + f * half;
  const Quadrature q = integrate(c, phi);
  if (std::abs(f) < 1.0) {
    ASSERT_EQ(q.periods_in_tau, kInf);
    EXPECT_EQ(measured_phase_rad(c, phi), 0.0);
    EXPECT_EQ(reset_period_s(c, phi), kInf);
    return;
  }
  ASSERT_LT(q.periods_in_tau, kInf) << "phi " << phi;
  // measured = sgn 2 pi / (T / tau): its relative error is that of T / tau.
  const double want = q.sign * kTwoPi / q.periods_in_tau;
  const double rel = q.error_bound / q.periods_in_tau + 1e-12;
  EXPECT_NEAR(measured_phase_rad(c, phi) / want, 1.0, rel) << "phi " << phi;
  EXPECT_NEAR(reset_period_s(c, phi) / (tau_s(c) * q.periods_in_tau), 1.0, rel + 1e-12);
  // Outside the band the reading keeps the sign of the input.
  EXPECT_GT(want * phi, 0.0);
}

// Each architecture and model, two strengths, at points just outside each edge (f = +-1.02: 1% of the width), at
// 1.5, 3 and 25 half widths, and inside.
INSTANTIATE_TEST_SUITE_P(
    Points, ClosedFormVersusQuadrature,
    ::testing::Combine(::testing::Values(RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar),
                       ::testing::Values(CrosstalkModel::kLinear, CrosstalkModel::kSine),
                       ::testing::Values(1e-4, 2e-3),
                       ::testing::Values(1.02, -1.02, 1.5, -3.0, 25.0, 0.98, -0.5)));

TEST(LockTheory, LinearBipolarSeriesAwayFromTheEdge) {
  // PHYSICS.md: measured = phi - pi k - pi^2 k^2 / (3 phi) + O(k^3 / phi^2) for phi >> 2 pi k. The next term of
  // -2 pi k / ln(1 - x), x = 2 pi k / phi, is -x^3 phi / 90 ... expanded: the remainder stays below (pi k)^3 / phi^2.
  for (double k : {3e-6, 4e-4}) {
    const GyroConfig c = test::linear_gyro(k, RampReset::kBipolar, 20);
    for (double phi_over_edge : {30.0, -80.0}) {
      const double phi = phi_over_edge * kTwoPi * k;
      const double sgn = phi > 0.0 ? 1.0 : -1.0;
      const double a = std::abs(phi);
      const double series = sgn * (a - kPi * k - kPi * kPi * k * k / (3.0 * a));
      EXPECT_NEAR(measured_phase_rad(c, phi), series, std::pow(kPi * k, 3) / (phi * phi)) << k;
    }
  }
}

// Gyros other than the paper's: a short coil with a 12-bit ramp and a long coil with a 20-bit ramp.
struct OtherGyro {
  int ramp_bits;
  double gain, coil_length_m, coil_diameter_m;
  GyroConfig operator()(GyroConfig c) const {
    c.loop.ramp_bits = ramp_bits;
    c.loop.gain = gain;
    c.optics.coil_length_m = coil_length_m;
    c.optics.coil_diameter_m = coil_diameter_m;
    return c;
  }
};
constexpr OtherGyro short_12_bit{12, 0.5, 400.0, 0.05};
constexpr OtherGyro long_20_bit{20, 0.125, 5000.0, 0.15};

// The engine at a constant rate Omega = phi / K_s (K_s from the optics, as above).
PhaseEngine engine_at(const GyroConfig& c, double phi) {
  return PhaseEngine(c, std::make_shared<ConstantRate>(phi / sagnac_scale_s(c)));
}

// Runs at 1% of the band's width inside and outside each edge. Inside, the linear mode decays as (1 - k)^n, and
// the sine's as (1 - A cos)^n with A cos = A sqrt(1 - 0.98^2) = 0.2 A at the fixed point; outside, T is at most
// (tau / k) ln(1 + 1 / 0.02) = 3.9 tau / k for the linear model and 2 pi tau / (A sqrt(1.02^2 - 1)) = 31 tau / A for
// the sine. So 40 / k (resp. 250 / A) transit times settle the ramp inside and give at least 4 resets per half
// outside, which the lock detector (no reset and travel < pi / 2 over the second half) tells apart.
void expect_edges(const GyroConfig& c, const PhaseInterval& band, double strength, double settle) {
  const auto steps = static_cast<std::int64_t>(settle / strength);
  const double d = 0.01 * (band.upper_rad - band.lower_rad);
  EXPECT_TRUE(test::locked_in_second_half(engine_at(c, band.lower_rad + d), steps));
  EXPECT_TRUE(test::locked_in_second_half(engine_at(c, band.upper_rad - d), steps));
  EXPECT_FALSE(test::locked_in_second_half(engine_at(c, band.lower_rad - d), steps));
  EXPECT_FALSE(test::locked_in_second_half(engine_at(c, band.upper_rad + d), steps));
}

TEST(LockTheory, PhaseEngineLocksInsideAndResetsOutsideThePredictedEdges) {
  // Each engine tabulates e over its 2^N (bipolar 2^(N+1)) codes: the 20-bit sine runs on one architecture only.
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    std::vector<GyroConfig> gyros{short_12_bit(test::linear_gyro(3e-3, a)), long_20_bit(test::linear_gyro(1e-3, a)),
                                  short_12_bit(test::sine_gyro(5e-3, 0.7, a))};
    if (a == RampReset::kBipolar) gyros.push_back(long_20_bit(test::sine_gyro(2e-3, -1.2, a)));
    for (const GyroConfig& c : gyros) {
      const bool linear = c.crosstalk.model == CrosstalkModel::kLinear;
      SCOPED_TRACE(::testing::Message() << (linear ? "linear" : "sine") << ", reset " << static_cast<int>(a) << ", "
                                        << c.loop.ramp_bits << " bits");
      const auto band = lock_interval_phase(c);
      ASSERT_TRUE(band.has_value());
      if (linear) {
        expect_edges(c, *band, c.crosstalk.k, 40.0);
      } else {
        expect_edges(c, *band, c.crosstalk.amplitude_rad, 250.0);
      }
    }
  }
}

TEST(LockTheory, PhaseEngineResetsAtThePredictedPeriodOutside) {
  // Over a window of W transit times the engine makes W / T resets, +-1 for the window's phase in the cycle; its
  // period differs from the slow-time T by a relative 2 k / K (the integrator's lag of ~1/K steps against the
  // ramp's time constant 1/k, see phase_engine_test.cpp) plus k LSB / |phi| (e read at the code floor).
  struct Point {
    GyroConfig c;
    double phi;
  };
  const double k12 = 3e-3;
  const double k20 = 1e-3;
  for (const Point& p : {Point{short_12_bit(test::linear_gyro(k12, RampReset::kBipolar)), 1.3 * kTwoPi * k12},
                         Point{short_12_bit(test::linear_gyro(k12, RampReset::kWrap)), 0.2 * kTwoPi * k12},
                         Point{long_20_bit(test::linear_gyro(k20, RampReset::kCentered)), -1.5 * kPi * k20},
                         Point{long_20_bit(test::linear_gyro(k20, RampReset::kBipolar)), -4.0 * kTwoPi * k20}}) {
    const Quadrature q = integrate(p.c, p.phi);
    ASSERT_LT(q.periods_in_tau, kInf);
    const double t = q.periods_in_tau;
    PhaseEngine e = engine_at(p.c, p.phi);
    e.advance(static_cast<std::int64_t>(2.0 * t));
    const std::int64_t r0 = e.total_resets();
    const double window = 25.0 * t;
    e.advance(static_cast<std::int64_t>(window));
    const double resets = static_cast<double>(e.total_resets() - r0);
    const double k = p.c.crosstalk.k;
    const double eps = 2.0 * k / p.c.loop.gain + k * kTwoPi / std::ldexp(1.0, p.c.loop.ramp_bits) / std::abs(p.phi);
    EXPECT_NEAR(resets, window / t, 1.0 + eps * window / t) << p.c.loop.ramp_bits << " bits, phi " << p.phi;
  }
}

}  // namespace
}  // namespace foglab
