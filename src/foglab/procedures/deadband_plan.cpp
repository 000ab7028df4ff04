#include "foglab/procedures/deadband_plan.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/ramp.hpp"

namespace foglab {
namespace {

// The sweep rate for precision p: the lag S T and the resolution (N^2 S)^(1/3) both at most p h.
double recommended_sweep_rate(const BandModel& b, double arw, double p) {
  const double target = p * b.half_width_rad_per_s;
  double s = target / b.time_constant_s;
  if (arw > 0.0) s = std::min(s, target * target * target / (arw * arw));
  return s;
}

// Sweeps (dwells) that average the per-crossing edge scatter down to p h.
int repeats_for(const BandModel& b, double p) {
  const double ratio = b.edge_scatter_rad_per_s / (p * b.half_width_rad_per_s);
  return static_cast<int>(std::clamp(std::ceil(ratio * ratio), 1.0, 1e6));
}

void fill_rates(MethodPlan& m, const BandModel& b, double arw, double s) {
  m.sweep_rate_rad_per_s2 = s;
  m.lag_rad_per_s = s * b.time_constant_s;
  m.resolution_rad_per_s = std::cbrt(arw * arw * s);
}

}  // namespace

std::optional<BandModel> band_model(const GyroConfig& c) {
  const auto phase = lock_interval_phase(c);
  if (!phase || !(phase->upper_rad > phase->lower_rad)) return std::nullopt;
  return band_model_from_phase(c, *phase);
}

BandModel band_model_from_phase(const GyroConfig& c, const PhaseInterval& phase) {
  const DerivedQuantities d = derive(c);
  const double range = ramp_range_rad(c.loop.ramp_reset);
  BandModel b;
  b.center_rad_per_s = 0.5 * (phase.lower_rad + phase.upper_rad) / d.sagnac_scale_s;
  b.half_width_rad_per_s = 0.5 * (phase.upper_rad - phase.lower_rad) / d.sagnac_scale_s;
  b.k_effective = (phase.upper_rad - phase.lower_rad) / range;
  b.time_constant_s = d.tau_s / b.k_effective;
  const double arw = deg_per_sqrt_h_to_rad_per_sqrt_s(c.noise.arw_deg_per_sqrt_h);
  b.sigma_phi_rad = d.sagnac_scale_s * arw / std::sqrt(d.tau_s);
  b.sigma_r_rad = b.sigma_phi_rad / std::sqrt(2.0 * b.k_effective);
  b.edge_scatter_rad_per_s = b.k_effective * b.sigma_r_rad / d.sagnac_scale_s;
  return b;
}

double parse_precision(const std::string& text) {
  const bool percent = !text.empty() && text.back() == '%';
  const std::string number = percent ? text.substr(0, text.size() - 1) : text;
  double value = 0.0;
  if (!parse_decimal(number, value) || !std::isfinite(value)) {
    throw InputError("--precision: expected a fraction of the half width such as 2% or 0.02 (got '" + text + "')");
  }
  return percent ? value / 100.0 : value;
}

DeadbandPlan plan_deadband(const GyroConfig& c, double precision) {
  if (!(precision > 0.0 && precision <= 0.5)) {
    throw InputError(fmt::format("--precision: must lie in (0, 50] % of the half width (got {:g} %)", 100.0 * precision));
  }
  const std::optional<BandModel> band = band_model(c);
  if (!band) {
    throw InputError(located_message(c.source_file, c.line_of("crosstalk.model"), "crosstalk.model",
                                     "no closed-form dead band to plan for (none, or circuit crosstalk: run "
                                     "`foglab characterize` for the band it makes)"));
  }
  const DerivedQuantities d = derive(c);
  DeadbandPlan plan;
  plan.gyro = c.name;
  plan.precision = precision;
  plan.band = *band;
  plan.arw_rad_per_sqrt_s = deg_per_sqrt_h_to_rad_per_sqrt_s(c.noise.arw_deg_per_sqrt_h);
  plan.horizontal_earth_rate_rad_per_s = deg_per_h_to_rad_per_s(d.earth_rate_horizontal_deg_per_h);
  const double h = band->half_width_rad_per_s;
  const double arw = plan.arw_rad_per_sqrt_s;
  const double s = recommended_sweep_rate(*band, arw, precision);
  const int repeats = repeats_for(*band, precision);

  MethodPlan& injected = plan.methods[0];
  injected.method = PlanMethod::kInjected;
  fill_rates(injected, *band, arw, s);
  injected.repeats = repeats;
  injected.gyro_time_s = repeats * 5.0 * h / s;

  MethodPlan& adaptive = plan.methods[1];
  adaptive.method = PlanMethod::kAdaptive;
  fill_rates(adaptive, *band, arw, s);
  adaptive.repeats = repeats;
  adaptive.gyro_time_s = 16.0 * band->time_constant_s + (repeats > 1 ? 2.0 * repeats * 2.0 * precision * h / s : 0.0);

  MethodPlan& table = plan.methods[2];
  table.method = PlanMethod::kTurntable;
  const double omega_h = plan.horizontal_earth_rate_rad_per_s;
  const double far = std::abs(band->center_rad_per_s) + h;
  if (!(far < omega_h)) {
    table.possible = false;
    table.reason = fmt::format("the band reaches {:.4g} deg/h, beyond the horizontal earth rate {:.4g} deg/h that a "
                               "table turning about the vertical can apply",
                               rad_per_s_to_deg_per_h(far), rad_per_s_to_deg_per_h(omega_h));
    return plan;
  }
  fill_rates(table, *band, arw, s);
  table.repeats = repeats;
  table.table_rate_deg_per_s = s / omega_h * kDegPerRad;
  table.span_deg = 2.0 * std::asin(std::min(1.0, (std::abs(band->center_rad_per_s) + 3.0 * h) / omega_h)) * kDegPerRad;
  table.gyro_time_s = repeats * table.span_deg / table.table_rate_deg_per_s;
  return plan;
}

}  // namespace foglab
