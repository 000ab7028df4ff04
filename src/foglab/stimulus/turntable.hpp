// A turntable turning about the local vertical at rate W from azimuth az0, carrying a gyro whose sensitive axis is
// tilted by beta above the horizon (PHYSICS.md section 5, "Paper's experiment"). The axis azimuth is
// az(t) = az0 + W t, so the inertial rate about the axis is
//   Omega(t) = Omega_e (cos(lat) cos(beta) cos(az(t)) + sin(lat) sin(beta)) - W sin(beta)
// (earth rate projected on the axis, plus the table's own rate seen through the tilt: the azimuth grows from north
// toward east, clockwise seen from above, so the table's rate vector points down and an axis tilted up sees -W). Sweeping the axis through
// east (az = 90 deg) the input crosses zero at d Omega / dt = -Omega_e cos(lat) cos(beta) W (rad): the paper's
// 0.001 deg/s table at 39.98 deg sweeps 2.0e-4 (deg/h)/s. The engine runs it with include_earth_rate = false.
#pragma once

#include <cmath>

#include "foglab/core/constants.hpp"
#include "foglab/core/earth_rate.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {

class TurntableRate final : public RateSource {
 public:
  TurntableRate(double latitude_deg, double start_azimuth_deg, double table_rate_deg_per_s, double tilt_deg)
      : latitude_deg_(latitude_deg), az0_deg_(start_azimuth_deg), w_deg_per_s_(table_rate_deg_per_s),
        tilt_deg_(tilt_deg) {}

  double at(double t_s) const {
    return earth_rate_input_rad_per_s(latitude_deg_, az0_deg_ + w_deg_per_s_ * t_s, tilt_deg_) -
           w_deg_per_s_ * kRadPerDeg * sin_deg(tilt_deg_);
  }
  void sample(double t0, double dt, std::span<double> out) const override {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(t0 + static_cast<double>(i) * dt);
  }
  // Over one engine block (2048 transit times, about 20 ms) the input is affine to far better than 1e-12 of itself.
  bool affine(double t0, double dt, double& rate0, double& slope) const override {
    rate0 = at(t0);
    slope = (at(t0 + 2048.0 * dt) - rate0) / 2048.0;
    return true;
  }
  double azimuth_deg(double t_s) const { return az0_deg_ + w_deg_per_s_ * t_s; }

 private:
  double latitude_deg_;
  double az0_deg_;
  double w_deg_per_s_;
  double tilt_deg_;
};

}  // namespace foglab
