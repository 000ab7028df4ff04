// Closed forms of the phase-domain loop (PHYSICS.md section 5), in the slow-time (continuous) limit
//   tau dR/dt + phi_s + e(R) = 0.
//
// Lock rule: the loop locks iff -phi_s lies inside [min e, max e] over the ramp range the architecture allows
// (k < 0: see below).
//   linear, bipolar   (-2 pi k, 2 pi k)      linear, centered  [-pi k, pi k)      linear, wrap  (-2 pi k, 0]
//   sine              [-A, A]                 table             [-max e, -min e]
// Outside lock the ramp sweeps its whole reset span once per period
//   T = tau * integral over the span of dR / |phi_s + e(R)|
// and the loop measures the Sagnac phase sgn(phi_s) 2 pi tau / T. Closed forms:
//   linear, bipolar:  x = 2 pi k / |phi_s|,  measured = sgn(phi_s) (-2 pi k) / ln(1 - x),  T = (tau/k) ln(1/(1-x))
//   linear, centered: measured = sgn(phi_s) 2 pi k / ln((|phi_s| + pi k) / (|phi_s| - pi k))
//   linear, wrap:     phi_s > 0:        measured = 2 pi k / ln(1 + 2 pi k / phi_s)
//                     phi_s < -2 pi k:  measured = -2 pi k / ln(|phi_s| / (|phi_s| - 2 pi k))
//   sine:             measured = sgn(phi_s) sqrt(phi_s^2 - A^2),  T = 2 pi tau / sqrt(phi_s^2 - A^2)
// Negative k (m = |k|; every beta > 0 circuit board: k = -beta Vpi^2 / (2 pi U0)): the fixed point R* = -phi_s / k
// repels the ramp, so the locked state is the ramp chattering across a wrap where e jumps up, the chatter's mean e
// cancelling phi_s:
//   linear, wrap      [0, 2 pi m]: lock on the positive side, the ramp at the 0 / 2 pi wrap
//   linear, centered  [-pi m, pi m]: the ramp at the +-pi wrap (same band and closed form as k > 0 with m)
//   linear, bipolar   never locks: the reset lands at 0, where e is continuous; for every phi_s != 0 the ramp sweeps
//                     [-2 pi, 0] (phi_s > 0) or [0, 2 pi], measured = sgn(phi_s) 2 pi m / ln(1 + 2 pi m / |phi_s|)
//   linear, wrap      outside: phi_s > 2 pi m: 2 pi m / ln(phi_s / (phi_s - 2 pi m)); phi_s < 0: -2 pi m / ln(1 + 2 pi m / |phi_s|)
// Circuit crosstalk uses its phase-domain equivalent (plant/circuit_equivalent.hpp: beta V^2 as k, gamma V as a
// constant bias b, phi_s -> phi_s + b) where one exists. Other models (table) are integrated numerically over the
// DAC codes. Inside lock the measured phase is 0.
#pragma once

#include <optional>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

struct PhaseInterval {
  double lower_rad = 0.0;
  double upper_rad = 0.0;
};

// The Sagnac-phase interval in which the loop locks; nullopt when it never locks (no crosstalk, negative k on a
// bipolar ramp) or when e(R) has no phase-domain form (circuit without an equivalent: see `characterize`).
std::optional<PhaseInterval> lock_interval_phase(const GyroConfig& config);

// The input-rate interval (rad/s) of the same, phi_s = K_s Omega.
std::optional<PhaseInterval> lock_interval_rate_rad_per_s(const GyroConfig& config);

// Steady-state mean measured Sagnac phase at a constant true Sagnac phase phi_s (0 inside the lock interval).
double measured_phase_rad(const GyroConfig& config, double phi_s_rad);

// Reset period T (s) at a constant phi_s outside lock; +infinity inside.
double reset_period_s(const GyroConfig& config, double phi_s_rad);

}  // namespace foglab
