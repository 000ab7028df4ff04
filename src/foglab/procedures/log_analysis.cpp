#include "foglab/procedures/log_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "foglab/analysis/zero_output_interval.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/plant/crosstalk.hpp"
#include "foglab/procedures/zero_output.hpp"

namespace foglab {
namespace {

LockArchitecture architecture_of(const AnalyzeOptions& o, const GyroConfig* gyro) {
  if (o.ramp_reset) return *o.ramp_reset;
  if (gyro) {
    switch (gyro->loop.ramp_reset) {
      case RampReset::kWrap: return LockArchitecture::kWrap;
      case RampReset::kCentered: return LockArchitecture::kCentered;
      case RampReset::kBipolar: return LockArchitecture::kBipolar;
    }
  }
  return LockArchitecture::kBipolar;
}

// A dead band is read from the output against an applied rate that crosses it: a log whose applied rate does not
// vary is no sweep (a static log is for `foglab allan`). The zero-output interval is a run of blocks around a seed
// block: at least 3 blocks.
void check_log(const SweepLog& log, const AnalyzeOptions& o) {
  FOGLAB_CHECK(log.time_s.size() == log.size() && log.applied_rad_per_s.size() == log.size() &&
                   (log.resets.empty() || log.resets.size() == log.size()),
               "a sweep log needs time, applied and output for every sample");
  if (log.size() < 30) {
    throw InputError(fmt::format("{}: {} samples; analyze needs at least 30", log.source, log.size()));
  }
  const auto [applied_min, applied_max] = std::minmax_element(log.applied_rad_per_s.begin(), log.applied_rad_per_s.end());
  if (!(*applied_max > *applied_min)) {
    throw InputError(fmt::format("{}: the applied rate is constant ({:.6g} deg/h): analyze reads a dead band from a "
                                 "sweep of the applied rate (for a static log, use foglab allan)",
                                 log.source, rad_per_s_to_deg_per_h(*applied_min)));
  }
  if (o.block_samples > 0 && o.block_samples > log.size() / 3) {
    throw InputError(fmt::format("--block: {} samples per block leave fewer than 3 blocks of the log's {} samples",
                                 o.block_samples, log.size()));
  }
}

// The log as the dead-band procedures record a sweep: block means of about 3000 blocks (procedures/sweep_record.hpp),
// with the resets per block when the log counts them. A `deadband --out` trace gives back deadband's own record.
SweepRecord record_of(const SweepLog& s) {
  const std::size_t m = std::max<std::size_t>(1, s.size() / 3000);
  SweepRecord rec;
  const double dt = (s.time_s.back() - s.time_s.front()) / static_cast<double>(s.time_s.size() - 1);
  rec.block_s = dt * static_cast<double>(m);
  const bool resets = s.resets.size() == s.size();
  for (std::size_t b = 0; b + m <= s.size(); b += m) {
    double t = 0.0, in = 0.0, out = 0.0;
    std::int64_t count = 0;
    for (std::size_t i = b; i < b + m; ++i) {
      t += s.time_s[i];
      in += s.applied_rad_per_s[i];
      out += s.output_rad_per_s[i];
      if (resets) count += s.resets[i];
    }
    rec.time_s.push_back(t / static_cast<double>(m));
    rec.input_rad_per_s.push_back(in / static_cast<double>(m));
    rec.output_rad_per_s.push_back(out / static_cast<double>(m));
    if (resets) rec.resets.push_back(count);
  }
  return rec;
}

// With a phase-domain crosstalk model: the dead-band procedures' own analysis on the record. The procedures'
// reading bounds the lock by the ramp's resets: a log without a `resets` column takes the log-only fit.
std::optional<DeadbandResult> gyro_model_analysis(const GyroConfig& config, const SweepLog& s,
                                                  const SweepRecord& record, const FitObserver& observer) {
  if (!has_phase_crosstalk(config.crosstalk) || s.size() < 64 || s.resets.size() != s.size()) return std::nullopt;
  DeadbandResult r = analyze_sweep(config, record, DeadbandMethod::kInjected, false, observer);
  if (!r.fit_ok) return std::nullopt;
  return r;
}

// The seeds of the log-only fit from the zero-output interval: the exit edge is where the lock broke less the lag
// of u behind -Omega_in (the plateau); the entry edge is near the applied rate of the last reset before lock (the
// reset period diverges at the edge).
SweptLockParams fit_guess(const SweepLog& s, std::span<const Block> blocks, const ZeroOutputInterval& zone,
                          LockArchitecture arch) {
  const double sign = zone.sweep_rate_rad_per_s2 >= 0.0 ? 1.0 : -1.0;
  const double exit_edge = (sign > 0.0 ? zone.upper_rad_per_s : zone.lower_rad_per_s) - zone.plateau_rad_per_s;
  double entry_edge = sign > 0.0 ? zone.lower_rad_per_s : zone.upper_rad_per_s;
  const SweepStart last = find_sweep_start(s.output_rad_per_s, blocks[zone.first_block].first,
                                           0.5 * (zone.upper_rad_per_s - zone.lower_rad_per_s), sign, 1);
  if (last.after_reset) entry_edge = s.applied_rad_per_s[last.first_sample - 1];
  const double lo = std::min(entry_edge, exit_edge), hi = std::max(entry_edge, exit_edge);
  SweptLockParams guess;
  const double width = hi - lo;
  guess.span_rad_per_s = std::max(arch == LockArchitecture::kBipolar ? 0.5 * width : width, deg_per_h_to_rad_per_s(1e-12));
  guess.bias_rad_per_s = arch == LockArchitecture::kWrap ? -hi : -0.5 * (hi + lo);
  const double duration = blocks[zone.first_block + zone.blocks - 1].time_s - blocks[zone.first_block].time_s;
  const double tc = zone.sweep_rate_rad_per_s2 != 0.0 ? zone.plateau_rad_per_s / zone.sweep_rate_rad_per_s2 : 0.0;
  guess.time_constant_s = tc > 0.0 && tc < duration ? tc : std::max(duration / 50.0, 1e-6);
  return guess;
}

// The log-only fit of the exact swept model, seeded by the interval. It starts after the third-, second- or last
// reset before lock: the earlier, the more the entry edge is measured, but the more the sawtooth's phase can trap
// the fit. Keep the one whose window fits best, a converged one first.
std::optional<SweptLockFit> fit_log_only(const SweepLog& s, std::span<const Block> blocks,
                                         const ZeroOutputInterval& zone, LockArchitecture arch,
                                         std::size_t block_size, const FitObserver& observer) {
  const SweptLockParams guess = fit_guess(s, blocks, zone, arch);
  const double sign = zone.sweep_rate_rad_per_s2 >= 0.0 ? 1.0 : -1.0;
  const std::size_t end = find_sweep_end(s.output_rad_per_s, blocks[zone.first_block + zone.blocks - 1].first +
                                                                 block_size - 1, guess.span_rad_per_s, sign);
  // Far blocks of ~20 T hold >= 10 reset periods down to 1.3 half-widths from a bipolar band.
  const double period = (s.time_s.back() - s.time_s.front()) / static_cast<double>(s.time_s.size() - 1);
  const auto far_block = static_cast<std::size_t>(std::max(1.0, std::round(20.0 * guess.time_constant_s / period)));
  std::vector<SweepStart> starts;
  for (int resets = 3; resets >= 1; --resets) {
    const SweepStart start = find_sweep_start(s.output_rad_per_s, blocks[zone.first_block].first, guess.span_rad_per_s, sign,
                                              resets);
    if (start.first_sample + 10 > end) continue;
    starts.push_back(start);
    if (!start.after_reset) break;
  }
  // The progress line counts the stages of all the starts' fits as one.
  int stages = 0;
  for (const SweepStart& start : starts) stages += swept_lock_fit_stages(start.first_sample, end);
  int done = 0;
  SweptLockFitObserver stage_observer;
  if (observer) {
    stage_observer = [&](int stage, int, int iterations) {
      observer({"the swept model", "stage", done + stage, stages, iterations});
    };
  }
  std::optional<SweptLockFit> fit;
  for (const SweepStart& start : starts) {
    SweptLockFit f = fit_swept_lock(s.time_s, s.applied_rad_per_s, s.output_rad_per_s, arch, guess, start, end,
                                    far_block, stage_observer);
    done += swept_lock_fit_stages(start.first_sample, end);
    // A converged fit beats one that is not (whose residual, over a shorter window, is no comparison).
    const bool better = !fit || (f.converged && !fit->converged) ||
                        (f.converged == fit->converged && f.residual_rms_rad_per_s < fit->residual_rms_rad_per_s);
    if (!f.failed && better) fit = f;
  }
  return fit;
}

// Without a band: the straight line output = (1 + eps)(applied + bias).
struct Line {
  double scale_error = 0.0;
  double bias_rad_per_s = 0.0;
};

Line fit_line(const SweepLog& s) {
  const double n = static_cast<double>(s.size());
  double ma = 0.0, my = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ma += s.applied_rad_per_s[i];
    my += s.output_rad_per_s[i];
  }
  ma /= n;
  my /= n;
  double saa = 0.0, say = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    saa += (s.applied_rad_per_s[i] - ma) * (s.applied_rad_per_s[i] - ma);
    say += (s.applied_rad_per_s[i] - ma) * (s.output_rad_per_s[i] - my);
  }
  const double gain = saa > 0.0 ? say / saa : 1.0;
  return {gain - 1.0, gain != 0.0 ? (my - gain * ma) / gain : 0.0};
}

