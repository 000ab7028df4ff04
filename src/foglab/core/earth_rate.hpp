// Earth-rate input about a sensitive axis (SPEC.md [site], [mount]):
//   Omega_in = Omega_e (cos(lat) cos(el) cos(az) + sin(lat) sin(el))
// with az the axis azimuth from north toward east and el its elevation above the horizon. A level axis pointing
// east (az = 90 deg, el = 0) sees no earth rate; pointing north it sees the horizontal component Omega_e cos(lat).
#pragma once

#include <cmath>

#include "foglab/core/constants.hpp"

namespace foglab {

// cos and sin of an angle in degrees, exact at multiples of 90 deg (so an axis pointing east sees exactly 0).
inline double cos_deg(double x_deg) {
  const double r = std::fmod(std::abs(x_deg), 360.0);
  if (r == 90.0 || r == 270.0) return 0.0;
  return std::cos(x_deg * kRadPerDeg);
}
inline double sin_deg(double x_deg) { return cos_deg(x_deg - 90.0); }

inline double earth_rate_input_rad_per_s(double latitude_deg, double azimuth_deg, double elevation_deg) {
  return kEarthRate_rad_per_s * (cos_deg(latitude_deg) * cos_deg(elevation_deg) * cos_deg(azimuth_deg) +
                                 sin_deg(latitude_deg) * sin_deg(elevation_deg));
}

inline double earth_rate_horizontal_rad_per_s(double latitude_deg) {
  return kEarthRate_rad_per_s * cos_deg(latitude_deg);
}

}  // namespace foglab
