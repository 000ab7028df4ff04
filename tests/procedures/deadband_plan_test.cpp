// procedures/deadband_plan.hpp against the closed forms and against runs of the procedure it plans:
//  - the band model: the lock interval's centre and half width, T = tau / k and sigma_R = sigma_phi / sqrt(2 k) with
//    sigma_phi = K_s N / sqrt(tau), for the linear model on each architecture (k_eff = k on all three);
//  - the lag: a noise-free injected sweep at S reads the zero-output edge where the loop leaves lock late by S T;
//    measured at the plan's rate and at ten times it on two gyros (upward sweeps: the upper edge), the raw upper
//    edge's shift is S T within a quarter of it and two blocks of the record, and the lag-corrected edge falls back
//    onto the closed form;
//  - the refusals: a turntable cannot reach a band beyond the horizontal earth rate (and the plan says so), and an
//    injected sweep that does not contain the band is refused.
#include "foglab/procedures/deadband_plan.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

TEST(BandModel, IsTheLockIntervalAndTheLoopsTimeConstant) {
  for (const RampReset reset : {RampReset::kBipolar, RampReset::kCentered, RampReset::kWrap}) {
    for (const double k : {1.6e-7, 3e-5, 2e-3}) {
      GyroConfig c = test::linear_gyro(k, reset);
      c.noise.arw_deg_per_sqrt_h = 0.001;
      const DerivedQuantities d = derive(c);
      const auto band = band_model(c);
      ASSERT_TRUE(band);
      const auto interval = lock_interval_rate_rad_per_s(c);
      ASSERT_TRUE(interval);
      EXPECT_NEAR(band->center_rad_per_s, 0.5 * (interval->lower_rad + interval->upper_rad), 1e-12 * interval->upper_rad + 1e-18);
      EXPECT_NEAR(band->half_width_rad_per_s, 0.5 * (interval->upper_rad - interval->lower_rad),
                  1e-12 * band->half_width_rad_per_s);
      EXPECT_NEAR(band->time_constant_s, d.tau_s / k, 1e-9 * d.tau_s / k) << enum_to_name(reset) << " k " << k;
      const double sigma_phi = d.sagnac_scale_s * deg_per_sqrt_h_to_rad_per_sqrt_s(0.001) / std::sqrt(d.tau_s);
      EXPECT_NEAR(band->sigma_r_rad, sigma_phi / std::sqrt(2.0 * k), 1e-9 * band->sigma_r_rad);
    }
  }
  EXPECT_FALSE(band_model(test::paper_gyro()));  // no crosstalk, no band
}

// The raw zero-output edges of a noise-free sweep at `rate_factor` times the plan's rate, less the closed form's.
struct EdgeShift {
  double upper_rad_per_s, lag_rad_per_s, block_resolution_rad_per_s, corrected_upper_rad_per_s;
};
EdgeShift edge_shift(const GyroConfig& c, double rate_factor) {
  const DeadbandPlan plan = plan_deadband(c, 0.02);
  DeadbandOptions o;
  o.sweep_rate_rad_per_s2 = rate_factor * plan.methods[0].sweep_rate_rad_per_s2;
  const DeadbandResult r = run_deadband(c, o);
  EXPECT_TRUE(r.raw.found);
  EXPECT_GT(r.raw.sweep_rate_rad_per_s2, 0.0);
  const double upper = *r.theory_upper_rad_per_s;
  return {r.raw.upper_rad_per_s - upper, r.lag_rad_per_s, r.raw.sweep_rate_rad_per_s2 * r.record.block_s,
          r.raw.upper_rad_per_s - r.lag_rad_per_s - upper};
}

