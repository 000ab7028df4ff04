// The stand-in gyro of a log analysed without its config (procedures/log_analysis.hpp): a gyro whose swept loop has
// the log's band and time constant, for the dead-band procedures' analysis (deadband_procedure.hpp analyze_sweep),
// which reads a loop through its config's tau, K_s, crosstalk shape and ramp architecture.
// In rate units the linear loop is du/dt = -(Omega_in + u) / T with u = k R / K_s reset by the span 2 pi k / K_s
// (PHYSICS.md section 5; procedures/swept_loop_model.hpp): a record determines T = tau / k and the span, not tau, k
// and K_s apart, and the ramp's diffusion that the noise-aware fit estimates, D = sigma_b^2 K_s^2 T_b / (2 tau^2),
// enters as D k^2 / K_s^2 = sigma_b^2 T_b / (2 T^2), the same for every stand-in (and so does the ARW it implies,
// sigma_phi sqrt(tau) / K_s with sigma_phi = sqrt(2 D tau): sigma_b sqrt(T_b)). So the stand-in keeps the default
// optics' tau (group index, coil length) and sets
//   k = +-tau / T,   K_s = |k| (ramp range) / (2 h)   (the linear band's half width is k (ramp range) / (2 K_s))
// through the coil diameter (K_s = 2 pi L D / (lambda c)). Linear crosstalk from the feedback DAC, no noise, no earth
// rate (the log's applied rate is all the input there is).
#pragma once

#include "foglab/config/gyro_config.hpp"

namespace foglab {

// half_width: the band's half width in input rate (rad/s); time_constant: T = tau / |k| (s); both positive.
// k_sign: +1, or -1 for a k < 0 loop (a lock across the wrap: crosstalk_sign.hpp), k = -tau / T.
GyroConfig log_gyro(RampReset architecture, double half_width_rad_per_s, double time_constant_s, int k_sign = 1);

}  // namespace foglab
