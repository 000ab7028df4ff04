// The scale-factor error eps of a recorded sweep from its linear part outside the band (PHYSICS.md section 5): in
// rate units the swept loop is du/dt = -(Omega_in + u) / T with output = (1 + eps)(Omega_in + u), u reset by the
// span h (h = 2 pi k / K_s: bipolar u in (-h, h) back to 0 at the ends, centered [-h/2, h/2), wrap [0, h) or (-h, 0]).
// Unlocked at a constant Omega_in = W the output is a sawtooth of period P, whose mean over whole periods is
//   m(W) = sgn(W) h T / P:  bipolar P = T ln(|W| / (|W| - h)); centered P = T ln((|W| + h/2) / (|W| - h/2));
//   wrap W > 0: P = T ln((W + h) / W), W < -h: P = T ln(|W| / (|W| - h))
// (T cancels: m depends on W and h only; m(W) -> W -+ h/2 far from a bipolar band). For k < 0 (a lock across the
// wrap, loop/lock_theory.hpp) the wrap is mirrored, band [0, h): m(W) = -m_{k>0}(-W); centered is unchanged. Each stretch of the log from one
// reset to the next is one whole period: its mean output y_j against m at its mean Omega_in W_j (applied + bias) is
//   y_j = (1 + eps) m(W_j),   1 + eps = sum y_j m_j / sum m_j^2,   sd(eps)^2 = s^2 / sum m_j^2
// with s^2 the residual variance over n - 1 (the periods' own scatter: noise, and the +-1 sample at each end of a
// period). Only periods at least half a half-width outside the band enter (nearer, the period is long and the sweep
// changes W within it); at least 4 are needed, else no estimate. Without resets the same with stretches of
// kChunkPeriods periods of record blocks (a partial period at the end then adds to the scatter).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "foglab/analysis/sweep_log.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

// m(W) above for span h and k's sign; nullopt inside the band (no reset ever: locked).
std::optional<double> sawtooth_mean_rad_per_s(double omega_in_rad_per_s, double span_rad_per_s, RampReset arch,
                                              int k_sign = 1);

// The band's centre in Omega_in for this half width: -half on a wrap (k > 0, band (-h, 0]), +half (k < 0, [0, h)),
// 0 on the others. A band read at centre C of the applied rate has the loop's bias C_in - C.
double band_center_in_loop_rad_per_s(double band_half_width_rad_per_s, RampReset arch, int k_sign);

struct ScaleFactorFit {
  double error = 0.0;  // eps
  double error_sd = 0.0;
  std::size_t periods = 0;  // stretches used
};

// reset_samples: the samples of the log whose period holds a reset, in order (empty: use the record's blocks).
// band_half_width and bias: the band's fit (Omega_in = applied + bias); nullopt when too few stretches.
std::optional<ScaleFactorFit> fit_scale_factor(const SweepLog& log, const std::vector<std::size_t>& reset_samples,
                                               const SweepRecord& record, double band_half_width_rad_per_s,
                                               double bias_rad_per_s, double time_constant_s, RampReset arch,
                                               int k_sign = 1);

}  // namespace foglab
