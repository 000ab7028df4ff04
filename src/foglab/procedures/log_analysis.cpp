#include "foglab/procedures/log_analysis.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/procedures/crosstalk_sign.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/procedures/exit_lag.hpp"
#include "foglab/procedures/log_gyro.hpp"
#include "foglab/procedures/scale_factor_fit.hpp"
#include "foglab/procedures/zero_output.hpp"

namespace foglab {
namespace {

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

// The zero-output reading of the record, the one `deadband` reports for the same record. Its plateau is the median
// of the run's central half: standard error sqrt(pi / 2) sigma_block / sqrt(blocks).
ZeroOutputResult zero_output_result(const ZeroOutputReading& reading, const SweepRecord& record,
                                    const DerivedQuantities* gyro, int k_sign) {
  ZeroOutputResult out;
  out.lower_rad_per_s = reading.lower_rad_per_s;
  out.upper_rad_per_s = reading.upper_rad_per_s;
  out.plateau_rad_per_s = reading.plateau_rad_per_s;
  out.sweep_rate_rad_per_s2 = reading.sweep_rate_rad_per_s2;
  const double run = std::round((reading.end_s - reading.start_s) / record.block_s);
  out.blocks = static_cast<std::size_t>(std::max(run, 1.0));
  const double central = std::max(1.0, run - 2.0 * std::floor(run / 4.0));
  out.plateau_se_rad_per_s = std::sqrt(kPi / 2.0) * reading.noise_rad_per_s / std::sqrt(central);
  if (gyro && k_sign > 0 && reading.plateau_rad_per_s != 0.0) {  // k < 0: no plateau (the lock chatters)
    out.k_from_plateau = gyro->tau_s * reading.sweep_rate_rad_per_s2 / reading.plateau_rad_per_s;
  }
  out.start_s = reading.start_s;
  out.end_s = reading.end_s;
  return out;
}

// T from the plateau: locked, the output is T dOmega/dt (0 when the plateau is not of the sweep's sign).
double plateau_time_constant(const ZeroOutputReading& z) {
  const double t = z.sweep_rate_rad_per_s2 != 0.0 ? z.plateau_rad_per_s / z.sweep_rate_rad_per_s2 : 0.0;
  return t > 0.0 && std::isfinite(t) ? t : 0.0;
}

// T = tau / |k| of a k < 0 record, which has no plateau: every reset period holds the ramp's travel 2 pi, so the
// output's integral over it is 2 pi tau / K_s = T span (span = 2 pi |k| / K_s). Over the whole periods outside the
// locked run (between its first and last reset on each side): T = integral |y| dt / (periods span); 0 when fewer
// than 2 periods.
double time_constant_from_resets(const SweepRecord& rec, const ZeroOutputReading& raw, double span) {
  double integral = 0.0;
  double periods = 0.0;
  const auto side = [&](std::size_t a, std::size_t b) {  // blocks [a, b)
    std::size_t first = b, last = b;
    for (std::size_t i = a; i < b; ++i) {
      if (rec.resets[i] == 0) continue;
      if (first == b) first = i;
      last = i;
      periods += first == i ? 0.0 : static_cast<double>(rec.resets[i]);
    }
    for (std::size_t i = first + 1; first < b && i <= last; ++i) integral += std::abs(rec.output_rad_per_s[i]) * rec.block_s;
  };
  side(0, raw.core_first);
  side(raw.core_last, rec.size());
  return periods >= 2.0 && span > 0.0 ? integral / (periods * span) : 0.0;
}

// The procedures' analysis on the stand-in gyro of the log (log_gyro.hpp), its K_s fitted too.
DeadbandResult stand_in_analysis(const SweepRecord& record, const GyroConfig& stand_in, const FitObserver& observer) {
  return analyze_sweep(stand_in, record, DeadbandMethod::kInjected, /*noise_free=*/false, observer,
                       /*fit_ks_factor=*/true);
}

void fill_fit(AnalyzeResult& out, const DeadbandResult& m, double plateau_tc) {
  LogFitResult f;
  f.ok = m.fit_ok;
  f.failure = m.fit_failure;
  f.model = m.fit_model;
  f.iterations = m.fit.iterations;
  f.residual_rms_rad_per_s = m.fit.residual_rms_rad_per_s;
  const SweepRecord& rec = m.record;
  if (rec.size() > 0 && m.fit.window.last > m.fit.window.first) {
    f.window_start_s = rec.time_s[m.fit.window.first] - 0.5 * rec.block_s;
    f.window_end_s = rec.time_s[m.fit.window.last - 1] + 0.5 * rec.block_s;
  }
  f.arw_estimate_deg_per_sqrt_h = m.arw_estimate_deg_per_sqrt_h;
  f.plateau_time_constant_s = plateau_tc;
  f.ks_factor = m.fit.params.ks_factor;
  out.fit = f;
}

// The band, bias and T of the procedures' analysis with their sds (T = tau / s of the stand-in, s its fitted scale).
void fill_band(AnalyzeResult& out, const DeadbandResult& m) {
  out.method = m.source == BandSource::kFit ? AnalyzeMethod::kFit : AnalyzeMethod::kZeroOutput;
  const double half = m.half_width_rad_per_s();
  out.lower_rad_per_s = m.lower_rad_per_s;
  out.upper_rad_per_s = m.upper_rad_per_s;
  out.half_width_rad_per_s = half;
  out.center_rad_per_s = m.center_rad_per_s();
  out.bias_rad_per_s = -m.center_rad_per_s();
  out.half_width_sd_rad_per_s = m.half_width_sd_rad_per_s;
  out.center_sd_rad_per_s = m.center_sd_rad_per_s;
  out.lower_sd_rad_per_s = m.lower_sd_rad_per_s;
  out.upper_sd_rad_per_s = m.upper_sd_rad_per_s;
  out.bias_sd_rad_per_s = m.center_sd_rad_per_s;
  if (m.time_constant_s > 0.0) {
    out.time_constant_s = m.time_constant_s;
    out.time_constant_sd_s = m.time_constant_sd_s;
  }
  out.resolved = m.resolved;
}

void fill_record(AnalyzeResult& out, const SweepLog& log, const LogRecord& lr) {
  out.record_block_s = lr.record.block_s;
  out.record_blocks = lr.record.size();
  out.resets = lr.resets;
  out.segment_start_s = log.time_s[lr.first_sample];
  out.segment_end_s = log.time_s[lr.end_sample - 1];
  out.gaps = lr.gaps;
  if (!lr.gaps.empty()) {
    out.warnings.push_back(fmt::format("the time column has {} gap(s) (the largest from {:.9g} s); no block spans "
                                       "one: the analysis reads the longest stretch without one, {:.9g} to {:.9g} s",
                                       lr.gaps.size(), lr.gaps.front().start_s, out.segment_start_s,
                                       out.segment_end_s));
  }
  if (lr.resets == ResetSource::kNone) {
    out.warnings.push_back("the log has no resets column and its noise hides the output's reset jumps: the "
                           "zero-output reading uses the output's slope and the fit the whole record");
  }
}

// One pass of the band's analysis on the log: the record, its zero-output reading, the procedures' analysis on the
// stand-in gyro and the scale-factor error from the linear part.
struct BandPass {
  LogRecord record;
  ZeroOutputReading raw;
  CrosstalkSignReading sign_reading;
  int k_sign = 1;                     // the gyro config's, else the record's
  RampReset arch = RampReset::kBipolar;  // the one analysed: a k < 0 record is no bipolar loop's (it never locks)
  double plateau_tc = 0.0;
  GyroConfig stand_in;
  std::optional<DeadbandResult> analysis;
  std::optional<ScaleFactorFit> eps;
};

BandPass band_pass(const SweepLog& log, RampReset arch, int config_sign, const FitObserver& observer) {
  BandPass p;
  p.record = record_of_log(log);
  p.raw = read_zero_output(p.record.record);
  p.sign_reading = read_crosstalk_sign(p.record.record, p.raw.noise_rad_per_s);
  p.k_sign = config_sign != 0 ? config_sign : p.sign_reading.sign;
  p.arch = p.k_sign < 0 && arch == RampReset::kBipolar ? RampReset::kWrap : arch;
  p.plateau_tc = p.k_sign > 0 ? plateau_time_constant(p.raw) : 0.0;
  if (!p.raw.found) return p;
  // The stand-in's start: T from the plateau (k < 0: from the reset periods; else a fiftieth of the locked run), h
  // the reading's less half its exit lag (negative_k_exit_lag for k < 0).
  const ZeroOutputReading& raw = p.raw;
  const double raw_half = 0.5 * (raw.upper_rad_per_s - raw.lower_rad_per_s);
  const double s_abs = std::abs(raw.sweep_rate_rad_per_s2);
  double tc0 = p.k_sign > 0 ? p.plateau_tc : time_constant_from_resets(p.record.record, raw, 2.0 * raw_half);
  if (!(tc0 > 0.0)) tc0 = std::max(p.record.record.block_s, (raw.end_s - raw.start_s) / 50.0);
  const double lag = p.k_sign > 0 ? s_abs * tc0 : negative_k_exit_lag(s_abs * tc0, 2.0 * raw_half);
  const double half0 = std::max(0.25 * raw_half, raw_half - 0.5 * lag);
  p.stand_in = log_gyro(p.arch, half0, tc0, p.k_sign);
  p.analysis = stand_in_analysis(p.record.record, p.stand_in, observer);
  const DeadbandResult& m = *p.analysis;
  const double tc = m.time_constant_s > 0.0 ? m.time_constant_s : tc0;
  const auto eps_at = [&](double half) {
    // Omega_in = applied + the loop's bias, which puts the band where the architecture has it.
    const double bias = band_center_in_loop_rad_per_s(half, p.arch, p.k_sign) - m.center_rad_per_s();
    return fit_scale_factor(log, p.record.reset_samples, p.record.record, half, bias, tc, p.arch, p.k_sign);
  };
  p.eps = eps_at(m.half_width_rad_per_s());
  // m(W) moves with h (by about h / 2 far from a bipolar band): the band's sd is eps's too, added in quadrature.
  const double sd_h = m.half_width_sd_rad_per_s;
  const auto hi = eps_at(m.half_width_rad_per_s() + sd_h);
  const auto lo = eps_at(std::max(0.5 * m.half_width_rad_per_s(), m.half_width_rad_per_s() - sd_h));
  if (p.eps && hi && lo) p.eps->error_sd = std::hypot(p.eps->error_sd, 0.5 * (hi->error - lo->error));
  return p;
}

// k's sign from a linear gyro config (0: none, read it from the record).
int config_k_sign(const GyroConfig* gyro) {
  if (!gyro || gyro->crosstalk.model != CrosstalkModel::kLinear || gyro->crosstalk.k == 0.0) return 0;
  return gyro->crosstalk.k < 0.0 ? -1 : 1;
}

// What the reader should know of k's sign: how the record tells it, and the architecture a k < 0 record forces.
void note_k_sign(AnalyzeResult& r, const BandPass& p, RampReset asked, int config_sign) {
  r.k_sign = p.k_sign;
  r.ramp_reset = p.arch;
  const CrosstalkSignReading& s = p.sign_reading;
  if (config_sign != 0 && s.sign != config_sign && std::max(s.votes_negative, s.votes_positive) >= 3) {
    r.warnings.push_back(fmt::format("the gyro config's k is {} but the output's jumps at resets go {} zero ({} of {} "
                                     "resets): the log may not be this gyro's",
                                     config_sign < 0 ? "negative" : "positive", s.sign < 0 ? "toward" : "away from",
                                     std::max(s.votes_negative, s.votes_positive), s.votes_negative + s.votes_positive));
  }
  if (p.k_sign > 0 || !p.raw.found) return;
  if (config_sign == 0) {
    r.warnings.push_back(fmt::format("k < 0: the output jumps toward zero at {} of {} resets (k > 0 jumps away from "
                                     "it) and the locked output has no plateau (the ramp chatters across the wrap)",
                                     s.votes_negative, s.votes_negative + s.votes_positive));
  }
  if (asked != p.arch) {
    r.warnings.push_back("ramp reset read as wrap: a k < 0 loop never locks on a bipolar ramp; a wrap and a centered "
                         "ramp give the same band in applied rate (--ramp-reset centered for the other)");
  }
}

// The log with its output divided by 1 + eps.
SweepLog rescaled(const SweepLog& log, double eps) {
  SweepLog out = log;
  for (double& y : out.output_rad_per_s) y /= 1.0 + eps;
  return out;
}

}  // namespace

AnalyzeResult analyze_log(const SweepLog& log, const AnalyzeOptions& options, const GyroConfig* gyro,
                          const FitObserver& observer) {
  check_log(log, options);
  AnalyzeResult r;
  r.log = log.source;
  r.samples = log.size();
  r.ramp_reset = options.ramp_reset ? *options.ramp_reset : gyro ? gyro->loop.ramp_reset : RampReset::kBipolar;
  r.block_size = options.block_samples > 0 ? options.block_samples : std::max<std::size_t>(1, log.size() / 400);
  r.blocks = block_averages(log.time_s, log.applied_rad_per_s, log.output_rad_per_s, r.block_size);
  std::optional<DerivedQuantities> derived;
  if (gyro) derived = derive(*gyro);
  const DerivedQuantities* d = derived ? &*derived : nullptr;

  if (!log.assumed.empty()) r.warnings.push_back(log.assumed);
  const int config_sign = config_k_sign(gyro);
  BandPass pass = band_pass(log, r.ramp_reset, config_sign, observer);
  // A scale-factor error beyond 3 of its sds scales the plateau and the sawtooth the band is fitted to: the band is
  // read again from the output divided by 1 + eps, and eps is the product of the two passes' (1 + eps).
  double eps_first = 0.0;
  const bool noisy = pass.analysis && pass.analysis->fit_model == FitModel::kNoiseAware;
  if (pass.eps && !noisy && std::abs(pass.eps->error) > 3.0 * pass.eps->error_sd) {
    eps_first = pass.eps->error;
    BandPass second = band_pass(rescaled(log, eps_first), r.ramp_reset, pass.k_sign, observer);
    if (second.analysis && second.analysis->source == BandSource::kFit) pass = std::move(second);
    else eps_first = 0.0;
  }
  fill_record(r, log, pass.record);
  note_k_sign(r, pass, r.ramp_reset, config_sign);
  r.found = pass.raw.found;
  if (!pass.raw.found) {
    const Line line = fit_line(log);
    r.method = AnalyzeMethod::kLine;
    r.bias_rad_per_s = line.bias_rad_per_s;
    r.scale_factor_error = line.scale_error;
    return r;
  }
  r.zero_output_interval = zero_output_result(pass.raw, pass.record.record, d, pass.k_sign);
  const DeadbandResult& m = *pass.analysis;
  fill_fit(r, m, pass.plateau_tc);
  fill_band(r, m);
  if (pass.eps) {
    r.scale_factor_error = (1.0 + eps_first) * (1.0 + pass.eps->error) - 1.0;
    r.scale_factor_error_sd = (1.0 + eps_first) * pass.eps->error_sd;
  }
  if (d && r.time_constant_s) {
    r.k_estimate = pass.k_sign * d->tau_s / *r.time_constant_s;
    r.k_sd = std::abs(*r.k_estimate) * r.time_constant_sd_s.value_or(0.0) / *r.time_constant_s;
  }
  if (m.source != BandSource::kFit) {
    r.warnings.push_back(fmt::format("the swept-model fit failed{}; the band reported is the zero-output reading",
                                     m.fit_failure.empty() ? "" : ": " + m.fit_failure));
  }
  r.procedure = std::move(pass.analysis);
  r.stand_in = std::move(pass.stand_in);
  return r;
}

}  // namespace foglab
