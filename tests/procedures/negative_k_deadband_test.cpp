// The dead-band procedure on a k < 0 loop (loop/lock_theory.hpp): the band against the closed forms of a wrap
// [0, 2 pi m] and a centered [-pi m, pi m] ramp (m = -k), the exit curve of the swept model against the closed form,
// and what no longer applies (the plateau's k).
//
// Tolerances, as tests/procedures/deadband_procedure_test.cpp: the swept model is the slow-time limit of the
// engine's discrete loop (relative O(m / K): 2 m / K of the half width) and blocks resolve the exit reset to one
// block (S T_b). A k < 0 fit reads the entry-side edge from the exit alone (no decay into lock: the lock starts at the
// first wrap past the edge): the exit's edge minus the span 2h. The engine's discrete loop chatters up to about
// 2 pi m / K from the wrap (the register's swing over its settling time 1 / K), so its escape starts that far out and
// the exit comes early by up to (m / K) 2h, which the fit shares between the bias and the span; the entry edge takes
// both, each up to the exit's tolerance on the span of twice the half width: four times the exit's tolerance.
#include <cmath>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/procedures/swept_loop_model.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

GyroConfig negative_gyro(double k, RampReset reset) {
  GyroConfig c = test::linear_gyro(k, reset, 15);
  c.loop.output_rate_hz = 4000.0;
  return c;
}

// The default sweep over +-2.5 half widths in `periods` tau/|k|, rising or falling.
DeadbandOptions sweep_of(const GyroConfig& c, double periods, bool rising) {
  DeadbandOptions o;
  o.method = DeadbandMethod::kInjected;
  o = with_defaults(c, o);
  o.sweep_rate_rad_per_s2 = std::abs(o.to_rad_per_s - o.from_rad_per_s) / (periods * derive(c).tau_s / std::abs(c.crosstalk.k));
  if (!rising) std::swap(o.from_rad_per_s, o.to_rad_per_s);
  return o;
}

struct Point {
  double k;
  RampReset reset;
  double periods;
  bool rising;
};

TEST(NegativeKDeadband, FitFindsTheClosedFormBand) {
  for (const Point& p : {Point{-1e-4, RampReset::kWrap, 60.0, true}, Point{-1e-4, RampReset::kWrap, 120.0, false},
                         Point{-3e-4, RampReset::kWrap, 60.0, true}, Point{-1e-4, RampReset::kCentered, 60.0, true},
                         Point{-2e-4, RampReset::kCentered, 90.0, false}}) {
    const GyroConfig c = negative_gyro(p.k, p.reset);
    const DeadbandOptions o = sweep_of(c, p.periods, p.rising);
    SCOPED_TRACE(testing::Message() << "k " << p.k << " reset " << static_cast<int>(p.reset) << " rising " << p.rising);
    const DeadbandResult r = run_deadband(c, o);
    const auto band = lock_interval_rate_rad_per_s(c);
    ASSERT_TRUE(band.has_value());
    ASSERT_TRUE(r.fit_ok) << r.fit_failure;
    EXPECT_EQ(r.source, BandSource::kFit);
    const double m = -p.k;
    const double half = 0.5 * (band->upper_rad - band->lower_rad);
    const double exit_tol = 2.0 * m / c.loop.gain * half + o.sweep_rate_rad_per_s2 * r.record.block_s;
    const double lower_tol = p.rising ? 4.0 * exit_tol : exit_tol;
    const double upper_tol = p.rising ? exit_tol : 4.0 * exit_tol;
    EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, lower_tol);
    EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, upper_tol);
    // k keeps its sign; T = tau / |k| is positive.
    EXPECT_LT(r.k_estimate, 0.0);
    // |k| is the span's: relative error up to the entry edge's over the width 2h.
    const double k_rel = 4.0 * exit_tol / (2.0 * half);
    EXPECT_NEAR(r.k_estimate, p.k, k_rel * m);
    EXPECT_NEAR(r.time_constant_s, derive(c).tau_s / m, 1.1 * k_rel * derive(c).tau_s / m);
    // No plateau: the lock chatters at the wrap with zero output, so there is no k from it.
    EXPECT_FALSE(r.k_plateau.has_value());
    EXPECT_LT(std::abs(r.raw.plateau_rad_per_s), 1e-3 * half);
  }
}

// The swept model's steady state outside a k < 0 wrap band, phi_s > 2 pi m, against the closed form
// 2 pi m / ln(phi_s / (phi_s - 2 pi m)) (and phi_s < 0: -2 pi m / ln(1 + 2 pi m / |phi_s|)); inside, zero. The mean
// over many reset periods of a constant input: one period's worth of partial cycle over the window, relative.
TEST(NegativeKDeadband, SweptModelMatchesTheWrapExitCurve) {
  const double m = 2e-4;
  const GyroConfig c = negative_gyro(-m, RampReset::kWrap);
  const DerivedQuantities d = derive(c);
  const SweptLoopModel model(c);
  for (const double x : {-3.0, -0.5, 0.3, 0.7, 1.05, 1.5, 4.0}) {  // phi_s in units of 2 pi m
    const double phi = x * kTwoPi * m;
    const double expected = x > 1.0 ? kTwoPi * m / std::log(phi / (phi - kTwoPi * m))
                          : x < 0.0 ? -kTwoPi * m / std::log(1.0 + kTwoPi * m / std::abs(phi)) : 0.0;
    const double period = x > 1.0 || x < 0.0 ? kTwoPi * d.tau_s / std::abs(expected) : d.tau_s / m;
    SweepRecord rec;
    rec.block_s = period / 50.0;
    const std::size_t n = 50 * 200;
    for (std::size_t i = 0; i < n; ++i) {
      rec.time_s.push_back((static_cast<double>(i) + 0.5) * rec.block_s);
      rec.input_rad_per_s.push_back(phi / d.sagnac_scale_s);
      rec.output_rad_per_s.push_back(0.0);
      rec.resets.push_back(0);
    }
    const std::vector<double> y = model.predict(rec, {-m, 0.0, 1.0});
    double mean = 0.0;
    for (std::size_t i = n / 2; i < n; ++i) mean += y[i];
    mean *= d.sagnac_scale_s / static_cast<double>(n - n / 2);
    SCOPED_TRACE(x);
    // One partial period in the 100 averaged, and RK4's error (steps of T / 40: far below).
    EXPECT_NEAR(mean, expected, 0.01 * std::abs(phi) + 1e-9);
  }
}

}  // namespace
}  // namespace foglab
