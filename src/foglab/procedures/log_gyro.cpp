#include "foglab/procedures/log_gyro.hpp"

#include <cmath>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/ramp.hpp"

namespace foglab {

GyroConfig log_gyro(RampReset architecture, double half_width, double time_constant, int k_sign) {
  GyroConfig c;
  c.name = "stand-in gyro of the log";
  c.loop.ramp_reset = architecture;
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.source = CrosstalkSource::kFeedback;
  c.noise.arw_deg_per_sqrt_h = 0.0;
  c.mount.axis_azimuth_deg = 90.0;  // level, pointing east: no earth rate
  c.mount.axis_elevation_deg = 0.0;
  const DerivedQuantities d = derive(c);
  c.crosstalk.k = (k_sign < 0 ? -1.0 : 1.0) * d.tau_s / time_constant;
  const double ks = std::abs(c.crosstalk.k) * ramp_range_rad(architecture) / (2.0 * half_width);
  c.optics.coil_diameter_m = ks * c.optics.wavelength_nm * 1e-9 * kSpeedOfLight_m_per_s / (kTwoPi * c.optics.coil_length_m);
  return c;
}

}  // namespace foglab
