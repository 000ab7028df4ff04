#include "foglab/procedures/deadband_procedure.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/median.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/loop/drive_block.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/procedures/board_procedure.hpp"
#include "foglab/procedures/deadband_plan.hpp"
#include "foglab/procedures/drive_injector_warning.hpp"
#include "foglab/procedures/exit_lag.hpp"
#include "foglab/procedures/fit_starts.hpp"
#include "foglab/procedures/ramp_regression.hpp"
#include "foglab/stimulus/rate_profile.hpp"
#include "foglab/stimulus/turntable.hpp"

namespace foglab {
namespace {

// Without a closed-form band (circuit crosstalk), the sweep crosses the stand-in band +-2.5 h in this time.
constexpr double kDefaultSweepTime_s = 2400.0;
// A fit whose residual rms exceeds this many block-noise sigmas and this fraction of the half width failed
// (analyze_sweep).
constexpr double kMaxResidualToNoise = 3.0;
constexpr double kMaxResidualToHalfWidth = 0.1;

// Half-width and centre of the closed-form band (input rate), or a 1 deg/h stand-in when there is none.
void expected_band(const GyroConfig& c, double& center, double& half) {
  if (auto band = lock_interval_rate_rad_per_s(c)) {
    center = 0.5 * (band->lower_rad + band->upper_rad);
    half = 0.5 * (band->upper_rad - band->lower_rad);
  } else {
    center = 0.0;
    half = deg_per_h_to_rad_per_s(1.0) / 2.5;
  }
}


// The sign of the crosstalk scale the fit keeps: the configuration's (a linear k < 0 locks across a wrap,
// lock_theory.hpp; its stand-in's, for a log), else + (the plateau's k, the other shapes' scale factor).
double scale_sign(const SweptLoopModel& model) { return model.configured_scale() < 0.0 ? -1.0 : 1.0; }

// The fit window: from the last reset before the locked core (the model's ramp starts there at its post-reset value)
// to the block after the second reset past it; the whole record when no reset bounds the core.
FitWindow fit_window(const SweptLoopModel& model, const DeadbandResult& r, double ks, double tau) {
  const SweepRecord& rec = r.record;
  FitWindow w{0, rec.size(), 0.0};
  if (!r.raw.found || !r.raw.from_resets) return w;
  if (r.raw.core_first > 0) {
    w.first = r.raw.core_first;
    // Output > 0 means a falling ramp (s < 0): its reset raised it by 2 pi.
    const double before = rec.output_rad_per_s[r.raw.core_first - 1];
    w.initial_ramp_rad = model.ramp_after_reset(before > 0.0 ? -1 : +1);
    // The reset happened within the block before: the ramp has travelled at most a block at the speed the output
    // shows there, |dR/dt| = K_s |Omega_out| / tau (twice that, for the noise).
    w.initial_ramp_span_rad = 2.0 * ks * std::abs(before) * rec.block_s / tau + 1e-3;
  }
  int resets_after = 0;
  std::size_t i = r.raw.core_last;
  for (; i < rec.size(); ++i) {
    if (rec.resets[i] > 0 && ++resets_after == 2) break;
  }
  w.last = std::min(rec.size(), i + 1);
  return w;
}

// Whether the ramp regression is the method: a sine in the bipolar range, on a record with a random source, from a
// gyro whose K_s and tau are known (not a log's stand-in, whose K_s is fitted).
bool reads_by_ramp_regression(const GyroConfig& c, bool noise_free, bool stand_in) {
  return !noise_free && !stand_in && c.crosstalk.model == CrosstalkModel::kSine &&
         c.loop.ramp_reset == RampReset::kBipolar;
}

// The ramp regression where it is the method (reads_by_ramp_regression) and its blocks allow it.
std::optional<RampRegression> sine_ramp_regression(const GyroConfig& c, const SweepRecord& rec, bool noise_free,
                                                   bool stand_in, const DerivedQuantities& d) {
  if (!reads_by_ramp_regression(c, noise_free, stand_in)) return std::nullopt;
  RampRegression rr = fit_ramp_regression(rec, d.sagnac_scale_s, d.tau_s);
  if (!rr.ok) return std::nullopt;
  return rr;
}

// Why a noisy bipolar sine record was not read by the ramp regression: its blocks were too long.
std::string long_block_warning(const GyroConfig& c, const DerivedQuantities& d, double block_s) {
  return fmt::format("the ramp regression, which reads a noisy sine in the bipolar range, needs blocks of at most "
                     "{:.3g} s ({:g} tau / A) and got {:.3g} s: the noise-aware fit stands in, and it reads this band "
                     "biased (docs/self-test.md); use a shorter --block",
                     kMaxBlockToLockTime * d.tau_s / c.crosstalk.amplitude_rad, kMaxBlockToLockTime, block_s);
}

// The regression as the fit's result: scale A, bias b, their covariance, over the whole record.
SweptFit regression_fit(const RampRegression& rr, const SweepRecord& rec) {
  SweptFit f;
  f.params = {rr.amplitude_rad, rr.bias_rad_per_s};
  f.scale_sd = rr.amplitude_sd_rad;
  f.bias_sd_rad_per_s = rr.bias_sd_rad_per_s;
  f.scale_bias_cov_rad_per_s = rr.amplitude_bias_cov_rad2_per_s;
  f.residual_rms_rad_per_s = rr.residual_rms_rad_per_s;
  f.window = {0, rec.size(), 0.0, 0.0};
  f.iterations = 1;
  f.converged = true;
  return f;
}

// The ramp's diffusion constant from the block noise outside the locked core (inside it, blocks longer than tau/k
// see less noise). sigma_b from the first and the second differences of the block means (variances 2 sigma_b^2 and
// 6 sigma_b^2 for white noise), robustly (1.4826 MAD), leaving out the blocks with a reset and their neighbours,
// where the sawtooth jumps. The deterministic decay between resets adds to both, the slope to the first and the
// curvature to the second: the smaller of the two is taken.
double ramp_diffusion(const SweepRecord& rec, const ZeroOutputReading& raw, double ks, double tau) {
  std::vector<double> first;
  std::vector<double> second;
  const auto& y = rec.output_rad_per_s;
  for (std::size_t i = 2; i + 2 < rec.size(); ++i) {
    if (raw.found && i + 2 >= raw.core_first && i <= raw.core_last + 1) continue;
    bool reset = false;
    for (std::size_t j = i - 2; j <= i + 2; ++j) reset = reset || rec.resets[j] != 0;
    if (reset) continue;
    first.push_back(std::abs(y[i] - y[i - 1]));
    second.push_back(std::abs(y[i + 1] - 2.0 * y[i] + y[i - 1]));
  }
  if (first.size() < 8) return 0.0;
  const double sigma_b =
      1.4826 * std::min(median(std::move(first)) / std::sqrt(2.0), median(std::move(second)) / std::sqrt(6.0));
  return sigma_b * sigma_b * ks * ks * rec.block_s / (2.0 * tau * tau);
}

// The best estimate's uncertainties (DeadbandResult's *_sd) and T = tau / k_eff.
//  - fit: the half width's and the bias's sds (the centre moves by the bias), each with the block's quantisation
//    |S| T_b / sqrt(12) in quadrature (the record holds block means: a floor for noiseless records, whose residuals
//    alone would claim more) and the exit scatter below (one crossing per edge: the deterministic fit's residuals
//    do not show it; the noise-aware fit's exit-time term is of the same physics, so this errs long there); each
//    edge the two in quadrature.
//  - model-free reading: per edge in quadrature the exit scatter k_eff sigma_R / K_s = sqrt(D tau k_eff) / K_s
//    (deadband_plan.hpp; D the record's ramp diffusion), the block's quantisation |S| T_b / sqrt(12) and the edge's
//    dynamic error: the exit reads late by the lag L = |S| T, the entry early by the input the sweep covers while the
//    ramp creeps through the bottleneck of the last cycle before lock: near the edge at a distance x that passage
//    takes about T sqrt(h / x), so x = |S| T sqrt(h / x), x = (L^2 h)^(1/3).
// k_eff = the band's phase width over the ramp range; its sd scales with the half width's.
void fill_uncertainty(DeadbandResult& r, const GyroConfig& c, const DerivedQuantities& d) {
  const double half = r.half_width_rad_per_s();
  const double s_abs = std::abs(r.raw.sweep_rate_rad_per_s2);
  const double block = s_abs * r.record.block_s / std::sqrt(12.0);
  const double range = ramp_range_rad(c.loop.ramp_reset);
  const double k_eff = 2.0 * half * d.sagnac_scale_s / range;
  const double scatter = std::sqrt(std::max(0.0, r.diffusion_rad2_per_s * d.tau_s * k_eff)) / d.sagnac_scale_s;
  if (r.source == BandSource::kFit && r.fit_model == FitModel::kRampRegression) {
    // The regression reads e(R) over the whole record, not at the edges' crossings: its covariance is all of it.
    r.half_width_sd_rad_per_s = r.fit_half_width_sd_rad_per_s;
    r.center_sd_rad_per_s = r.fit_center_sd_rad_per_s;
    r.lower_sd_rad_per_s = r.fit_lower_sd_rad_per_s;
    r.upper_sd_rad_per_s = r.fit_upper_sd_rad_per_s;
  } else if (r.source == BandSource::kFit) {
    // One crossing of each edge: its scatter moves the half width and the centre by scatter / sqrt 2 each.
    r.half_width_sd_rad_per_s = std::hypot(r.fit_half_width_sd_rad_per_s, block, scatter / std::sqrt(2.0));
    r.center_sd_rad_per_s = std::hypot(r.fit_center_sd_rad_per_s, block, scatter / std::sqrt(2.0));
    r.lower_sd_rad_per_s = std::hypot(r.fit_lower_sd_rad_per_s, block, scatter);
    r.upper_sd_rad_per_s = std::hypot(r.fit_upper_sd_rad_per_s, block, scatter);
  } else if (r.source == BandSource::kZeroOutput) {
    const double lag = k_eff > 0.0 ? s_abs * d.tau_s / k_eff : 0.0;
    const double entry = std::cbrt(lag * lag * half);
    const bool rising = r.raw.sweep_rate_rad_per_s2 >= 0.0;
    const double sd_entry = std::hypot(scatter, block, entry);
    const double sd_exit = std::hypot(scatter, block, lag);
    r.lower_sd_rad_per_s = rising ? sd_entry : sd_exit;
    r.upper_sd_rad_per_s = rising ? sd_exit : sd_entry;
    r.half_width_sd_rad_per_s = r.center_sd_rad_per_s = 0.5 * std::hypot(sd_entry, sd_exit);
  }
  r.k_sd = half > 0.0 ? std::abs(r.k_estimate) * r.half_width_sd_rad_per_s / half : 0.0;
  if (c.crosstalk.model == CrosstalkModel::kLinear && r.source == BandSource::kFit) r.k_sd = r.fit.scale_sd;
  // T = tau / |k|: the time constant of the approach to lock (k > 0) or of the escape from the wrap (k < 0).
  const double k_abs = std::abs(r.k_estimate);
  r.time_constant_s = k_abs > 0.0 ? d.tau_s / k_abs : 0.0;
  r.time_constant_sd_s = k_abs > 0.0 ? r.time_constant_s * r.k_sd / k_abs : 0.0;
  r.resolved = r.raw.found && r.source != BandSource::kNone && half > 0.0 &&
               r.half_width_sd_rad_per_s <= kResolvedSdFraction * half;
  for (double* x : {&r.lower_sd_rad_per_s, &r.upper_sd_rad_per_s, &r.half_width_sd_rad_per_s, &r.center_sd_rad_per_s,
                    &r.k_sd, &r.time_constant_s, &r.time_constant_sd_s}) {
    if (!std::isfinite(*x)) *x = 0.0, r.resolved = false;
  }
}

// Whether the fit is a measurement (r.fit_ok, else r.fit_failure says why), with the half width's sd: the fit's
// edges inside the swept input, finite uncertainties, residuals no larger than the record's noise allows; whatever
// it did, the numbers written stay finite.
void judge_fit(DeadbandResult& r, const SweptLoopModel& model, bool noise_free, bool fit_ks_factor) {
  // The fit keeps the scale's sign (scale_sign): across zero the loop is another loop (a k < 0 locks at the wrap).
  r.fit_ok = !r.fit.degenerate && std::isfinite(r.fit.params.scale) && r.fit.params.scale * scale_sign(model) > 0.0 &&
             model.lock_interval(r.fit.params, r.fit_lower_rad_per_s, r.fit_upper_rad_per_s);
  if (r.fit_ok) {  // a band the sweep did not cross is no measurement
    const auto [mn, mx] = std::minmax_element(r.record.input_rad_per_s.begin(), r.record.input_rad_per_s.end());
    r.fit_ok = r.fit_lower_rad_per_s >= *mn && r.fit_upper_rad_per_s <= *mx;
  }
  if (r.fit_ok) {
    // Each edge is e0(s) - b: var = a^2 var(s) + var(b) - 2 a cov(s, b), a its slope in s (a difference over one sd).
    double lo_p = 0.0;
    double hi_p = 0.0;
    // With K_s fitted too (a log's stand-in) the edges move with the span s / g: its sd in s at the fitted g.
    const double sd_s = fit_ks_factor ? r.fit.params.scale * r.fit.span_rel_sd : r.fit.scale_sd;
    model.lock_interval({r.fit.params.scale + sd_s, r.fit.params.bias_rad_per_s, r.fit.params.ks_factor}, lo_p, hi_p);
    const auto propagated = [&](double shift) {  // shift: the quantity's change over one sd of s
      const double a = sd_s > 0.0 ? shift / sd_s : 0.0;
      return std::sqrt(std::max(0.0, shift * shift + r.fit.bias_sd_rad_per_s * r.fit.bias_sd_rad_per_s -
                                         2.0 * a * r.fit.scale_bias_cov_rad_per_s));
    };
    const double d_lo = lo_p - r.fit_lower_rad_per_s;
    const double d_hi = hi_p - r.fit_upper_rad_per_s;
    r.fit_half_width_sd_rad_per_s = 0.5 * std::abs(d_hi - d_lo);
    r.fit_lower_sd_rad_per_s = propagated(d_lo);
    r.fit_upper_sd_rad_per_s = propagated(d_hi);
    r.fit_center_sd_rad_per_s = propagated(0.5 * (d_lo + d_hi));
    if (r.fit_model == FitModel::kNoiseAware) {
      // The exit from lock (and, as a stand-in of the same physics, the entry) comes at a random time with the
      // standard deviation sigma_t of the density model's first-reset time; either moves the edge the fit reads by
      // S sigma_t, and the half width and centre by S sigma_t / sqrt 2 each. The residuals of one record cannot show
      // this, so it is added to the fit's own uncertainty.
      const double sigma_t = model.first_reset_time_sd_s(r.record, r.fit.window.first, r.fit.window.last,
                                                         r.fit.window.initial_ramp_rad, r.fit.params,
                                                         (r.raw.core_first + r.raw.core_last) / 2);
      const double timing = std::abs(r.raw.sweep_rate_rad_per_s2) * sigma_t / std::sqrt(2.0);
      r.exit_time_sd_s = sigma_t;
      r.fit_half_width_sd_rad_per_s = std::hypot(r.fit_half_width_sd_rad_per_s, timing);
      r.fit.bias_sd_rad_per_s = std::hypot(r.fit.bias_sd_rad_per_s, timing);
      r.fit_center_sd_rad_per_s = std::hypot(r.fit_center_sd_rad_per_s, timing);
      r.fit_lower_sd_rad_per_s = std::hypot(r.fit_lower_sd_rad_per_s, std::sqrt(2.0) * timing);
      r.fit_upper_sd_rad_per_s = std::hypot(r.fit_upper_sd_rad_per_s, std::sqrt(2.0) * timing);
    }
    // An uncertainty that is not a number is no estimate: the model-free reading stands instead.
    if (!std::isfinite(r.fit_half_width_sd_rad_per_s) || !std::isfinite(r.fit.bias_sd_rad_per_s) ||
        !std::isfinite(r.fit_center_sd_rad_per_s)) {
      r.fit_failure = "its uncertainty is not finite (a degenerate covariance)";
    }
  }
  // A fit describes the record only if what it leaves is the record's noise: a residual rms beyond
  // kMaxResidualToNoise block-noise sigmas (zero_output.hpp's MAD of successive differences, blind to a misfit's
  // slow structure) and beyond kMaxResidualToHalfWidth of the band is a model that missed, whatever its covariance
  // says. (The second bound: the swept model is the phase loop's; the sample engine's gain loop and ADC leave about
  // 6 % of h in residuals around fits that read the band to 1 %.)
  // A record without a random source has no noise to hide a misfit in: what its block differences show is the
  // sawtooth's own structure (on a wide turntable span, as large as a misfit's residuals), so only the second bound
  // applies.
  const double fit_half = 0.5 * (r.fit_upper_rad_per_s - r.fit_lower_rad_per_s);
  const double noise = noise_free ? 0.0 : r.raw.noise_rad_per_s;
  if (r.fit_ok && r.fit_failure.empty() &&
      r.fit.residual_rms_rad_per_s > std::max(kMaxResidualToNoise * noise, kMaxResidualToHalfWidth * fit_half)) {
    r.fit_failure = fmt::format("its residual rms ({:.3g} deg/h) is {:.1f} times the record's block noise ({:.3g} "
                                "deg/h) and {:.0f} % of the half width: the model does not describe the record",
                                rad_per_s_to_deg_per_h(r.fit.residual_rms_rad_per_s),
                                r.fit.residual_rms_rad_per_s / r.raw.noise_rad_per_s,
                                rad_per_s_to_deg_per_h(r.raw.noise_rad_per_s),
                                100.0 * r.fit.residual_rms_rad_per_s / fit_half);
  }
  if (!r.fit_failure.empty()) r.fit_ok = false;
  // What is written stays finite whatever the fit did (the JSON refuses NaN): a failed fit's numbers are its own.
  for (double* x : {&r.fit.scale_sd, &r.fit.bias_sd_rad_per_s, &r.fit_half_width_sd_rad_per_s, &r.fit.params.scale,
                    &r.fit.params.bias_rad_per_s, &r.fit_lower_rad_per_s, &r.fit_upper_rad_per_s,
                    &r.fit.residual_rms_rad_per_s, &r.exit_time_sd_s, &r.fit.window.initial_ramp_rad,
                    &r.fit_lower_sd_rad_per_s, &r.fit_upper_sd_rad_per_s, &r.fit_center_sd_rad_per_s}) {
    if (!std::isfinite(*x)) {
      *x = 0.0;
      if (r.fit_failure.empty()) r.fit_failure = "a fitted value is not finite";
      r.fit_ok = false;
    }
  }
}

}  // namespace

// Runs the engine over the sweep and keeps block means of input (true + nominal injected) and output.
template <class Engine>
SweepRecord record_sweep(Engine& engine, double duration, const DeadbandOptions& o) {
  const double period = engine.derived().output_period_s;
  const auto outputs = static_cast<std::int64_t>(std::floor(duration / period));
  if (outputs < 16) throw InputError("the sweep is shorter than 16 output samples; slow it down");
  double block = o.block_s > 0.0 ? o.block_s : std::max(period, duration / 3000.0);
  const auto per_block = std::max<std::int64_t>(1, std::llround(block / period));
  block = static_cast<double>(per_block) * period;

  // A turntable run's trace also has the table angle: the axis azimuth 90 - span / 2 + W t (run_deadband's table).
  const bool table = o.method == DeadbandMethod::kTurntable;
  std::unique_ptr<TraceWriter> trace;
  if (!o.trace_path.empty()) {
    std::vector<TraceColumn> columns{{"time_s"},        {"rate_deg_per_h"}, {"applied_deg_per_h"},
                                     {"injected_deg_per_h"}, {"ramp_phase_rad"}, {"resets", true}};
    if (table) columns.push_back({"table_angle_deg"});
    trace = make_trace_writer(o.trace_path, columns);
  }
  SweepRecord rec;
  rec.block_s = block;
  double sum_in = 0.0;
  double sum_out = 0.0;
  std::int64_t sum_resets = 0;
  for (std::int64_t i = 0; i < outputs; ++i) {
    const OutputSample s = engine.next_output();
    const double input = s.input_rad_per_s + s.injected_rad_per_s;
    if (trace) {
      const double row[] = {s.time_s, rad_per_s_to_deg_per_h(s.rate_rad_per_s), rad_per_s_to_deg_per_h(input),
                            rad_per_s_to_deg_per_h(s.injected_rad_per_s), s.ramp_phase_rad,
                            static_cast<double>(s.resets), 90.0 - 0.5 * o.span_deg + o.table_rate_deg_per_s * s.time_s};
      trace->write_row(std::span<const double>(row, table ? 7 : 6));
    }
    sum_in += input;
    sum_out += s.rate_rad_per_s;
    sum_resets += s.resets;
    if ((i + 1) % per_block == 0) {
      rec.time_s.push_back((static_cast<double>(i + 1) - 0.5 * static_cast<double>(per_block)) * period);
      rec.input_rad_per_s.push_back(sum_in / static_cast<double>(per_block));
      rec.output_rad_per_s.push_back(sum_out / static_cast<double>(per_block));
      rec.resets.push_back(sum_resets);
      sum_in = sum_out = 0.0;
      sum_resets = 0;
      if (o.progress) o.progress(s.time_s, duration);
    }
  }
  if (trace) trace->close();
  return rec;
}

template SweepRecord record_sweep<BoardAxisView>(BoardAxisView&, double, const DeadbandOptions&);

namespace {

// A noisy sine gyro in the bipolar range is read by the ramp regression, whose blocks must be short against the lock
// time constant tau / A (ramp_regression.hpp): the default block, one output period or 1/3000 of the sweep, at most
// half of it (the gyro's default sweep gives 0.52 tau / A; a slower one would give longer blocks).
void cap_sine_block(const GyroConfig& c, const DerivedQuantities& d, DeadbandOptions& o) {
  if (o.block_s != 0.0 || !reads_by_ramp_regression(c, simulation_is_noise_free(c), false) ||
      !(c.crosstalk.amplitude_rad > 0.0)) {
    return;
  }
  const double cap = 0.5 * d.tau_s / c.crosstalk.amplitude_rad;
  if (sweep_duration_s(o) / 3000.0 > cap) o.block_s = std::max(d.output_period_s, cap);
}

// The sweep's defaults from the gyro: its span and rate (injected), or the table's span and rate.
DeadbandOptions sweep_defaults(const GyroConfig& c, DeadbandOptions o) {
  const DerivedQuantities d = derive(c);
  double center = 0.0;
  double half = 0.0;
  expected_band(c, center, half);
  // The sweep rate of the input whose lag S T is kDefaultLagFraction of the half width (deadband_plan.hpp), T = tau /
  // k_eff; without a closed form, the band's stand-in crossed in kDefaultSweepTime_s.
  const std::optional<BandModel> band = band_model(c);
  const double lag_rate = band ? kDefaultLagFraction * band->half_width_rad_per_s / band->time_constant_s
                               : 5.0 * half / kDefaultSweepTime_s;
  if (o.method == DeadbandMethod::kInjected) {
    // Sweep the input over the expected band +-2.5 half-widths.
    const double offset = o.true_rate_rad_per_s + deg_per_h_to_rad_per_s(d.earth_rate_input_deg_per_h);
    if (o.from_rad_per_s == 0.0 && o.to_rad_per_s == 0.0) {
      o.from_rad_per_s = center - 2.5 * half - offset;
      o.to_rad_per_s = center + 2.5 * half - offset;
    }
    if (o.sweep_rate_rad_per_s2 == 0.0) o.sweep_rate_rad_per_s2 = lag_rate;
    return o;
  }
  const double h = deg_per_h_to_rad_per_s(d.earth_rate_horizontal_deg_per_h);
  if (o.span_deg == 0.0) {
    // A span that crosses the expected band +-3 half-widths: sin(alpha) Omega_h = 3 half.
    o.span_deg = 2.0 * std::asin(std::min(1.0, (std::abs(center) + 3.0 * half) / h)) * kDegPerRad;
  }
  // Past east the table sweeps the input at Omega_h omega: omega = S / Omega_h, within the table's range.
  if (o.table_rate_deg_per_s == 0.0) o.table_rate_deg_per_s = std::min(100.0, lag_rate / h * kDegPerRad);
  return o;
}

}  // namespace

DeadbandOptions with_defaults(const GyroConfig& c, DeadbandOptions o) {
  o = sweep_defaults(c, o);
  cap_sine_block(c, derive(c), o);
  return o;
}

bool simulation_is_noise_free(const GyroConfig& c) {
  const SuppressionMethod m = c.suppression.method;
  return c.noise.arw_deg_per_sqrt_h == 0.0 && m != SuppressionMethod::kRandomWalkModulation &&
         m != SuppressionMethod::kRandomDither;
}

DeadbandResult analyze_sweep(const GyroConfig& c, SweepRecord record, DeadbandMethod method, bool noise_free,
                             const FitObserver& observer, bool fit_ks_factor) {
  const DerivedQuantities d = derive(c);
  FOGLAB_CHECK(record.input_rad_per_s.size() == record.size() && record.output_rad_per_s.size() == record.size() &&
                   record.resets.size() == record.size(),
               "a sweep record needs input, output and resets for every block");
  DeadbandResult r;
  r.method = method;
  r.options.method = method;
  r.record = std::move(record);
  r.crosstalk_source = c.crosstalk.source;
  r.lsb_rate_rad_per_s = d.lsb_rate_rad_per_s;
  r.seed = c.noise.seed;
  r.gyro_time_s = static_cast<double>(r.record.size()) * r.record.block_s;
  if (auto band = lock_interval_rate_rad_per_s(c)) {
    r.theory_lower_rad_per_s = band->lower_rad;
    r.theory_upper_rad_per_s = band->upper_rad;
  }
  r.raw = read_zero_output(r.record);
  SweptLoopModel model(c);
  // The plateau tau/k dOmega/dt is a k > 0 loop's: a k < 0 lock chatters at the wrap with zero output, and its
  // plateau is no reading of k.
  if (const double k = k_from_plateau(r.raw, d.tau_s); scale_sign(model) > 0.0 && k > 0.0) r.k_plateau = k;
  if (const auto band = band_model(c)) {
    const double lag_scale = std::abs(r.raw.sweep_rate_rad_per_s2) * band->time_constant_s;
    r.lag_rad_per_s = scale_sign(model) > 0.0 ? lag_scale
                                              : negative_k_exit_lag(lag_scale, 2.0 * band->half_width_rad_per_s);
  }
  // White noise makes the ramp diffuse (D = sigma_phi^2 / (2 tau)); the block noise tells sigma_phi: unlocked, a
  // block's output is -(tau / K_s) dR / T_b with var dR = 2 D T_b, so D = sigma_b^2 K_s^2 T_b / (2 tau^2). Where the
  // locked ramp then spreads over more than kMinSpreadRad, the deterministic fit reads the noise's early exits from
  // lock as a narrower band: it only starts the fit of the ramp density, which models them.
  r.diffusion_rad2_per_s = noise_free ? 0.0 : ramp_diffusion(r.record, r.raw, d.sagnac_scale_s, d.tau_s);
  // A sine in the bipolar range: the regression on the ramp (ramp_regression.hpp) reads e(R) whatever the slips
  // between the range's two lock points, and its residuals give D without the sawtooth that the block differences
  // of a sine also hold (they read sigma_R 1.7x high on docs/self-test.md's gyro).
  const std::optional<RampRegression> regression = sine_ramp_regression(c, r.record, noise_free, fit_ks_factor, d);
  if (regression) r.diffusion_rad2_per_s = regression->diffusion_rad2_per_s;
  if (regression &&
      model.locked_spread_rad(r.diffusion_rad2_per_s, regression->amplitude_rad) >= SweptLoopModel::kMinSpreadRad) {
    r.fit = regression_fit(*regression, r.record);
    r.fit_model = FitModel::kRampRegression;
  } else {
    const FitWindow window = fit_window(model, r, d.sagnac_scale_s, d.tau_s);
    const std::vector<FitStart> starts =
        fit_starts(model, r.record, r.raw, r.k_plateau.value_or(0.0), window, fit_ks_factor);
    const SweptModelParams start = starts.empty() ? SweptModelParams{} : starts.front().params;
    const bool noisy = start.scale != 0.0 &&
                       model.locked_spread_rad(r.diffusion_rad2_per_s, start.scale) >= SweptLoopModel::kMinSpreadRad;
    if (noisy && !regression && reads_by_ramp_regression(c, noise_free, fit_ks_factor)) {
      r.warnings.push_back(long_block_warning(c, d, r.record.block_s));
    }
    const int passes = noisy ? 2 : 1;
    const auto pass = [&](std::string_view what, int index) -> std::function<void(int)> {
      if (!observer) return {};
      return [&observer, what, index, passes](int i) { observer({what, passes > 1 ? "pass" : "", index, passes, i}); };
    };
    if (r.raw.found && start.scale != 0.0) {
      r.fit = fit_from_starts(model, r.record, starts, window, r.raw.noise_rad_per_s, noisy ? 20 : 100,
                              pass("the swept loop", 1), fit_ks_factor);
    }
    if (noisy && r.fit.params.scale * scale_sign(model) > 0.0 && std::isfinite(r.fit.params.scale)) {
      const std::function<void(int)> noise_aware = pass("the noise-aware model", 2);
      if (noise_aware) noise_aware(0);  // sizing the density model's time steps takes a few predictions
      model.set_diffusion(r.diffusion_rad2_per_s, r.fit.params.scale);
      model.prepare_schedule(r.record, r.fit.window.first, r.fit.window.last, r.fit.window.initial_ramp_rad,
                             r.fit.params);
      r.fit = fit_swept_model(model, r.record, r.fit.params, r.fit.window, r.raw.noise_rad_per_s, 30, noise_aware,
                              fit_ks_factor);
      r.fit_model = FitModel::kNoiseAware;
      model.set_diffusion(r.diffusion_rad2_per_s, r.fit.params.scale);  // for the exit time's spread below
    }
  }
  r.locked_spread_rad = model.locked_spread_rad(r.diffusion_rad2_per_s, r.fit.params.scale);
  // The ARW the record's noise shows: sigma_phi = sqrt(2 D tau) per transit time, N = sigma_phi sqrt(tau) / K_s.
  r.arw_estimate_deg_per_sqrt_h =
      std::sqrt(2.0 * r.diffusion_rad2_per_s * d.tau_s) * std::sqrt(d.tau_s) / d.sagnac_scale_s * kDegPerRad * 60.0;
  judge_fit(r, model, noise_free, fit_ks_factor);
  if (r.fit_ok) {
    r.lower_rad_per_s = r.fit_lower_rad_per_s;
    r.upper_rad_per_s = r.fit_upper_rad_per_s;
    r.source = BandSource::kFit;
  } else {
    r.lower_rad_per_s = r.raw.lower_rad_per_s;
    r.upper_rad_per_s = r.raw.upper_rad_per_s;
    r.source = r.raw.found ? BandSource::kZeroOutput : BandSource::kNone;
  }
  // k: the fit's for the linear model; otherwise the linear k of the same band width in this architecture.
  if (c.crosstalk.model == CrosstalkModel::kLinear && r.fit_ok) {
    r.k_estimate = r.fit.params.scale;
  } else {
    const double width_phase = (r.upper_rad_per_s - r.lower_rad_per_s) * d.sagnac_scale_s;
    r.k_estimate = width_phase > 0.0 ? scale_sign(model) * width_phase / ramp_range_rad(c.loop.ramp_reset) : 0.0;
  }
  fill_uncertainty(r, c, d);
  return r;
}

namespace {

// A sweep that cannot contain the closed-form band cannot measure it: the injected sweep's input range, or the input
// range the turntable's span reaches (a table turning about the vertical reaches at most the horizontal earth rate).
void check_band_reachable(const GyroConfig& c, const DeadbandOptions& o) {
  const std::optional<BandModel> band = band_model(c);
  if (!band) return;
  const double lower = band->center_rad_per_s - band->half_width_rad_per_s;
  const double upper = band->center_rad_per_s + band->half_width_rad_per_s;
  const auto dph = [](double x) { return rad_per_s_to_deg_per_h(x); };
  if (o.method == DeadbandMethod::kInjected) {
    const double offset = o.true_rate_rad_per_s + derive(c).earth_rate_input_rad_per_s;
    const double lo = std::min(o.from_rad_per_s, o.to_rad_per_s) + offset;
    const double hi = std::max(o.from_rad_per_s, o.to_rad_per_s) + offset;
    if (!(lo < lower && hi > upper)) {
      throw InputError(fmt::format("--from/--to: the sweep's input [{:.6g}, {:.6g}] deg/h (with the true and the earth "
                                   "rate) does not contain the gyro's band [{:.6g}, {:.6g}] deg/h (closed form)",
                                   dph(lo), dph(hi), dph(lower), dph(upper)));
    }
    return;
  }
  const TurntableRate table(c.site.latitude_deg, 90.0 - 0.5 * o.span_deg, o.table_rate_deg_per_s,
                            o.tilt_deg + c.mount.axis_elevation_deg);
  const double a = table.at(0.0);
  const double b = table.at(o.span_deg / o.table_rate_deg_per_s);
  if (!(std::min(a, b) < lower && std::max(a, b) > upper)) {
    const double omega_h = deg_per_h_to_rad_per_s(derive(c).earth_rate_horizontal_deg_per_h);
    const bool never = !(std::max(std::abs(lower), std::abs(upper)) < omega_h);
    throw InputError(fmt::format("--method turntable: the table's input [{:.6g}, {:.6g}] deg/h does not contain the "
                                 "gyro's band [{:.6g}, {:.6g}] deg/h (closed form){}",
                                 dph(std::min(a, b)), dph(std::max(a, b)), dph(lower), dph(upper),
                                 never ? fmt::format("; no span can: the horizontal earth rate is {:.6g} deg/h, use "
                                                     "--method injected", dph(omega_h))
                                       : std::string("; widen --span")));
  }
}

}  // namespace

double sweep_duration_s(const DeadbandOptions& o) {
  return o.method == DeadbandMethod::kInjected ? std::abs(o.to_rad_per_s - o.from_rad_per_s) / o.sweep_rate_rad_per_s2
                                               : o.span_deg / o.table_rate_deg_per_s;
}

void check_deadband_options(const GyroConfig& c, const DeadbandOptions& o) {
  const DerivedQuantities d = derive(c);
  const bool injected = o.method == DeadbandMethod::kInjected;
  if (injected) {
    if (!(o.sweep_rate_rad_per_s2 > 0.0) || !std::isfinite(o.sweep_rate_rad_per_s2)) {
      throw InputError("--sweep-rate: must be positive ((deg/h)/s)");
    }
    if (o.from_rad_per_s == o.to_rad_per_s) throw InputError("--from and --to: must differ");
    // The sweep's ends, with the true rate and the earth rate, inside the loop's unambiguous range (drive_block.hpp).
    const double offset = o.true_rate_rad_per_s + d.earth_rate_input_rad_per_s;
    for (const double end : {o.from_rad_per_s, o.to_rad_per_s}) {
      check_input_rate(end + offset, c,
                       fmt::format("--from/--to: the sweep's end ({:.6g} deg/h with the true and the earth rate)",
                                   rad_per_s_to_deg_per_h(end + offset)));
    }
  } else if (!(o.table_rate_deg_per_s > 0.0) || !(o.span_deg > 0.0)) {
    throw InputError("--table-rate and --span: must be positive");
  }
  check_band_reachable(c, o);
  const char* option = injected ? "--sweep-rate" : "--table-rate";
  const double sweep_s = sweep_duration_s(o);
  if (!(sweep_s <= 1e7)) {
    throw InputError(fmt::format("{}: the sweep would last {:.6g} s of gyro time; at most 1e7 s", option, sweep_s));
  }
  // A block holds whole output samples (at least one), and the record at least 16 blocks for the fit.
  if (o.block_s != 0.0 && (!(o.block_s >= d.output_period_s) || !(o.block_s <= sweep_s / 16.0))) {
    throw InputError(fmt::format("--block: must lie in [{:.6g}, {:.6g}] s (one output sample to 1/16 of the {:.6g} s "
                                 "sweep)",
                                 d.output_period_s, sweep_s / 16.0, sweep_s));
  }
}

DeadbandResult run_deadband(const GyroConfig& c, const DeadbandOptions& options) {
  const DeadbandOptions o = with_defaults(c, options);
  PhaseEngineOptions engine_options;
  RateSourcePtr applied;
  double duration = 0.0;
  std::shared_ptr<const TurntableRate> table;
  check_deadband_options(c, o);
  if (o.method == DeadbandMethod::kInjected) {
    auto sweep = std::make_shared<SweepRate>(o.from_rad_per_s, o.to_rad_per_s, o.sweep_rate_rad_per_s2);
    duration = sweep->duration_s();
    engine_options.injected_rate = sweep;
    applied = std::make_shared<ConstantRate>(o.true_rate_rad_per_s);
  } else {
    table = std::make_shared<TurntableRate>(c.site.latitude_deg, 90.0 - 0.5 * o.span_deg, o.table_rate_deg_per_s,
                                            o.tilt_deg + c.mount.axis_elevation_deg);
    applied = table;
    engine_options.include_earth_rate = false;
    duration = o.span_deg / o.table_rate_deg_per_s;
  }
  SweepRecord rec;
  double gyro_time_s = 0.0;
  if (o.engine == EngineKind::kSample) {
    SampleEngine engine(c, applied, {.include_earth_rate = engine_options.include_earth_rate,
                                     .injected_rate = engine_options.injected_rate});
    rec = record_sweep(engine, duration, o);
    gyro_time_s = engine.time_s();
  } else {
    PhaseEngine engine(c, applied, engine_options);
    rec = record_sweep(engine, duration, o);
    gyro_time_s = engine.time_s();
  }
  DeadbandResult r = analyze_sweep(c, std::move(rec), o.method, simulation_is_noise_free(c), o.fit_progress);
  r.gyro_time_s = gyro_time_s;
  r.options = o;
  r.options.progress = nullptr;
  r.options.fit_progress = nullptr;
  if (r.source == BandSource::kNone) {
    const bool never = c.crosstalk.model == CrosstalkModel::kLinear && c.crosstalk.k < 0.0 &&
                       c.loop.ramp_reset == RampReset::kBipolar;
    r.warnings.push_back(std::string("no zero-output interval in the swept range: no band was found") +
                         (never ? " (a k < 0 loop never locks on a bipolar ramp)" : ""));
  } else if (r.source != BandSource::kFit) {
    // The best estimate is then only the model-free reading, which noise and the sweep's lag shift: say so.
    r.warnings.push_back(fmt::format("the swept-model fit failed{}; the band reported is the {} reading (a slower "
                                     "sweep or a wider --from/--to may let the fit converge)",
                                     r.fit_failure.empty() ? "" : ": " + r.fit_failure, enum_to_name(r.source)));
  }
  const double raw_half = 0.5 * (r.raw.upper_rad_per_s - r.raw.lower_rad_per_s);
  if (r.raw.found && r.lag_rad_per_s > 0.1 * raw_half) {
    r.warnings.push_back(fmt::format("the sweep's lag ({:.3g} deg/h) is {:.0f} % of the half width: the zero-output "
                                     "reading's exit edge is late by it (lag_corrected_* in the JSON); `foglab plan` gives a "
                                     "slower {}",
                                     rad_per_s_to_deg_per_h(r.lag_rad_per_s), 100.0 * r.lag_rad_per_s / raw_half,
                                     o.method == DeadbandMethod::kInjected ? "--sweep-rate" : "--table-rate"));
  }
  if (o.method == DeadbandMethod::kInjected) {
    if (std::string w = drive_injector_warning(c); !w.empty()) r.warnings.push_back(std::move(w));
  }
  if (o.method == DeadbandMethod::kTurntable && r.raw.found) {
    const double alpha_deg = 0.5 * (r.raw.end_s - r.raw.start_s) * o.table_rate_deg_per_s;
    r.eq10_half_width_rad_per_s = kEarthRate_rad_per_s * cos_deg(c.site.latitude_deg) * sin_deg(alpha_deg);
  }
  return r;
}

}  // namespace foglab
