// The injected self-test of suppression methods (procedures/suppression_evaluation.hpp) on the paper's gyro
// (k = 1.6e-7, tau/k = 67 s, bipolar, 15-bit ramp; closed-form band +-0.0581 deg/h).
//
// Unsuppressed, each in-band level is read after settling 3 T and averaged over the next 3 T: the output still
// decays as e^{-t/T} toward lock, so the in-band gain is (e^-3 - e^-6) / 3 = 0.0158 at most and the residual half
// width h (1 - g) lies within 2 % of h. With phase jumps every 1 ms (x = k T_j / tau = 1.5e-5) the closed form's
// in-band gain is 1 - x / 2 to 1e-10: what remains is the 15-bit DAC's quantisation of each interval's travel (a few
// 1e-3 of h, `foglab suppression examples/chen2020.toml`), so the band must shrink at least 10x (the issue's
// requirement). Common random numbers make the level differences free of the jumps' own noise.
#include "foglab/procedures/suppression_evaluation.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

GyroConfig paper_gyro() {
  GyroConfig c = test::paper_gyro();
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.k = 1.6e-7;
  return c;
}

SuppressionEvalOptions quick(const SuppressionDesign& d) {
  SuppressionEvalOptions o;
  o.inner_fractions = {0.5, 0.9};
  o.outer_fractions = {};
  o.settle_s = 3.0 * d.time_constant_s;
  o.dwell_s = 3.0 * d.time_constant_s;
  o.noise_duration_s = 4.0;
  o.response_rate_hz = 100.0;
  return o;
}

TEST(SuppressionEvaluation, PhaseJumpsEveryMillisecondShrinkThePapersSelfTestedBandTenfold) {
  GyroConfig c = paper_gyro();
  const SuppressionDesign d = suppression_design(c);
  EXPECT_NEAR(rad_per_s_to_deg_per_h(d.half_width_rad_per_s), 0.0581, 0.0001);
  EXPECT_NEAR(d.time_constant_s, derive(c).tau_s / 1.6e-7, 1e-6 * d.time_constant_s);
  const SuppressionEvalOptions o = quick(d);
  const SuppressionCost none = evaluate_suppression(c, o);
  EXPECT_NEAR(none.residual_half_width_rad_per_s, d.half_width_rad_per_s, 0.02 * d.half_width_rad_per_s);
  c.suppression.method = SuppressionMethod::kPhaseJumps;
  c.suppression.jump_interval_s = 1e-3;
  const SuppressionCost jumps = evaluate_suppression(c, o);
  EXPECT_LE(10.0 * jumps.residual_half_width_rad_per_s, none.residual_half_width_rad_per_s)
      << "residual " << rad_per_s_to_deg_per_h(jumps.residual_half_width_rad_per_s) << " deg/h";
  for (const LevelReading& r : jumps.inner) EXPECT_NEAR(r.gain, 1.0, 0.1) << r.fraction;
}

TEST(SuppressionEvaluation, LockedGyroSettlesWithItsTimeConstant) {
  // Unsuppressed, the in-band step response from the centre's state is r(t) = e^{-t/T}; its final value g is the
  // dwell's mean (e^-3 - e^-6) / 3, so the criterion r - g <= (r(0) - g) / e is met at t = T ln(1 / (g + (1 - g) / e))
  // (0.973 T). Read on groups of output samples spanning M >= 50 injector steps (0.9 h = 0.0047 LSB per tau: 0.12 s
  // on the 10 ms output grid): a group holds M or M + 1 steps, so r carries lumps of 1 / M, which move the first
  // crossing of r_c = g + (1 - g) / e (where dr/dt = -r_c / T) by up to T / (M r_c), plus one group.
  const GyroConfig c = paper_gyro();
  const SuppressionDesign d = suppression_design(c);
  const SuppressionCost none = evaluate_suppression(c, quick(d));
  const double g = (std::exp(-3.0) - std::exp(-6.0)) / 3.0;
  EXPECT_NEAR(none.inner.back().gain, g, 0.01 * g);
  const double expected = d.time_constant_s * std::log(1.0 / (g + (1.0 - g) / std::exp(1.0)));
  const DerivedQuantities der = derive(c);
  const double steps_per_s = 0.9 * d.half_width_rad_per_s / der.lsb_rate_rad_per_s / der.tau_s;
  const double group_s = std::ceil(50.0 / steps_per_s / der.output_period_s) * der.output_period_s;
  const double r_c = g + (1.0 - g) / std::exp(1.0);
  const double tol = d.time_constant_s / (group_s * steps_per_s * r_c) + group_s;
  EXPECT_NEAR(none.settling_time_s, expected, tol);
  EXPECT_LT(tol, 0.06 * d.time_constant_s);
}

TEST(SuppressionEvaluation, RejectsAGyroWithoutDeadBandAndBadLevels) {
  GyroConfig c = test::paper_gyro();
  EXPECT_THROW(suppression_design(c), InputError);
  SuppressionEvalOptions o;
  o.inner_fractions = {1.5};
  EXPECT_THROW(evaluate_suppression(paper_gyro(), o), InputError);
}

}  // namespace
}  // namespace foglab
