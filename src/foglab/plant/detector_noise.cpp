#include "foglab/plant/detector_noise.hpp"

#include <cmath>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {
constexpr double kElementaryCharge_c = 1.602176634e-19;
constexpr double kBoltzmann_j_per_k = 1.380649e-23;
}  // namespace

double physics_phase_psd_rad2_per_hz(const GyroConfig& c) {
  const SampleParams& s = c.sample;
  if (s.detector_power_w <= 0.0) return 0.0;
  const double photocurrent_a = s.responsivity_a_per_w * s.detector_power_w;
  const double lambda_m = c.optics.wavelength_nm * 1e-9;
  const double delta_nu_hz = kSpeedOfLight_m_per_s * s.spectral_width_nm * 1e-9 / (lambda_m * lambda_m);
  const double shot = 2.0 * kElementaryCharge_c / photocurrent_a;
  const double rin = 1.0 / delta_nu_hz;
  const double thermal = (4.0 * kBoltzmann_j_per_k * s.temperature_k / s.transimpedance_ohm +
                          s.amplifier_noise_a_per_sqrt_hz * s.amplifier_noise_a_per_sqrt_hz) /
                         (photocurrent_a * photocurrent_a);
  return shot + rin + thermal;
}

double arw_phase_psd_rad2_per_hz(const GyroConfig& c, const DerivedQuantities& d, double duty) {
  const double n = deg_per_sqrt_h_to_rad_per_sqrt_s(c.noise.arw_deg_per_sqrt_h) * d.sagnac_scale_s;
  return 2.0 * duty * n * n;
}

double adc_noise_sigma_v(const GyroConfig& c, const DerivedQuantities& d, double duty) {
  const double s_phi = physics_phase_psd_rad2_per_hz(c) + arw_phase_psd_rad2_per_hz(c, d, duty);
  const double f_s = c.sample.samples_per_tau / d.tau_s;
  return c.sample.bias_level_v * std::sqrt(s_phi * f_s / 2.0);
}

}  // namespace foglab
