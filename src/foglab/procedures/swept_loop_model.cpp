#include "foglab/procedures/swept_loop_model.hpp"

#include <algorithm>
#include <cmath>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/plant/crosstalk.hpp"

namespace foglab {

SweptLoopModel::SweptLoopModel(const GyroConfig& config) : config_(config) {
  const DerivedQuantities d = derive(config);
  tau_s_ = d.tau_s;
  ks_ = d.sagnac_scale_s;
  auto& x = config_.crosstalk;
  switch (x.model) {
    case CrosstalkModel::kLinear:
      configured_scale_ = x.k;
      x.k = 1.0;
      max_slope_ = 1.0;
      break;
    case CrosstalkModel::kSine:
      configured_scale_ = x.amplitude_rad;
      x.amplitude_rad = 1.0;
      max_slope_ = 1.0;
      break;
    case CrosstalkModel::kTable: {
      configured_scale_ = 1.0;
      const auto& t = config_.table_data;
      max_slope_ = 0.0;
      for (std::size_t i = 0; i < t.error_rad.size(); ++i) {
        const std::size_t j = (i + 1) % t.error_rad.size();
        double dx = t.ramp_phase_rad[j] - t.ramp_phase_rad[i];
        if (dx <= 0.0) dx += kTwoPi;
        max_slope_ = std::max(max_slope_, std::abs(t.error_rad[j] - t.error_rad[i]) / dx);
      }
      max_slope_ = std::max(max_slope_, 1e-12);
      break;
    }
    case CrosstalkModel::kNone:
    case CrosstalkModel::kCircuit:
      // No phase-domain e(R) configured (none, or circuit crosstalk that only the sample engine shows): fit the
      // paper's linear shape, its k unknown beforehand.
      x.model = CrosstalkModel::kLinear;
      x.k = 1.0;
      configured_scale_ = 0.0;
      max_slope_ = 1.0;
      break;
  }
}

double SweptLoopModel::shape(double r) const { return crosstalk_error_rad(config_.crosstalk, config_.table_data, r); }

bool SweptLoopModel::lock_interval(SweptModelParams p, double& lower, double& upper) const {
  GyroConfig c = config_;
  auto& x = c.crosstalk;
  if (x.model == CrosstalkModel::kLinear) x.k = std::max(p.scale, 0.0);
  else if (x.model == CrosstalkModel::kSine) x.amplitude_rad = std::abs(p.scale);
  else
    for (double& e : c.table_data.error_rad) e *= p.scale;
  const auto band = lock_interval_phase(c);
  if (!band) return false;
  lower = band->lower_rad / ks_ - p.bias_rad_per_s;
  upper = band->upper_rad / ks_ - p.bias_rad_per_s;
  return true;
}

double SweptLoopModel::ramp_after_reset(int direction) const {
  switch (config_.loop.ramp_reset) {
    case RampReset::kBipolar: return 0.0;
    case RampReset::kWrap: return direction > 0 ? 0.0 : kTwoPi * (1.0 - 1e-12);
    case RampReset::kCentered: return direction > 0 ? -kPi : kPi * (1.0 - 1e-12);
  }
  return 0.0;
}

std::vector<double> SweptLoopModel::predict(const SweepRecord& rec, SweptModelParams p) const {
  return predict(rec, p, 0, rec.size(), 0.0);
}

std::vector<double> SweptLoopModel::predict(const SweepRecord& rec, SweptModelParams p, std::size_t first,
                                            std::size_t last, double initial_ramp_rad) const {
  const std::size_t n = rec.size();
  last = std::min(last, n);
  std::vector<double> out(last > first ? last - first : 0, 0.0);
  if (out.empty()) return out;
  const double block = rec.block_s;
  const RampReset arch = config_.loop.ramp_reset;
  double max_input = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    max_input = std::max(max_input, std::abs(rec.input_rad_per_s[i] + p.bias_rad_per_s));
  }
  // Step: 1/40 of the lock time constant, 1/100 of the fastest reset period, at most 1/4 block.
  const double slope = std::max(std::abs(p.scale) * max_slope_, 1e-30);
  const double t_lock = tau_s_ / slope;
  const double t_reset = kTwoPi * tau_s_ / std::max(ks_ * max_input, 1e-30);
  const double h_target = std::min({t_lock / 40.0, t_reset / 100.0, block / 4.0});
  // At most 2e5 steps per prediction: a fit that wanders to absurd parameters must stay cheap (and is rejected).
  const double max_sub = std::max(1.0, 2e5 / static_cast<double>(last - first));
  const int sub = static_cast<int>(std::clamp(std::ceil(block / h_target), 1.0, max_sub));
  const double h = block / sub;

  auto input_at = [&](double t) {  // linear interpolation between block centres, held outside
    if (n < 2 || t <= rec.time_s.front()) return rec.input_rad_per_s.front();
    if (t >= rec.time_s.back()) return rec.input_rad_per_s.back();
    const double u = (t - rec.time_s.front()) / block;
    const auto i = std::min(static_cast<std::size_t>(u), n - 2);
    const double w = u - static_cast<double>(i);
    return rec.input_rad_per_s[i] + w * (rec.input_rad_per_s[i + 1] - rec.input_rad_per_s[i]);
  };
  // dR/dt
  auto rhs = [&](double t, double r) {
    return -(ks_ * (input_at(t) + p.bias_rad_per_s) + p.scale * shape(r)) / tau_s_;
  };
  auto rk4 = [&](double t0, double r0, double dt) {
    const double k1 = rhs(t0, r0);
    const double k2 = rhs(t0 + 0.5 * dt, r0 + 0.5 * dt * k1);
    const double k3 = rhs(t0 + 0.5 * dt, r0 + 0.5 * dt * k2);
    const double k4 = rhs(t0 + dt, r0 + dt * k3);
    return r0 + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  };
  // The reset boundaries: reaching `top` drops the ramp by 2 pi, reaching `bottom` raises it.
  double top = kTwoPi;
  double bottom = -kTwoPi;
  if (arch == RampReset::kWrap) bottom = 0.0;
  if (arch == RampReset::kCentered) {
    top = kPi;
    bottom = -kPi;
  }
  double r = initial_ramp_rad;
  double wraps = 0.0;
  double t = rec.time_s[first] - 0.5 * block;
  for (std::size_t i = first; i < last; ++i) {
    const double start = r + kTwoPi * wraps;
    for (int k = 0; k < sub; ++k) {
      double rn = rk4(t, r, h);
      if (rn >= top || rn < bottom || (arch == RampReset::kBipolar && rn <= bottom)) {
        // Step to the boundary (its time interpolated within the step), reset there, then finish the step, so the
        // reset time, and with it the output, moves continuously with the parameters.
        const double edge = rn >= top ? top : bottom;
        const double f = std::clamp((edge - r) / (rn - r), 0.0, 1.0);
        double rb = rk4(t, r, f * h);
        const double jump = edge == top ? -kTwoPi : kTwoPi;
        wraps -= jump / kTwoPi;
        rb += jump;
        if (arch == RampReset::kBipolar) rb = edge == top ? std::min(rb, 0.0) : std::max(rb, 0.0);
        rn = rk4(t + f * h, rb, (1.0 - f) * h);
      }
      r = rn;
      t += h;
    }
    out[i - first] = -(tau_s_ / ks_) * ((r + kTwoPi * wraps) - start) / block;
  }
  return out;
}

}  // namespace foglab
