// The sine crosstalk e(R) = A sin(R + theta) read by a linear regression of the output on the ramp that the output
// itself implies (PHYSICS.md sections 3 and 5; docs/self-test.md "The bipolar sine under noise").
//
// The output is the net ramp travel (loop/output_period.hpp: Omega_out = -(sum of s) / (M K_s)), so over a block of
// N = T_b / tau transit times the record gives the unwrapped ramp at every block boundary, up to its start R_0:
//   R_{i+1} = R_i - K_s y_i N.
// The loop's integrator holds the mean error of a block at zero (s_{n+1} - s_n = -K d_n, so sum d_n = -(s_end -
// s_start) / K, bounded), and d_n = phi_n + s_n + e(R_n) + w_n: the block's mean output is
//   y_i - Omega_in,i = b + (A / K_s) <sin(R_n + theta)>_i + eps_i,   eps_i = <w_n>_i / K_s,
// w the white phase noise per transit time (var eps = sigma_phi^2 / (N K_s^2), white across blocks) and b a rate
// bias. With A sin(R + theta) = A cos(theta') sin R + A sin(theta') cos R (theta' absorbing the unknown R_0) it is
// linear in (b, alpha, beta), and the lock rule |phi_s| < A gives the band: half width A / K_s = hypot(alpha, beta),
// centre -b. No lock dynamics enter: the 2 pi slips between the bipolar range's two lock points, and the random exits
// from lock, which a fit of the expected output to one record reads wrongly, are only more ramp travel here; the
// resets do not enter either (e has period 2 pi).
//
// Regressors: the means of sin R and cos R along the straight path from R_i to R_{i+1},
//   x_s = (cos R_i - cos R_{i+1}) / dR,   x_c = (sin R_{i+1} - sin R_i) / dR
// and the time mean differs from that path mean where the ramp's speed v = -(phi + e(R)) / tau varies along the block:
// to first order in v' = -e'(R) / tau, <f>_t = <f>_R - (v' / v_mean) cov_R(R, f), which adds to the model the speed
// correction (T_b / (12 tau K_s)) e'(m)^2 dR, e'(m) = K_s (alpha cos m - beta sin m) at the block's mid-ramp m
// (a few per cent of the model where the ramp cycles at T_b = tau / (2 A), odd in dR: without it the fit's
// residuals run +-2.5 % of h at the ends of the sweep). Blocks longer than kMaxBlockToLockTime lock time constants
// tau / A are refused (ok = false): the path within them is not known. R_{i+1} holds the block's own noise
// (dR_{i+1} / d eps_i = -N K_s), so E[x_i eps_i] = -(dx_i / dR_{i+1}) N K_s var(eps): least squares would read A
// low by about sigma_R^2 <cos(R + theta)> / var(x) of it (0.1 % at sigma_R = 0.04 rad). The normal equations are
// corrected by that expectation (a corrected score: X^T (z - X p) + N K_s var(eps) sum_i dx_i / dR_{i+1} = 0),
// var(eps) from the residuals; the correction's and the score's terms make p a fixed point, found by iteration.
// Covariance: the sandwich (X^T X)^-1 B (X^T X)^-1 with B the Newey-West long-run covariance of the corrected scores
// (Bartlett weights up to a lag of two lock time constants tau / A, at least 5 blocks): the path's approximation error
// is correlated along the ramp's travel.
#pragma once

#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

// The longest block, in lock time constants tau / A, that the regression reads (at 1.04 the speed correction leaves
// -0.2 % of A, at 0.52 -0.04 %: docs/self-test.md).
inline constexpr double kMaxBlockToLockTime = 0.75;

struct RampRegression {
  // false: fewer than 8 blocks, a singular design (the ramp never moved), or blocks longer than
  // kMaxBlockToLockTime tau / A
  bool ok = false;
  double amplitude_rad = 0.0;  // A
  double amplitude_sd_rad = 0.0;
  double bias_rad_per_s = 0.0;  // b
  double bias_sd_rad_per_s = 0.0;
  double amplitude_bias_cov_rad2_per_s = 0.0;  // cov(A, b)
  double phase_rad = 0.0;                      // theta', relative to the record's first ramp value
  double residual_rms_rad_per_s = 0.0;
  // The ramp's diffusion constant the residuals show, D = sigma_phi^2 / (2 tau), sigma_phi^2 = N K_s^2 var(eps).
  double diffusion_rad2_per_s = 0.0;
};

// The regression over every block of the record; sagnac_scale_s = K_s and tau_s those of the gyro that made it.
RampRegression fit_ramp_regression(const SweepRecord& record, double sagnac_scale_s, double tau_s);

}  // namespace foglab
