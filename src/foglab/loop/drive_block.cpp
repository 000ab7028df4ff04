#include "foglab/loop/drive_block.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/phase_units.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/plant/crosstalk.hpp"

namespace foglab {

double max_input_phase_rad(double max_abs_crosstalk_rad, double noise_sigma_rad) {
  return kPi - max_abs_crosstalk_rad - kNoiseSigmaMargin * noise_sigma_rad;
}

double max_input_phase_rad(const GyroConfig& c) {
  // e(R) over the architecture's ramp range, on a grid finer than any table's nodes matter for an 8-sigma margin.
  constexpr int kPoints = 4096;
  const double lo = ramp_range_min_rad(c.loop.ramp_reset);
  const double hi = ramp_range_max_rad(c.loop.ramp_reset);
  double max_e = 0.0;
  if (has_phase_crosstalk(c.crosstalk)) {
    for (int i = 0; i <= kPoints; ++i) {
      const double r = lo + (hi - lo) * i / kPoints;
      max_e = std::max(max_e, std::abs(crosstalk_error_rad(c.crosstalk, c.table_data, r)));
    }
  }
  return max_input_phase_rad(max_e, derive(c).phase_noise_rad_per_tau);
}

void check_input_rate(double input_rad_per_s, const GyroConfig& config, const std::string& what) {
  const double ks = derive(config).sagnac_scale_s;
  const double max_phase = max_input_phase_rad(config);
  if (!(std::abs(input_rad_per_s) * ks <= max_phase)) {
    throw InputError(fmt::format("{} puts the input rate outside the closed loop's unambiguous range +-{:.6g} deg/s "
                                 "(pi less the crosstalk's max |e| and 8 sigma of phase noise)",
                                 what, std::max(0.0, max_phase) / ks * kDegPerRad));
  }
}

void check_sagnac_phase(double phi_s_rad, double max_phi_s_rad, double sagnac_scale_s) {
  if (!(std::abs(phi_s_rad) <= max_phi_s_rad)) {
    throw InputError(fmt::format(
        "the input rate ({:.6g} deg/s with earth and injected rate) is beyond the closed loop's unambiguous range "
        "+-{:.6g} deg/s (|phi_s| <= pi less the crosstalk's max |e| and 8 sigma of phase noise: {:.4g} rad)",
        phi_s_rad / sagnac_scale_s * kDegPerRad, std::max(0.0, max_phi_s_rad) / sagnac_scale_s * kDegPerRad,
        max_phi_s_rad));
  }
}

DriveInput drive_input(const GyroConfig& c, const DerivedQuantities& d, bool include_earth_rate) {
  DriveInput in{d.tau_s, d.sagnac_scale_s, 0.0, 0.0};
  if (include_earth_rate) {
    in.earth_rate_rad_per_s = d.earth_rate_input_rad_per_s;
  }
  const double arw_rad_per_sqrt_s = deg_per_sqrt_h_to_rad_per_sqrt_s(c.noise.arw_deg_per_sqrt_h);
  in.noise_sigma_units = arw_rad_per_sqrt_s * d.sagnac_scale_s / std::sqrt(d.tau_s) * kUnitsPerRad;
  in.max_phase_rad = max_input_phase_rad(c);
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
  check_sagnac_phase(max_abs * in.sagnac_scale_s, in.max_phase_rad, in.sagnac_scale_s);
  if (in.noise_sigma_units > 0.0) {
    noise.fill(noise_scratch, in.noise_sigma_units);
    for (std::size_t i = 0; i < rate.size(); ++i) drive[i] += std::llrint(noise_scratch[i]);
  }
  return input_sum;
}

}  // namespace foglab
