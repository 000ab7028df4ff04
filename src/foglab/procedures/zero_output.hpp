// Model-free reading of the locked interval from a recorded sweep (PHYSICS.md section 5, "Locked output under a
// swept input"). While locked the ramp tracks R* = -phi_s / k and never resets (white noise does not unlock it), so
// the output does not follow the input: it sits on the plateau +(tau / k) dOmega/dt. Outside lock it follows the
// input. Where the record counts resets, the locked core is the longest run of blocks without one. Otherwise the
// criterion is the local slope of the output against time: a window of w blocks is locked when |slope| < slope_fraction |dOmega_in/dt|, with w
// chosen so that the slope's standard error, sigma_y sqrt(12 / (w (w^2 - 1))) / block, stays below a tenth of the
// sweep rate (sigma_y from the block-to-block differences, robustly). The locked interval is the longest run of
// locked windows; its input rates bound it. The plateau (median output over the run's central half) gives
// k = tau (dOmega/dt) / Omega_plateau, independent of the band's width.
#pragma once

#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

struct ZeroOutputReading {
  bool found = false;
  double lower_rad_per_s = 0.0;   // input rate at the run's ends (the smaller)
  double upper_rad_per_s = 0.0;
  double start_s = 0.0;           // time the run begins and ends
  double end_s = 0.0;
  double plateau_rad_per_s = 0.0;
  double sweep_rate_rad_per_s2 = 0.0;  // dOmega_in / dt over the record
  double noise_rad_per_s = 0.0;        // sigma_y, per block
  int window_blocks = 0;
  // The core the reading grew from: blocks [core_first, core_last), bounded by resets when from_resets.
  std::size_t core_first = 0;
  std::size_t core_last = 0;
  bool from_resets = false;
};

ZeroOutputReading read_zero_output(const SweepRecord& record, double slope_fraction = 0.5);

// k from the plateau: tau (dOmega/dt) / Omega_plateau (0 when the plateau is not of the sweep's sign).
double k_from_plateau(const ZeroOutputReading& reading, double tau_s);

}  // namespace foglab