void set_band(AnalyzeResult& r, double lower, double upper, double half_width) {
  r.lower_rad_per_s = lower;
  r.upper_rad_per_s = upper;
  r.half_width_rad_per_s = half_width;
  r.center_rad_per_s = 0.5 * (lower + upper);
}

void fill_from_model(AnalyzeResult& r, const DeadbandResult& m) {
  r.method = AnalyzeMethod::kGyroModelFit;
  set_band(r, m.lower_rad_per_s, m.upper_rad_per_s, 0.5 * (m.upper_rad_per_s - m.lower_rad_per_s));
  r.bias_rad_per_s = m.fit.params.bias_rad_per_s;
  r.scale_factor_error.reset();
  r.k_estimate = m.k_estimate;
  r.gyro_model_fit = GyroModelFitResult{m.fit.params.scale,         m.fit.scale_sd,
                                        m.fit.bias_sd_rad_per_s,     m.fit_half_width_sd_rad_per_s,
                                        m.k_estimate,                m.fit.residual_rms_rad_per_s,
                                        m.raw.from_resets};
}

void fill_from_fit(AnalyzeResult& r, const SweptLockFit& f, const DerivedQuantities* gyro) {
  r.method = AnalyzeMethod::kFit;
  set_band(r, f.lower_rad_per_s, f.upper_rad_per_s, f.half_width_rad_per_s);
  r.bias_rad_per_s = f.value.bias_rad_per_s;
  r.scale_factor_error = f.value.scale_error;
  LogFitResult out;
  out.lower_sigma_rad_per_s = f.lower_sigma_rad_per_s;
  out.upper_sigma_rad_per_s = f.upper_sigma_rad_per_s;
  out.half_width_sigma_rad_per_s = f.half_width_sigma_rad_per_s;
  out.bias_sigma_rad_per_s = f.sigma.bias_rad_per_s;
  out.scale_factor_error_sigma = f.sigma.scale_error;
  out.time_constant_s = f.value.time_constant_s;
  out.time_constant_sigma_s = f.sigma.time_constant_s;
  LogFitDetails& d = out.details;
  d.converged = f.converged;
  d.iterations = f.iterations;
  d.residual_rms_rad_per_s = f.residual_rms_rad_per_s;
  d.span_rad_per_s = f.value.span_rad_per_s;
  d.first_sample = f.start.first_sample;
  d.end_sample = f.end;
  d.samples_fitted = f.samples_fitted;
  d.far_blocks = f.far_blocks;
  d.starts = f.start.after_reset ? FitStart::kAfterReset : FitStart::kLocked;
  if (f.start.after_reset) d.reset_time_s = f.value.start_time_s;
  r.fit = out;
  if (gyro) {
    // h = 2 pi k / K_s and T = tau / k.
    r.k_estimate = f.value.span_rad_per_s * gyro->sagnac_scale_s / kTwoPi;
    r.k_from_time_constant = gyro->tau_s / f.value.time_constant_s;
  }
  r.log_fit = f;
}

