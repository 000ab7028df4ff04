#include "foglab/procedures/swept_loop_model.hpp"

#include <algorithm>
#include <cmath>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/plant/crosstalk.hpp"
#include "foglab/procedures/ramp_density.hpp"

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
  // max |e0| over the ramp's range, for the density model's step size.
  const double lo = config_.loop.ramp_reset == RampReset::kWrap ? 0.0 : -kTwoPi;
  const double hi = config_.loop.ramp_reset == RampReset::kCentered ? kPi : kTwoPi;
  max_abs_shape_ = 0.0;
  for (int i = 0; i <= 1024; ++i) max_abs_shape_ = std::max(max_abs_shape_, std::abs(shape(lo + (hi - lo) * i / 1024.0)));
}

double SweptLoopModel::shape(double r) const { return crosstalk_error_rad(config_.crosstalk, config_.table_data, r); }

bool SweptLoopModel::lock_interval(SweptModelParams p, double& lower, double& upper) const {
  GyroConfig c = config_;
  auto& x = c.crosstalk;
  if (x.model == CrosstalkModel::kLinear) x.k = p.scale;  // either sign (lock_theory.hpp)
  else if (x.model == CrosstalkModel::kSine) x.amplitude_rad = std::abs(p.scale);
  else
    for (double& e : c.table_data.error_rad) e *= p.scale;
  const auto band = lock_interval_phase(c);
  if (!band) return false;
  lower = band->lower_rad / (ks_ * p.ks_factor) - p.bias_rad_per_s;
  upper = band->upper_rad / (ks_ * p.ks_factor) - p.bias_rad_per_s;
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

namespace {

// The input at time t: linear interpolation between block centres, held outside.
double input_at(const SweepRecord& rec, double t) {
  const std::size_t n = rec.size();
  if (n < 2 || t <= rec.time_s.front()) return rec.input_rad_per_s.front();
  if (t >= rec.time_s.back()) return rec.input_rad_per_s.back();
  const double u = (t - rec.time_s.front()) / rec.block_s;
  const auto i = std::min(static_cast<std::size_t>(u), n - 2);
  const double w = u - static_cast<double>(i);
  return rec.input_rad_per_s[i] + w * (rec.input_rad_per_s[i + 1] - rec.input_rad_per_s[i]);
}

double max_abs_input(const SweptRecordView& v, double bias) {
  double m = 0.0;
  for (std::size_t i = v.first; i < v.last; ++i) m = std::max(m, std::abs(v.record.input_rad_per_s[i] + bias));
  return m;
}

// Sub-steps per block: the step at most h_target, and at most 2e5 steps per prediction (a fit that wanders to absurd
// parameters must stay cheap, and is rejected).
int sub_steps(const SweptRecordView& v, double h_target) {
  const double max_sub = std::max(1.0, 2e5 / static_cast<double>(v.last - v.first));
  return static_cast<int>(std::clamp(std::ceil(v.record.block_s / h_target), 1.0, max_sub));
}

}  // namespace

void SweptLoopModel::set_diffusion(double diffusion, double reference_scale) {
  diffusion_ = diffusion;
  reference_scale_ = reference_scale;
}

double SweptLoopModel::locked_spread_rad(double diffusion, double scale) const {
  const double slope = std::max(std::abs(scale) * max_slope_, 1e-30);
  return std::sqrt(diffusion * tau_s_ / slope);
}

std::vector<double> SweptLoopModel::predict(const SweepRecord& rec, SweptModelParams p, std::size_t first,
                                            std::size_t last, double initial_ramp_rad) const {
  last = std::min(last, rec.size());
  if (last <= first) return {};
  const SweptRecordView view{rec, first, last, initial_ramp_rad};
  if (diffusion_ > 0.0 && locked_spread_rad(diffusion_, reference_scale_) >= kMinSpreadRad) return predict_density(view, p);
  return predict_deterministic(view, p);
}

void SweptLoopModel::prepare_schedule(const SweepRecord& rec, std::size_t first, std::size_t last,
                                      double initial_ramp_rad, SweptModelParams reference) {
  schedule_.clear();
  last = std::min(last, rec.size());
  if (last <= first || diffusion_ <= 0.0) return;
  std::vector<int> schedule;
  predict_density({rec, first, last, initial_ramp_rad}, reference, &schedule);
  schedule_ = std::move(schedule);
  schedule_first_ = first;
}

double SweptLoopModel::first_reset_time_sd_s(const SweepRecord& rec, std::size_t first, std::size_t last,
                                             double initial_ramp_rad, SweptModelParams p, std::size_t from) const {
  last = std::min(last, rec.size());
  if (last <= first || diffusion_ <= 0.0) return 0.0;
  std::vector<double> survival;
  predict_density({rec, first, last, initial_ramp_rad}, p, nullptr, &survival);
  // f = -dS/dt over the blocks; the moments of the part of it inside the record, when most of it is.
  double m0 = 0.0;
  double m1 = 0.0;
  double m2 = 0.0;
  double prev = 1.0;
  for (std::size_t i = 0; i < survival.size(); ++i) {
    const double f = first + i >= from ? std::max(prev - survival[i], 0.0) : 0.0;
    const double t = rec.time_s[first + i];
    m0 += f;
    m1 += f * t;
    m2 += f * t * t;
    prev = survival[i];
  }
  // Most of what survived to `from` must reset inside the blocks.
  const std::size_t k = std::min(from - std::min(from, first), survival.size());
  const double alive = k == 0 ? 1.0 : survival[k - 1];
  if (m0 < 0.5 * alive) return 0.0;
  const double mean = m1 / m0;
  return std::sqrt(std::max(m2 / m0 - mean * mean, 0.0));
}

std::vector<double> SweptLoopModel::predict_density(const SweptRecordView& v, SweptModelParams p,
                                                    std::vector<int>* schedule_out,
                                                    std::vector<double>* survival_out) const {
  const SweepRecord& rec = v.record;
  std::vector<double> out(v.last - v.first, 0.0);
  const RampReset arch = config_.loop.ramp_reset;
  const double span = ramp_range_rad(arch);
  // Cells a third of the locked spread wide (between 128 and 2048 of them).
  const double spread = locked_spread_rad(diffusion_, reference_scale_);
  const int cells = static_cast<int>(std::clamp(std::ceil(3.0 * span / spread), 128.0, 2048.0));
  const double s = p.scale;
  // K_s scaled by g, and the diffusion with it (D = sigma_b^2 K_s^2 T_b / (2 tau^2): the block noise is what is known).
  const double ks = ks_ * p.ks_factor;
  const double diffusion = diffusion_ * p.ks_factor * p.ks_factor;
  RampDensity density(arch, [&](double r) { return s * shape(r); }, cells, survival_out != nullptr);
  density.set_gaussian(v.initial_ramp_rad, 0.0);
  // Steps: a drift of at most two cells per step (Crank-Nicolson is stable beyond, but smears the sawtooth), 1/20 of
  // the lock time constant, half a block. The schedule held from prepare_schedule(), else sized for the fastest
  // drift anywhere (or, making the schedule, where the density is, with a margin of 1.5).
  const bool held = schedule_out == nullptr && !schedule_.empty() && schedule_first_ == v.first &&
                    schedule_.size() == v.last - v.first;
  const double t_lock = tau_s_ / std::max(std::abs(reference_scale_) * max_slope_, 1e-30);
  const double v_max = (ks * max_abs_input(v, 0.0) + std::abs(reference_scale_) * max_abs_shape_) / tau_s_;
  auto steps_for = [&](double speed) {
    return sub_steps(v, std::min({2.0 * density.cell_width_rad() / std::max(speed, 1e-30), t_lock / 20.0,
                                  rec.block_s / 2.0}));
  };
  const int uniform = steps_for(v_max);
  double t = rec.time_s[v.first] - 0.5 * rec.block_s;
  double e_prev = density.mean_error_rad();
  int steps = 0;
  for (std::size_t i = v.first; i < v.last; ++i) {
    int sub = uniform;
    if (held) sub = schedule_[i - v.first];
    if (schedule_out) {
      const double phi = ks * (input_at(rec, t) + p.bias_rad_per_s);
      sub = std::min(uniform, steps_for(1.5 * density.max_speed_rad_per_s(phi, tau_s_, 1e-3)));
      schedule_out->push_back(sub);
    }
    const double h = rec.block_s / sub;
    double e_sum = 0.0;
    double in_sum = 0.0;
    for (int k = 0; k < sub; ++k) {
      const double in_mid = input_at(rec, t + 0.5 * h) + p.bias_rad_per_s;
      density.step(ks * in_mid, h, tau_s_, diffusion, steps < 2);
      ++steps;
      const double e_next = density.mean_error_rad();
      e_sum += 0.5 * (e_prev + e_next);
      in_sum += in_mid;
      e_prev = e_next;
      t += h;
    }
    out[i - v.first] = (in_sum + e_sum / ks) / sub;
    if (survival_out) survival_out->push_back(density.mass());
  }
  return out;
}

std::vector<double> SweptLoopModel::predict_deterministic(const SweptRecordView& v, SweptModelParams p) const {
  const SweepRecord& rec = v.record;
  const std::size_t first = v.first;
  const std::size_t last = v.last;
  std::vector<double> out(last - first, 0.0);
  const double block = rec.block_s;
  const RampReset arch = config_.loop.ramp_reset;
  const double max_input = max_abs_input(v, p.bias_rad_per_s);
  const double ks = ks_ * p.ks_factor;
  // Step: 1/40 of the lock time constant, 1/100 of the fastest reset period, at most 1/4 block.
  const double slope = std::max(std::abs(p.scale) * max_slope_, 1e-30);
  const double t_lock = tau_s_ / slope;
  const double t_reset = kTwoPi * tau_s_ / std::max(ks * max_input, 1e-30);
  const int sub = sub_steps(v, std::min({t_lock / 40.0, t_reset / 100.0, block / 4.0}));
  const double h = block / sub;
  auto input = [&](double t) { return input_at(rec, t); };
  auto rhs = [&](double t, double r) {
    return -(ks * (input(t) + p.bias_rad_per_s) + p.scale * shape(r)) / tau_s_;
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
  // A k < 0 loop locks in Filippov's sliding mode at a wrap (lock_theory.hpp): both sides drift into it, the ramp
  // chatters across it with a bounded unwrapped ramp. Stepping that chatter would leave the ramp up to a step's
  // travel from the wrap (a tenth of a radian at T / 40), which delays the escape after the edge by a good part of T:
  // the model holds the ramp at the wrap instead (unwrapped: at `bottom`) while the flow points into it from both
  // sides, and leaves it at the time (interpolated within the step) when one side turns away.
  const bool periodic = arch != RampReset::kBipolar;
  const double below_top = ramp_after_reset(-1);
  auto holds = [&](double at) { return periodic && rhs(at, bottom) < 0.0 && rhs(at, below_top) > 0.0; };
  double r = v.initial_ramp_rad;
  double wraps = 0.0;
  double t = rec.time_s[first] - 0.5 * block;
  const bool at_top = std::abs(r - top) < 1e-9;
  bool sliding = holds(t) && (at_top || std::abs(r - bottom) < 1e-9);
  if (sliding) {
    wraps = at_top ? 1.0 : 0.0;
    r = bottom;
  }
  for (std::size_t i = first; i < last; ++i) {
    const double start = r + kTwoPi * wraps;
    for (int k = 0; k < sub; ++k) {
      if (sliding) {
        if (holds(t + h)) {
          t += h;
          continue;
        }
        // Leave from the side whose drift turned away: v linear over the step, zero at the fraction f.
        const bool down = !(rhs(t + h, below_top) > 0.0);
        const double v0 = rhs(t, down ? below_top : bottom);
        const double v1 = rhs(t + h, down ? below_top : bottom);
        const double f = v0 != v1 ? std::clamp(v0 / (v0 - v1), 0.0, 1.0) : 0.0;
        if (down) r = below_top, wraps -= 1.0;
        sliding = false;
        r = rk4(t + f * h, r, (1.0 - f) * h);
        t += h;
        continue;
      }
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
        if (holds(t + f * h)) {
          // Into the sliding mode at the wrap just crossed: hold at `bottom` (a crossing of `bottom` is undone).
          sliding = true;
          if (edge == bottom) wraps += 1.0;
          rn = bottom;
        } else {
          rn = rk4(t + f * h, rb, (1.0 - f) * h);
        }
      }
      r = rn;
      t += h;
    }
    out[i - first] = -(tau_s_ / ks) * ((r + kTwoPi * wraps) - start) / block;
  }
  return out;
}

}  // namespace foglab
