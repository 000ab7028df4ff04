// Derived quantities of a gyro configuration (PHYSICS.md section 2):
//   tau = n_g L / c                      transit time
//   f_p = 1 / (2 tau)                    eigen (proper) frequency
//   K_s = 2 pi L D / (lambda c)          Sagnac scale, phi_s = K_s Omega
//   LSB = 2 pi / 2^N                     DAC phase step
//   Omega_LSB = LSB / K_s = lambda c / (L D 2^N)   the rate whose Sagnac phase one DAC LSB per tau balances
//                                                  (the paper's eq. 7; 11.08 deg/h for the paper's gyro)
//   f_reset = K_s Omega / (2 pi tau)             ramp resets per second at rate Omega
//   sigma_w = N K_s / sqrt(tau)                  white phase noise per transit time of an ARW N (rad/sqrt(s))
#pragma once

#include <cstdint>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

struct DerivedQuantities {
  double tau_s = 0.0;
  double eigen_frequency_hz = 0.0;
  double sagnac_scale_s = 0.0;
  double lsb_phase_rad = 0.0;
  double lsb_rate_rad_per_s = 0.0;
  double lsb_rate_deg_per_h = 0.0;
  double lsb_per_tau_per_deg_per_h = 0.0;       // DAC LSB per tau at 1 deg/h
  double reset_frequency_hz_per_deg_per_h = 0.0;  // ramp resets per second at 1 deg/h
  double earth_rate_horizontal_deg_per_h = 0.0;
  double earth_rate_input_rad_per_s = 0.0;       // earth-rate component about the mounted axis (core/earth_rate.hpp)
  double earth_rate_input_deg_per_h = 0.0;       // the same in deg/h
  double max_rate_deg_per_s = 0.0;               // |phi_s| = pi: the unambiguous range of the closed loop
  double phase_noise_rad_per_tau = 0.0;          // sigma_w of [noise]
  std::int64_t steps_per_output = 0;             // transit times per output sample
  double output_period_s = 0.0;                  // steps_per_output * tau
};

DerivedQuantities derive(const GyroConfig& config);

// The white phase noise per transit time above which the loop's error leaves the interferometer's unambiguous
// (-pi, pi) too often to model: 8 sigma_w <= pi, P(|w| > pi) = 1.2e-15 per transit time (below 1e-5 over 24 h of
// gyro time at 1e5 transit times per second). validate_config refuses [noise] beyond it.
inline constexpr double kNoiseSigmaMargin = 8.0;
inline constexpr double kMaxPhaseNoiseRadPerTau = 3.141592653589793 / kNoiseSigmaMargin;

}  // namespace foglab
