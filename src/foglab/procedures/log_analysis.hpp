// The analysis of a recorded rate sweep (`foglab analyze`, the Python package): dead band, bias, scale-factor error
// and the loop's time constant T = tau/k from the log's samples (analysis/sweep_log.hpp), all in SI units, with or
// without a gyro config. One analysis, the dead-band procedures' own:
//   1. the log as the procedures record a sweep (procedures/log_record.hpp: about 3000 blocks of time, no block across
//      a gap, resets from the log or its output's jumps);
//   2. the model-free zero-output reading of that record (procedures/zero_output.hpp), the one `deadband` reports for
//      the same record; its plateau gives T = plateau / (dOmega/dt) (locked, the output is T dOmega/dt);
//   3. the procedures' noise-aware windowed fit (procedures/deadband_procedure.hpp analyze_sweep) on a stand-in gyro
//      built from the log alone (procedures/log_gyro.hpp): linear crosstalk whose tau/k is the plateau's T and whose
//      band is the reading's less its exit lag. In rate units the swept loop depends on h and T only
//      (du/dt = -(Omega_in + u) / T, u reset by the span h), so the stand-in's own tau and K_s drop out of every
//      result; the fit frees K_s beside k and the bias (SweptModelParams::ks_factor), so h and T = tau / k are
//      fitted apart, with the fit's sds (T's from the scale's, the band's from the span s / g's);
//   4. the scale-factor error eps from the linear part outside the band (procedures/scale_factor_fit.hpp), its sd
//      with the band's share; an eps beyond 3 sds on a noiseless record is divided out of the output and steps 1-4
//      run again (eps then the product of the two passes' 1 + eps).
// A gyro config adds k = tau / T (with its sd), the size of an LSB (--units lsb) and a latitude (a turntable log);
// its ramp architecture is the default of --ramp-reset. Without a zero-output reading: the straight line
// output = (1 + eps)(applied + bias).
// bias is the input-equivalent offset inside the loop (Omega_in = applied + bias), so the band is centred on -bias.
// The result's visit() lists the fields of `foglab analyze --json` (SPEC.md) in their order and units.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "foglab/analysis/block_average.hpp"
#include "foglab/analysis/sweep_log.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/core/fit_progress.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/procedures/deadband_result.hpp"
#include "foglab/procedures/log_record.hpp"

namespace foglab {

// Where the reported band comes from: the swept-model fit, else the model-free reading, else no band.
enum class AnalyzeMethod { kFit, kZeroOutput, kLine };
inline constexpr std::array kAnalyzeMethodNames{
    std::pair{std::string_view("fit"), AnalyzeMethod::kFit},
    std::pair{std::string_view("zero-output"), AnalyzeMethod::kZeroOutput},
    std::pair{std::string_view("line (no zero-output interval found)"), AnalyzeMethod::kLine}};
constexpr EnumNames<AnalyzeMethod> enum_names(AnalyzeMethod) { return kAnalyzeMethodNames; }

struct AnalyzeOptions {
  std::optional<RampReset> ramp_reset;  // default: the gyro's, else bipolar
  std::size_t block_samples = 0;        // samples per block of the displayed block averages; 0: 1/400 of the log
};

// The zero-output reading (procedures/zero_output.hpp) as the JSON's "zero_output_interval": deadband's own for the
// same record.
struct ZeroOutputResult {
  double lower_rad_per_s = 0.0;  // applied rate at the locked run's ends
  double upper_rad_per_s = 0.0;
  double plateau_rad_per_s = 0.0;
  double plateau_se_rad_per_s = 0.0;  // of the median: sqrt(pi / 2) sigma_block / sqrt(central blocks)
  double sweep_rate_rad_per_s2 = 0.0;
  std::size_t blocks = 0;                // record blocks in the run
  std::optional<double> k_from_plateau;  // with a gyro config: tau (dOmega/dt) / plateau
  double start_s = 0.0;                  // when the run begins and ends
  double end_s = 0.0;