// The zero-output reading of the record (procedures/zero_output.hpp), the one `deadband` reports for the same record.
// Its plateau is the median of the run's central half: standard error sqrt(pi / 2) sigma_block / sqrt(blocks).
std::optional<ZeroOutputResult> zero_output_result(const SweepRecord& record, double z, const DerivedQuantities* gyro) {
  const ZeroOutputReading reading = read_zero_output(record);
  if (!reading.found) return std::nullopt;
  ZeroOutputResult out;
  out.lower_rad_per_s = reading.lower_rad_per_s;
  out.upper_rad_per_s = reading.upper_rad_per_s;
  out.plateau_rad_per_s = reading.plateau_rad_per_s;
  out.sweep_rate_rad_per_s2 = reading.sweep_rate_rad_per_s2;
  const double run = std::round((reading.end_s - reading.start_s) / record.block_s);
  out.blocks = static_cast<std::size_t>(std::max(run, 1.0));
  const double central = std::max(1.0, run - 2.0 * std::floor(run / 4.0));
  out.plateau_se_rad_per_s = std::sqrt(kPi / 2.0) * reading.noise_rad_per_s / std::sqrt(central);
  out.z = z;
  if (gyro && reading.plateau_rad_per_s != 0.0) {
    out.k_from_plateau = gyro->tau_s * reading.sweep_rate_rad_per_s2 / reading.plateau_rad_per_s;
  }
  out.start_s = reading.start_s;
  out.end_s = reading.end_s;
  return out;
}

}  // namespace