TEST(DeadbandPlan, TheZeroOutputReadingLagsBySweepRateTimesTauOverK) {
  // Fast loops (tau/k of 0.07 s and 0.7 s) so that 250 time constants are a short run.
  GyroConfig a = test::linear_gyro(1.5e-4, RampReset::kBipolar);
  a.loop.output_rate_hz = 2000.0;
  GyroConfig b = test::linear_gyro(1.5e-5, RampReset::kCentered, 16);
  b.loop.output_rate_hz = 500.0;
  for (const GyroConfig& c : {a, b}) {
    const DeadbandPlan plan = plan_deadband(c, 0.02);
    const double h = plan.band.half_width_rad_per_s;
    EXPECT_NEAR(plan.methods[0].lag_rad_per_s, 0.02 * h, 1e-9 * h);  // noise-free: the lag bound decides
    for (const double factor : {1.0, 10.0}) {
      const EdgeShift s = edge_shift(c, factor);
      EXPECT_NEAR(s.lag_rad_per_s, factor * 0.02 * h, 0.02 * factor * 0.02 * h);
      // Upward sweep: the exit (upper) edge late, i.e. high, by the lag.
      const double tol = 0.25 * s.lag_rad_per_s + 2.0 * s.block_resolution_rad_per_s;
      EXPECT_NEAR(s.upper_rad_per_s, s.lag_rad_per_s, tol) << "factor " << factor;
      EXPECT_NEAR(s.corrected_upper_rad_per_s, 0.0, tol) << "factor " << factor;
    }
  }
}

TEST(DeadbandPlan, ATurntableCannotReachABandBeyondTheHorizontalEarthRate) {
  // 500 m, 12-bit ramp, k = 3e-4: the band is about +-1200 deg/h, a hundred times the horizontal earth rate.
  GyroConfig c = test::linear_gyro(3e-4, RampReset::kBipolar, 12);
  c.optics.coil_length_m = 500.0;
  const DeadbandPlan plan = plan_deadband(c, 0.02);
  EXPECT_GT(rad_per_s_to_deg_per_h(plan.band.half_width_rad_per_s), 100.0);
  EXPECT_FALSE(plan.methods[2].possible);
  EXPECT_NE(plan.methods[2].reason.find("horizontal earth rate"), std::string::npos) << plan.methods[2].reason;
  DeadbandOptions o;
  o.method = DeadbandMethod::kTurntable;
  o.table_rate_deg_per_s = 1.0;
  try {
    (void)run_deadband(c, o);
    FAIL() << "the turntable ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("use --method injected"), std::string::npos) << e.what();
  }
  // The paper's gyro on its table is reachable, and a too narrow span is refused with its remedy.
  GyroConfig p = test::linear_gyro(1.6e-7, RampReset::kBipolar, 15);
  EXPECT_TRUE(plan_deadband(p, 0.02).methods[2].possible);
  o.table_rate_deg_per_s = 0.01;
  o.span_deg = 0.1;
  EXPECT_THROW((void)run_deadband(p, o), InputError);
}

TEST(DeadbandPlan, AnInjectedSweepMustContainTheBand) {
  const GyroConfig c = test::linear_gyro(1.5e-4, RampReset::kBipolar);
  const double h = plan_deadband(c, 0.02).band.half_width_rad_per_s;
  DeadbandOptions o;
  o.from_rad_per_s = -0.5 * h;  // the sweep ends inside the band
  o.to_rad_per_s = 3.0 * h;
  o.sweep_rate_rad_per_s2 = h / 10.0;
  try {
    (void)run_deadband(c, o);
    FAIL() << "the sweep ran";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--from/--to: ", 0), 0u) << e.what();
  }
}

TEST(DeadbandPlan, PrecisionTakesPercentOrFraction) {
  EXPECT_DOUBLE_EQ(parse_precision("2%"), 0.02);
  EXPECT_DOUBLE_EQ(parse_precision("0.05"), 0.05);
  for (const char* bad : {"", "%", "2 %", "two", "0x1p-3", "nan%", "1e999"}) {
    EXPECT_THROW((void)parse_precision(bad), InputError) << bad;
  }
  EXPECT_THROW((void)plan_deadband(test::linear_gyro(1e-5, RampReset::kBipolar), 0.6), InputError);
  EXPECT_THROW((void)plan_deadband(test::paper_gyro(), 0.02), InputError);
}

}  // namespace
}  // namespace foglab
