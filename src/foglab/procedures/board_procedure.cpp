#include "foglab/procedures/board_procedure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/board_engine.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/stimulus/rate_profile.hpp"

namespace foglab {
namespace {

std::array<RateSourcePtr, kBoardAxes> at_rest() {
  return {std::make_shared<ConstantRate>(0.0), std::make_shared<ConstantRate>(0.0),
          std::make_shared<ConstantRate>(0.0)};
}

// The level time that gives sd(k) = 1% of the smallest configured nonzero |k| over L levels (see the header).
double default_level_time_s(const BoardConfig& b, int levels) {
  double worst_noise = 0.0;  // N K_s, rad
  for (const GyroConfig& c : b.axes) {
    worst_noise = std::max(worst_noise, deg_per_sqrt_h_to_rad_per_sqrt_s(c.noise.arw_deg_per_sqrt_h) *
                                            derive(c).sagnac_scale_s);
  }
  double k_min = std::numeric_limits<double>::infinity();
  for (const auto& row : b.matrix_k) {
    for (double k : row) {
      if (k != 0.0) k_min = std::min(k_min, std::abs(k));
    }
  }
  if (worst_noise == 0.0 || !std::isfinite(k_min)) return 1e-3;
  const double range = kTwoPi;  // the smaller (unipolar) range: conservative
  const double total = std::pow(worst_noise * std::sqrt(12.0) / (range * 0.01 * k_min), 2.0);
  return std::clamp(total / levels, 1e-3, 60.0);
}

}  // namespace

BoardCharacterization characterize_board(const BoardConfig& b, const BoardCharacterizeOptions& o) {
  if (o.levels < 3 || o.levels > 10000) throw InputError("--levels: must lie in [3, 10000]");
  if (!(o.level_time_s >= 0.0) || o.level_time_s > 3600.0) throw InputError("--level-time: must lie in [0, 3600] s");
  BoardCharacterization r;
  r.levels = o.levels;
  r.level_time_s = o.level_time_s > 0.0 ? o.level_time_s : default_level_time_s(b, o.levels);
  BoardEngine e(b, at_rest(), {.include_earth_rate = true, .injection = std::nullopt, .open_loop = true});
  // The level time in transit times of axis 0; the others make the same gyro time at their own tau.
  const auto steps = std::max<std::int64_t>(1, std::llround(r.level_time_s / e.derived(0).tau_s));
  for (int j = 0; j < kBoardAxes; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const GyroConfig& c = b.axes[uj];
    const AnyRampAccumulator ramp = make_ramp_accumulator(c.loop.ramp_reset, c.loop.ramp_bits);
    const auto [offset, count] =
        std::visit([](const auto& a) { return std::pair{a.code_offset(), a.code_count()}; }, ramp);
    const double lsb = e.derived(j).lsb_phase_rad;
    for (int l = 0; l < o.levels; ++l) {
      // L codes from the first to the last of the range, as `characterize` spreads them.
      const std::int64_t code = -offset + (count - 1) * l / (o.levels - 1);
      for (int m = 0; m < kBoardAxes; ++m) e.hold_code(m, m == j ? code : 0);
      e.clear_error_sums();
      e.advance(0, steps);
      r.level_rad[uj].push_back(static_cast<double>(code) * lsb);
      for (int i = 0; i < kBoardAxes; ++i) r.error_rad[uj][static_cast<std::size_t>(i)].push_back(e.mean_error_rad(i));
    }
    const std::vector<double>& x = r.level_rad[uj];
    const double n = static_cast<double>(x.size());
    double mx = 0.0;
    for (double v : x) mx += v / n;
    double sxx = 0.0;
    for (double v : x) sxx += (v - mx) * (v - mx);
    for (int i = 0; i < kBoardAxes; ++i) {
      const std::vector<double>& y = r.error_rad[uj][static_cast<std::size_t>(i)];
      double my = 0.0;
      for (double v : y) my += v / n;
      double sxy = 0.0;
      for (std::size_t l = 0; l < x.size(); ++l) sxy += (x[l] - mx) * (y[l] - my);
      const double slope = sxy / sxx;
      double ss = 0.0;
      for (std::size_t l = 0; l < x.size(); ++l) ss += std::pow(y[l] - my - slope * (x[l] - mx), 2.0);
      r.k_estimate[static_cast<std::size_t>(i)][uj] = slope;
      r.k_sd[static_cast<std::size_t>(i)][uj] = std::sqrt(ss / (n - 2.0) / sxx);
    }
  }
  r.gyro_time_s = e.time_s();
  return r;
}

InterAxisResult run_inter_axis(const BoardConfig& b, int target, int injector, const DeadbandOptions& options) {
  if (target < 0 || target >= kBoardAxes || injector < 0 || injector >= kBoardAxes || target == injector) {
    throw InputError("--target and --injector: two different axes among 0, 1, 2");
  }
  const auto t = static_cast<std::size_t>(target);
  const auto inj = static_cast<std::size_t>(injector);
  const auto third = static_cast<std::size_t>(3 - target - injector);
  const GyroConfig& c = b.axes[t];
  DeadbandOptions o = options;
  o.method = DeadbandMethod::kInjected;
  o = with_defaults(c, o);
  if (!(o.sweep_rate_rad_per_s2 > 0.0) || !std::isfinite(o.sweep_rate_rad_per_s2)) {
    throw InputError("--sweep-rate: must be positive");
  }
  auto sweep = std::make_shared<SweepRate>(o.from_rad_per_s, o.to_rad_per_s, o.sweep_rate_rad_per_s2);
  const double duration = sweep->duration_s();
  if (!(duration > 0.0) || duration > 1e6) throw InputError("the sweep must last between 0 and 1e6 s");
  BoardEngine e(b, at_rest(), {.include_earth_rate = true, .injection = BoardInjection{target, injector, sweep}});

  BoardAxisView view(e, target, static_cast<int>(third));
  SweepRecord rec = record_sweep(view, duration, o);
  InterAxisResult r;
  r.target = target;
  r.injector = injector;
  r.deadband = analyze_sweep(c, std::move(rec), DeadbandMethod::kInjected);
  r.deadband.gyro_time_s = e.time_s();
  const double ks = e.derived(target).sagnac_scale_s;
  if (auto band = lock_interval_rate_rad_per_s(c)) {
    r.self_band_rad_per_s = *band;
    r.self_band_exists = true;
  }
  const double k_tj = b.matrix_k[t][inj];
  r.shift_lo_rad_per_s = std::min(0.0, -kTwoPi * k_tj) / ks;
  r.shift_hi_rad_per_s = std::max(0.0, -kTwoPi * k_tj) / ks;
  r.third_axis_shift_rad_per_s = -b.matrix_k[t][third] * view.watched_mean_dac_rad() / ks;
  return r;
}

}  // namespace foglab
