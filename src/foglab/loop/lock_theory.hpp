// Closed forms of the phase-domain loop (PHYSICS.md section 5), in the slow-time (continuous) limit
//   tau dR/dt + phi_s + e(R) = 0.
//
// Lock rule: the loop locks iff -phi_s lies inside [min e, max e] over the ramp range the architecture allows
// (for e increasing through the lock point; the linear model needs k >= 0, which the config enforces).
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
// Other models (table) are integrated numerically over the DAC codes. Inside lock the measured phase is 0.
#pragma once

#include <optional>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

struct PhaseInterval {
  double lower_rad = 0.0;
  double upper_rad = 0.0;
};

// The Sagnac-phase interval in which the loop locks; nullopt when it never locks (no crosstalk) or when e(R) has no
// phase-domain form (circuit: see `characterize`).
std::optional<PhaseInterval> lock_interval_phase(const GyroConfig& config);

// The input-rate interval (rad/s) of the same, phi_s = K_s Omega.
std::optional<PhaseInterval> lock_interval_rate_rad_per_s(const GyroConfig& config);

// Steady-state mean measured Sagnac phase at a constant true Sagnac phase phi_s (0 inside the lock interval).
double measured_phase_rad(const GyroConfig& config, double phi_s_rad);

// Reset period T (s) at a constant phi_s outside lock; +infinity inside.
double reset_period_s(const GyroConfig& config, double phi_s_rad);

}  // namespace foglab
