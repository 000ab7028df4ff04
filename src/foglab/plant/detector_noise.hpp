// White detection noise at sample level (PHYSICS.md section 6). One-sided phase-noise PSD S_phi (rad^2/Hz):
//   physics:     S_phi = 2 q / (R P) + 1 / Delta_nu + (4 k_B T / R_f + i_n^2) / (R P)^2,
//                Delta_nu = c Delta_lambda / lambda^2
//                (shot, RIN of a broadband source, transimpedance thermal and amplifier noise; P the detector power at
//                 the bias point, R the responsivity)
//   target ARW N (rad/sqrt(s)):  S_phi = 2 duty (N K_s)^2,  i.e.  N = sqrt(S_phi / (2 duty)) / K_s
// with duty the fraction of each slot the demodulator averages. Added per ADC sample before quantisation as Gaussian
// noise of sigma_u = U0 sqrt(S_phi f_s / 2) (f_s the ADC sample rate); the two sources add in power.
#pragma once

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"

namespace foglab {

// S_phi of the physical noise sources, 0 when sample.detector_power_w = 0.
double physics_phase_psd_rad2_per_hz(const GyroConfig& config);
// S_phi that gives the target ARW of [noise].
double arw_phase_psd_rad2_per_hz(const GyroConfig& config, const DerivedQuantities& derived, double duty);
// sigma_u per ADC sample, V, from both.
double adc_noise_sigma_v(const GyroConfig& config, const DerivedQuantities& derived, double duty);

}  // namespace foglab