  template <class V>
  void visit(V& v) const {
    constexpr double r = kDegPerHPerRadPerS;
    v("lower_deg_per_h", lower_rad_per_s, {.doc = "zero-output interval, lower", .scale = r, .unit = "deg/h",
                                           .summary = true});
    v("upper_deg_per_h", upper_rad_per_s, {.doc = "zero-output interval, upper", .scale = r, .unit = "deg/h",
                                           .summary = true});
    v("plateau_deg_per_h", plateau_rad_per_s, {.doc = "plateau", .scale = r, .unit = "deg/h", .summary = true,
                                               .digits = 4});
    v("plateau_se_deg_per_h", plateau_se_rad_per_s, {.doc = "plateau standard error", .scale = r, .unit = "deg/h"});
    v("sweep_rate_deg_per_h_per_s", sweep_rate_rad_per_s2, {.doc = "sweep rate", .scale = r, .unit = "(deg/h)/s"});
    v("blocks", blocks, {.doc = "locked blocks"});
    v("start_s", start_s, {.doc = "zero output from", .unit = "s"});
    v("end_s", end_s, {.doc = "zero output to", .unit = "s"});
    if (k_from_plateau) v("k_from_plateau", *k_from_plateau, {.doc = "k from the plateau"});
  }
};

// The swept-model fit of the log (the procedures' analyze_sweep on the stand-in gyro), as the JSON's "fit".
struct LogFitResult {
  bool ok = false;
  std::string failure;  // why the fit is no measurement
  FitModel model = FitModel::kDeterministic;
  int iterations = 0;
  double residual_rms_rad_per_s = 0.0;
  double window_start_s = 0.0;
  double window_end_s = 0.0;
  double arw_estimate_deg_per_sqrt_h = 0.0;  // the white noise the record shows (the same for every stand-in)
  double plateau_time_constant_s = 0.0;      // T = plateau / sweep rate, the stand-in's tau / k
  double ks_factor = 1.0;                    // the fitted K_s over the stand-in's

  template <class V>
  void visit(V& v) const {
    constexpr double r = kDegPerHPerRadPerS;
    v("ok", ok, {.doc = "swept-model fit ok", .summary = true});
    if (!failure.empty()) v("failure", failure, {.doc = "fit failed", .summary = true});
    v("model", model, {.doc = "fit model", .summary = ok});
    v("iterations", iterations, {});
    v("residual_rms_deg_per_h", residual_rms_rad_per_s, {.doc = "fit residual rms", .scale = r, .unit = "deg/h"});
    v("window_start_s", window_start_s, {.unit = "s"});
    v("window_end_s", window_end_s, {.unit = "s"});
    v("arw_estimate_deg_per_sqrt_h", arw_estimate_deg_per_sqrt_h, {.doc = "ARW the record shows",
                                                                   .unit = "deg/sqrt(h)"});
    v("plateau_time_constant_s", plateau_time_constant_s, {.doc = "T from the plateau", .unit = "s"});
    v("ks_factor", ks_factor, {.doc = "fitted K_s / stand-in's"});
  }
};

struct AnalyzeResult {
  std::string log;
  std::size_t samples = 0;
  RampReset ramp_reset = RampReset::kBipolar;
  AnalyzeMethod method = AnalyzeMethod::kLine;
  bool found = false;     // a zero-output interval
  bool resolved = false;  // found, with the half width's sd at most a third of the half width
  // The best estimate of the static band (applied rate) with its sds; empty for the straight line.
  std::optional<double> lower_rad_per_s, upper_rad_per_s, half_width_rad_per_s, center_rad_per_s;
  std::optional<double> lower_sd_rad_per_s, upper_sd_rad_per_s, half_width_sd_rad_per_s, center_sd_rad_per_s;
  double bias_rad_per_s = 0.0;
  std::optional<double> bias_sd_rad_per_s;
  std::optional<double> scale_factor_error;  // ratio; empty when the log has too little of its linear part
  std::optional<double> scale_factor_error_sd;
  std::optional<double> time_constant_s;  // T = tau / k
  std::optional<double> time_constant_sd_s;
  // +1, or -1 for a k < 0 loop (a lock across the wrap): the gyro config's (linear), else the record's
  // (procedures/crosstalk_sign.hpp: the output's jumps at resets go toward zero).
  int k_sign = 1;
  std::optional<double> k_estimate;  // with a gyro config: k_sign tau / T
  std::optional<double> k_sd;
  std::optional<LogFitResult> fit;
  std::optional<ZeroOutputResult> zero_output_interval;
  // How the log became the record (procedures/log_record.hpp).
  double record_block_s = 0.0;
  std::size_t record_blocks = 0;
  ResetSource resets = ResetSource::kNone;
  double segment_start_s = 0.0;
  double segment_end_s = 0.0;
  std::vector<LogGap> gaps;
  std::vector<std::string> warnings;
  // The displayed block averages (--block).
  std::size_t block_size = 0;
  std::vector<Block> blocks;  // rad/s

  // Not in the JSON: the procedures' analysis and the stand-in gyro it ran on (the report's charts).
  std::optional<DeadbandResult> procedure;
  std::optional<GyroConfig> stand_in;

