#include "foglab/config/derived.hpp"

#include <algorithm>
#include <cmath>

#include "foglab/core/constants.hpp"
#include "foglab/core/earth_rate.hpp"

namespace foglab {

DerivedQuantities derive(const GyroConfig& config) {
  const auto& o = config.optics;
  DerivedQuantities d;
  const double lambda_m = o.wavelength_nm * 1e-9;
  d.tau_s = o.group_index * o.coil_length_m / kSpeedOfLight_m_per_s;
  d.eigen_frequency_hz = 1.0 / (2.0 * d.tau_s);
  d.sagnac_scale_s = kTwoPi * o.coil_length_m * o.coil_diameter_m / (lambda_m * kSpeedOfLight_m_per_s);
  d.lsb_phase_rad = kTwoPi / std::ldexp(1.0, config.loop.ramp_bits);
  d.lsb_rate_rad_per_s = d.lsb_phase_rad / d.sagnac_scale_s;
  d.lsb_rate_deg_per_h = rad_per_s_to_deg_per_h(d.lsb_rate_rad_per_s);
  d.lsb_per_tau_per_deg_per_h = 1.0 / d.lsb_rate_deg_per_h;
  d.reset_frequency_hz_per_deg_per_h = d.sagnac_scale_s * deg_per_h_to_rad_per_s(1.0) / (kTwoPi * d.tau_s);
  d.earth_rate_horizontal_deg_per_h = rad_per_s_to_deg_per_h(earth_rate_horizontal_rad_per_s(config.site.latitude_deg));
  d.earth_rate_input_rad_per_s = earth_rate_input_rad_per_s(config.site.latitude_deg, config.mount.axis_azimuth_deg,
                                                             config.mount.axis_elevation_deg);
  d.earth_rate_input_deg_per_h = rad_per_s_to_deg_per_h(d.earth_rate_input_rad_per_s);
  d.max_rate_deg_per_s = kPi / d.sagnac_scale_s * kDegPerRad;
  d.phase_noise_rad_per_tau =
      deg_per_sqrt_h_to_rad_per_sqrt_s(config.noise.arw_deg_per_sqrt_h) * d.sagnac_scale_s / std::sqrt(d.tau_s);
  d.steps_per_output = std::max<std::int64_t>(1, std::llround(1.0 / (config.loop.output_rate_hz * d.tau_s)));
  d.output_period_s = static_cast<double>(d.steps_per_output) * d.tau_s;
  return d;
}

}  // namespace foglab