AnalyzeResult analyze_log(const SweepLog& log, const AnalyzeOptions& options, const GyroConfig* gyro,
                          const FitObserver& observer) {
  check_log(log, options);
  AnalyzeResult r;
  r.log = log.source;
  r.samples = log.size();
  r.ramp_reset = architecture_of(options, gyro);
  r.block_size = options.block_samples > 0 ? options.block_samples : std::max<std::size_t>(1, log.size() / 400);
  r.blocks = block_averages(log.time_s, log.applied_rad_per_s, log.output_rad_per_s, r.block_size);
  const auto zone = zero_output_interval(r.blocks, options.z);
  std::optional<DerivedQuantities> derived;
  if (gyro) derived = derive(*gyro);
  const DerivedQuantities* d = derived ? &*derived : nullptr;

  // The gyro-model analysis first: when it fits, the slower log-only fit is not needed.
  const SweepRecord record = record_of(log);
  if (gyro) r.gyro_model = gyro_model_analysis(*gyro, log, record, observer);
  std::optional<SweptLockFit> fit;
  if (zone && !r.gyro_model) fit = fit_log_only(log, r.blocks, *zone, r.ramp_reset, r.block_size, observer);
  if (r.gyro_model) {
    fill_from_model(r, *r.gyro_model);
  } else if (fit) {
    fill_from_fit(r, *fit, d);
  } else {
    const Line line = fit_line(log);
    r.method = AnalyzeMethod::kLine;
    r.bias_rad_per_s = line.bias_rad_per_s;
    r.scale_factor_error = line.scale_error;
  }
  r.zero_output_interval = zero_output_result(record, options.z, d);
  return r;
}

std::vector<double> log_fit_model_curve(const SweepLog& log, const AnalyzeResult& r) {
  if (!r.log_fit) return {};
  const SweptLockFit& f = *r.log_fit;
  const std::vector<double> predicted =
      swept_lock_model(f.value, r.ramp_reset, log.time_s, log.applied_rad_per_s, f.start);
  std::vector<double> out(log.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = f.start.first_sample; i < std::min(f.end, log.size()) && !predicted.empty(); ++i) {
    out[i] = predicted[i - f.start.first_sample];
  }
  return out;
}

}  // namespace foglab