  template <class V>
  void visit(V& v) const;
};

// Throws InputError (naming log.source) for fewer than 30 samples, a constant applied rate, or blocks of
// options.block_samples that leave fewer than 3 of them. gyro: optional (nullptr: the log alone). observer (may be
// empty) follows the fits of the procedures' analysis (analyze_sweep's passes; again when a scale-factor error is
// divided out).
AnalyzeResult analyze_log(const SweepLog& log, const AnalyzeOptions& options, const GyroConfig* gyro,
                          const FitObserver& observer = {});

template <class V>
void AnalyzeResult::visit(V& v) const {
  using deadband_result_detail::with_sd;
  constexpr double r = kDegPerHPerRadPerS;
  const auto rate = [](std::string_view doc, bool summary) { return deg_per_h(doc, summary, 5); };
  const auto sd_of = [](const std::optional<double>& x) { return x ? *x : -1.0; };
  v("log", log, {.doc = "log", .summary = true});
  v("samples", samples, {.doc = "samples", .summary = true});
  v("ramp_reset", ramp_reset, {.doc = "ramp reset", .summary = true});
  v("method", method, {.doc = "band read from", .summary = true});
  v("found", found, {.doc = "zero output found", .summary = !found});
  v("resolved", resolved, {.doc = "band resolved"});
  // The text's verdict: a band whose sd exceeds a third of its half width is "not resolved", whatever its digits.
  const std::string reading = !found ? "no zero-output interval" : resolved ? "resolved" : "not resolved (sd > h/3)";
  v("reading", reading, {.doc = "dead band", .summary = true});
  v("lower_deg_per_h", lower_rad_per_s, with_sd(rate("static band, lower", true), sd_of(lower_sd_rad_per_s)));
  v("upper_deg_per_h", upper_rad_per_s, with_sd(rate("static band, upper", true), sd_of(upper_sd_rad_per_s)));
  v("half_width_deg_per_h", half_width_rad_per_s,
    with_sd(rate("half width", true), sd_of(half_width_sd_rad_per_s)));
  v("center_deg_per_h", center_rad_per_s, with_sd(rate("center", true), sd_of(center_sd_rad_per_s)));
  v("lower_sd_deg_per_h", lower_sd_rad_per_s, rate("sd of the lower edge", false));
  v("upper_sd_deg_per_h", upper_sd_rad_per_s, rate("sd of the upper edge", false));
  v("half_width_sd_deg_per_h", half_width_sd_rad_per_s, rate("sd of the half width", false));
  v("center_sd_deg_per_h", center_sd_rad_per_s, rate("sd of the center", false));
  v("bias_deg_per_h", bias_rad_per_s, with_sd(rate("bias (input-equivalent)", true), sd_of(bias_sd_rad_per_s)));
  v("bias_sd_deg_per_h", bias_sd_rad_per_s, rate("sd of the bias", false));
  v("scale_factor_error_ppm", scale_factor_error,
    with_sd({.doc = "scale-factor error", .scale = 1e6, .unit = "ppm", .summary = true, .digits = 4},
            sd_of(scale_factor_error_sd)));
  v("scale_factor_error_sd_ppm", scale_factor_error_sd, {.doc = "sd of the scale-factor error", .scale = 1e6,
                                                         .unit = "ppm"});
  v("time_constant_s", time_constant_s,
    with_sd({.doc = "tau/k (loop time constant)", .unit = "s", .summary = true, .digits = 5},
            sd_of(time_constant_sd_s)));
  v("time_constant_sd_s", time_constant_sd_s, {.doc = "sd of tau/k", .unit = "s"});
  v("k_sign", k_sign, {.doc = "sign of k", .summary = k_sign < 0});
  v("k_estimate", k_estimate, with_sd({.doc = "k = +-tau/T (--gyro)", .summary = k_estimate.has_value(), .digits = 5},
                                      sd_of(k_sd)));
  v("k_sd", k_sd, {.doc = "sd of k"});
  v("fit", fit, {.doc = "swept-model fit", .summary = true});
  v("zero_output_interval", zero_output_interval, {.doc = "zero-output interval", .summary = true});
  v("record_block_s", record_block_s, {.doc = "record blocks of", .unit = "s"});
  v("record_blocks", record_blocks, {.doc = "record blocks"});
  v("resets", resets, {.doc = "resets", .summary = true});
  v("segment_start_s", segment_start_s, {.doc = "analysed from", .unit = "s"});
  v("segment_end_s", segment_end_s, {.doc = "analysed to", .unit = "s"});
  v("gaps", gaps, {.doc = "gaps in the time column", .summary = !gaps.empty()});
  v("warnings", warnings, {});
  v("block_size", block_size, {.doc = "samples per block", .summary = true});
  std::vector<double> applied, output, se;
  for (const Block& b : blocks) {
    applied.push_back(b.applied);
    output.push_back(b.output);
    se.push_back(b.output_se);
  }
  v("block_applied_deg_per_h", applied, {.doc = "block applied rate", .scale = r, .unit = "deg/h"});
  v("block_output_deg_per_h", output, {.doc = "block output", .scale = r, .unit = "deg/h"});
  v("block_output_se_deg_per_h", se, {.doc = "block output se", .scale = r, .unit = "deg/h"});
}

}  // namespace foglab
