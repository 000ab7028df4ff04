#include "foglab/loop/drive_block.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/phase_units.hpp"
#include "foglab/plant/earth_rate.hpp"

namespace foglab {

void check_sagnac_phase(double phi_s_rad) {
  if (!(std::abs(phi_s_rad) <= 16.0 * kPi)) {
    throw InputError("the input rate's Sagnac phase (" + std::to_string(phi_s_rad) +
                     " rad per transit time) is beyond the phase engine's range of 16 pi");
  }
}

DriveInput drive_input(const GyroConfig& c, const DerivedQuantities& d, bool include_earth_rate) {
  DriveInput in{d.tau_s, d.sagnac_scale_s, 0.0, 0.0};
  if (include_earth_rate) {
    in.earth_rate_rad_per_s =
        earth_rate_input_rad_per_s(c.site.latitude_deg, c.mount.axis_azimuth_deg, c.mount.axis_elevation_deg);
  }
  const double arw_rad_per_sqrt_s = deg_per_sqrt_h_to_rad_per_sqrt_s(c.noise.arw_deg_per_sqrt_h);
  in.noise_sigma_units = arw_rad_per_sqrt_s * d.sagnac_scale_s / std::sqrt(d.tau_s) * kUnitsPerRad;
  return in;
}

double fill_drive_block(const RateSource& source, const DriveInput& in, double t0_s, GaussianStream& noise,
                        std::span<double> rate, std::span<double> noise_scratch, std::span<std::int64_t> drive) {
  const double ks_units = in.sagnac_scale_s * kUnitsPerRad;
  source.sample(t0_s, in.tau_s, rate);
  double input_sum = 0.0;
  double max_abs = 0.0;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    const double omega = rate[i] + in.earth_rate_rad_per_s;
    rate[i] = omega;
    input_sum += omega;
    max_abs = std::max(max_abs, std::abs(omega));
    drive[i] = std::llrint(omega * ks_units);
  }
  check_sagnac_phase(max_abs * in.sagnac_scale_s);
  if (in.noise_sigma_units > 0.0) {
    noise.fill(noise_scratch, in.noise_sigma_units);
    for (std::size_t i = 0; i < rate.size(); ++i) drive[i] += std::llrint(noise_scratch[i]);
  }
  return input_sum;
}

}  // namespace foglab
