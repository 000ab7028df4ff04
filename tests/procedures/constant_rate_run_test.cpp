// `simulate` (procedures/constant_rate_run.hpp): the steady-state mean beside the whole-run mean, and `info`'s band
// for a circuit gyro (procedures/gyro_info.hpp, plant/circuit_equivalent.hpp).
//
// Inside the band the ramp travels from 0 to R* = -phi_s / k on entering lock, an exponential with time constant
// tau / k: the whole-run mean reads input x (tau / k) / T (the angle of the entry over the run), the steady state 0
// to exp(-10) of that. Outside it both tend to the closed form, the steady state without the entry's transient.
#include "foglab/procedures/constant_rate_run.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/gyro_info.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

SimulateOptions at_rate(double rate_rad_per_s, double duration_s) {
  SimulateOptions o;
  o.applied_rate_rad_per_s = rate_rad_per_s;
  o.duration_s = duration_s;
  return o;
}

TEST(Simulate, SteadyStateLeavesTheLockEntryTransientOut) {
  // k = 1e-4 bipolar: tau / k = 0.108 s; 30 tau / k of run.
  const GyroConfig c = test::linear_gyro(1e-4, RampReset::kBipolar, 15);
  const DerivedQuantities d = derive(c);
  const double t_k = d.tau_s / 1e-4;
  const double edge = kTwoPi * 1e-4 / d.sagnac_scale_s;
  const double input = 0.5 * edge;
  const SimulateResult r = run_simulate(c, at_rate(input, 30.0 * t_k));
  EXPECT_TRUE(r.locked);
  EXPECT_NEAR(r.transient_time_constant_s, t_k, 1e-12 * t_k);
  EXPECT_NEAR(r.transient_excluded_s, 10.0 * t_k, d.tau_s);
  EXPECT_TRUE(r.steady_state_settled);
  // Whole run: input (tau / k) / T, to the discrete loop's 2 k / K and the integrator's lag (1 / K steps of input).
  const double entry = input * t_k / r.duration_s;
  EXPECT_NEAR(r.mean_rate_rad_per_s, entry, entry * (2.0 * 1e-4 / c.loop.gain) + input * d.tau_s / (c.loop.gain * r.duration_s));
  // Steady state: exp(-10) of the entry's angle over the rest, plus one DAC LSB of ramp dither over the rest.
  const double rest_s = r.duration_s - r.transient_excluded_s;
  const double lsb_rate = d.lsb_phase_rad / (d.sagnac_scale_s * rest_s);
  EXPECT_LT(std::abs(r.steady_state_rate_rad_per_s), std::exp(-10.0) * input * t_k / rest_s + lsb_rate);
  // Outside: the steady state within a reset period's travel (2 pi / K_s over the rest) of the closed form.
  const SimulateResult o = run_simulate(c, at_rate(3.0 * edge, 30.0 * t_k));
  EXPECT_FALSE(o.locked);
  const double theory = measured_phase_rad(c, 3.0 * edge * d.sagnac_scale_s) / d.sagnac_scale_s;
  EXPECT_NEAR(o.steady_state_rate_rad_per_s, theory,
              kTwoPi / (d.sagnac_scale_s * rest_s) + 2.0 * 1e-4 / c.loop.gain * std::abs(theory));
  // A run shorter than 20 T_c leaves only its first half out, and says so.
  const SimulateResult s = run_simulate(c, at_rate(input, 4.0 * t_k));
  EXPECT_FALSE(s.steady_state_settled);
  EXPECT_NEAR(s.transient_excluded_s, 2.0 * t_k, d.tau_s);
}

TEST(Info, CircuitGyroShowsTheBandOfItsLinearEquivalent) {
  // beta V^2 = linear k = -beta Vpi^2 / (2 pi U0) exactly (square modulation, direct coupling).
  GyroConfig c = test::paper_gyro();
  c.crosstalk.model = CrosstalkModel::kCircuit;
  const double k = 1.6e-7;
  c.crosstalk.beta_per_v = -k * kTwoPi * c.sample.bias_level_v / (c.sample.v_pi_v * c.sample.v_pi_v);
  const GyroInfo g = gyro_info(c);
  ASSERT_TRUE(g.circuit_equivalent_k.has_value());
  EXPECT_NEAR(*g.circuit_equivalent_k, k, 1e-12 * k);
  ASSERT_TRUE(g.dead_band_theory_rad_per_s.has_value());
  const auto linear = lock_interval_rate_rad_per_s(test::linear_gyro(k, RampReset::kBipolar, 15));
  EXPECT_NEAR((*g.dead_band_theory_rad_per_s)[0], linear->lower_rad, 1e-12 * linear->upper_rad);
  EXPECT_NEAR((*g.dead_band_theory_rad_per_s)[1], linear->upper_rad, 1e-12 * linear->upper_rad);
  // gamma V (dac_wrap = ramp): the constant e = -gamma Vpi / (4 U0), a bias b / K_s of the reading and a band moved
  // by -b / K_s.
  c.crosstalk.gamma = 1e-6;
  const GyroInfo h = gyro_info(c);
  const double b = -c.crosstalk.gamma * c.sample.v_pi_v / (4.0 * c.sample.bias_level_v);
  const double ks = derive(c).sagnac_scale_s;
  ASSERT_TRUE(h.circuit_bias_rad_per_s.has_value());
  EXPECT_NEAR(*h.circuit_bias_rad_per_s, b / ks, 1e-12 * std::abs(b / ks));
  EXPECT_NEAR((*h.dead_band_theory_rad_per_s)[0], linear->lower_rad - b / ks, 1e-9 * linear->upper_rad);
  // beta > 0 on a bipolar ramp: k < 0, which never locks there.
  c.crosstalk.gamma = 0.0;
  c.crosstalk.beta_per_v = -c.crosstalk.beta_per_v;
  const GyroInfo n = gyro_info(c);
  EXPECT_FALSE(n.dead_band_theory_rad_per_s.has_value());
  EXPECT_NE(n.dead_band_theory_note.find("never locks"), std::string::npos);
}

}  // namespace
}  // namespace foglab
