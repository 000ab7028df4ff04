// What a dead-band suppression method buys and costs, measured by the injected self-test (PHYSICS.md sections 8 and
// 9; the methods in loop/suppression.hpp) on the phase engine, or on the sample engine for random-walk modulation.
//
// The unsuppressed gyro's band (centre c, half width h: the closed form, or for circuit crosstalk the lock rule on
// the sample engine's open-loop e(R), loop/characterize.hpp) only places the test levels; every figure is
// read from the gyro's output. The injector holds each level Omega_j = c + f_j h (the gyro otherwise at rest, its
// earth-rate component included in the input) on a fresh engine with the same seed, so the methods' random draws are
// common to all levels (common random numbers: level-to-level differences carry no jump or dither noise of their
// own). After `settle` the mean output over `dwell` is read from the integrated feedback (between the first and the
// last reset in the dwell when it holds two, so that whole sawtooth cycles are averaged). With T = tau / k_eff
// (k_eff = peak-to-peak e over the ramp range; tau/k for the linear model) both default to 5 T: the unsuppressed
// loop's decay toward lock leaves e^-5 of the initial offset.
//
//  - in-band gain g_j = (out_j - out_c) / (Omega_j - c) at the levels inside the former band (|f| < 1);
//  - residual dead band half width = h max_j |1 - g_j|: the half width of the dead band that would lose the same
//    fraction of the input at the worst in-band level (h for a locked gyro, 0 for a perfect one);
//  - scale-factor error (ppm) at the levels outside the band (|f| > 1): (out_j - out_c) / (Omega_j - c) - 1;
//  - noise: the overlapping Allan deviation at 1 s of the output at the largest in-band level (not the centre,
//    where a method may sit still: zero-mean-2pi at R = 0 draws x - 2 pi with P = 0), over a dwell of at least
//    `noise_duration`, from samples at `response_rate`; ARW = ADEV(1 s) x sqrt(1 s);
//  - bandwidth, as the residual's time constant: each level run starts from the centre's state (R = 0), a step of
//    the input at t = 0. r(t) = (out_j(t) - out_c(t)) / (Omega_j - c) at the largest in-band level is the
//    normalised step response (common random numbers again), averaged over groups of output samples that span at
//    least 50 injector steps; the settling time is the first t (a group's centre) at which
//    |r - g| <= |r(first group) - g| / e. For a locked gyro it is about tau/k (the response decays to g = 0); a
//    method that settles within the first group (|r(first group) - g| within 3 scatters of the groups over the
//    second half of the settle record) reports that group's centre, an upper bound.
#pragma once

#include <string>
#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/loop/characterize.hpp"

namespace foglab {

struct SuppressionEvalOptions {
  std::vector<double> inner_fractions{-0.9, -0.5, 0.5, 0.9};  // |f| < 1
  std::vector<double> outer_fractions{-5.0, -2.0, 2.0, 5.0};  // |f| > 1
  double settle_s = 0.0;           // 0: 5 T
  double dwell_s = 0.0;            // 0: 5 T
  double noise_duration_s = 100.0; // at the largest in-band level, at least the dwell
  double response_rate_hz = 1000.0;
  EngineKind engine = EngineKind::kPhase;
};

struct LevelReading {
  double fraction = 0.0;           // f
  double input_rad_per_s = 0.0;    // Omega_j (true + injected)
  double output_rad_per_s = 0.0;   // mean output
  double gain = 0.0;               // (out_j - out_c) / (Omega_j - c)
};

struct SuppressionCost {
  SuppressionParams params;
  double centre_input_rad_per_s = 0.0;
  double centre_output_rad_per_s = 0.0;
  std::vector<LevelReading> inner;
  std::vector<LevelReading> outer;
  double residual_half_width_rad_per_s = 0.0;
  double adev_1s_rad_per_s = 0.0;
  double arw_rad_per_sqrt_s = 0.0;
  double settling_time_s = 0.0;
  double gyro_time_s = 0.0;
  // Closed forms beside the measurement where one exists (linear crosstalk): phase jumps' in-band gain
  // (1 - e^-x) / x and ARW (2 pi / sqrt 12)(1 - e^-x) (tau / K_s) / sqrt(T_j); zero-mean-2pi's ARW
  // 2 pi k sqrt(1/6) sqrt(tau) / K_s. NaN when none.
  double gain_theory = 0.0;
  double arw_theory_rad_per_sqrt_s = 0.0;
};

struct SuppressionDesign {
  double centre_rad_per_s = 0.0;      // c
  double half_width_rad_per_s = 0.0;  // h
  double time_constant_s = 0.0;       // T = tau / k_eff
};

// c, h and T of the configured (unsuppressed) crosstalk; InputError when it has no dead band.
SuppressionDesign suppression_design(const GyroConfig& config, EngineKind engine = EngineKind::kPhase);

// Measures the method in config.suppression on options.engine (each engine rejects the methods it does not run).
SuppressionCost evaluate_suppression(const GyroConfig& config, const SuppressionEvalOptions& options);

}  // namespace foglab
