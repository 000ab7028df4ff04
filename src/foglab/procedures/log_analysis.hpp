// The analysis of a recorded rate sweep (`foglab analyze`, later the Python package): dead band, bias and scale
// factor from the log's samples (analysis/sweep_log.hpp), all in SI units. One call, three readings:
//   block averages of the output against the applied rate (analysis/block_average.hpp);
//   the zero-output interval, model-free, on the log recorded as the procedures record a sweep (about 3000 block
//     means, with resets when the log has them): procedures/zero_output.hpp read_zero_output, the one reading that
//     `deadband` reports for the same record (a `deadband --out` trace gives deadband's own record back);
//   the best estimate of the static band, by the first of these that applies:
//     - with a gyro config of phase-domain crosstalk and a log with a `resets` column, the dead-band procedures' own
//       analysis (procedures/deadband_procedure.hpp analyze_sweep: the reading bounded by resets, the windowed fit of
//       the swept loop with the gyro's tau, K_s and crosstalk shape) on block means of the log;
//     - else the log-only fit of the exact swept model (analysis/swept_lock_fit.hpp), seeded by the longest flat run
//       of the block averages (analysis/zero_output_interval.hpp, flat within z standard errors): the static band,
//       bias, scale-factor error and time constant tau/k, each with its sigma;
//     - else (no flat run) the straight line output = (1 + eps)(applied + bias).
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
#include "foglab/analysis/swept_lock_fit.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/core/fit_progress.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace foglab {

// Where the reported band comes from.
enum class AnalyzeMethod { kGyroModelFit, kFit, kLine };
inline constexpr std::array kAnalyzeMethodNames{
    std::pair{std::string_view("gyro-model fit"), AnalyzeMethod::kGyroModelFit},
    std::pair{std::string_view("fit"), AnalyzeMethod::kFit},
    std::pair{std::string_view("line (no zero-output interval found)"), AnalyzeMethod::kLine}};
constexpr EnumNames<AnalyzeMethod> enum_names(AnalyzeMethod) { return kAnalyzeMethodNames; }

// Where the log-only fit's model starts (swept_lock_fit.hpp SweepStart).
enum class FitStart { kAfterReset, kLocked };
inline constexpr std::array kFitStartNames{
    std::pair{std::string_view("after the last reset before lock"), FitStart::kAfterReset},
    std::pair{std::string_view("locked"), FitStart::kLocked}};
constexpr EnumNames<FitStart> enum_names(FitStart) { return kFitStartNames; }

struct AnalyzeOptions {
  std::optional<LockArchitecture> ramp_reset;  // default: the gyro's, else bipolar
  std::size_t block_samples = 0;               // samples per block average; 0: 1/400 of the log
  double z = 4.0;                              // flatness criterion of the zero-output interval, standard errors
};

// The zero-output reading (procedures/zero_output.hpp) as the JSON's "zero_output_interval".
struct ZeroOutputResult {
  double lower_rad_per_s = 0.0;  // applied rate at the locked run's ends
  double upper_rad_per_s = 0.0;
  double plateau_rad_per_s = 0.0;
  double plateau_se_rad_per_s = 0.0;  // of the median: sqrt(pi / 2) sigma_block / sqrt(central blocks)
  double sweep_rate_rad_per_s2 = 0.0;
  std::size_t blocks = 0;             // record blocks in the run
  double z = 0.0;                     // the flatness criterion of the fit's seed run (AnalyzeOptions::z)
  std::optional<double> k_from_plateau;  // with a gyro config: tau (dOmega/dt) / plateau
  double start_s = 0.0;                  // when the run begins and ends (not in the JSON)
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
    v("blocks", blocks, {.doc = "flat blocks"});
    v("z", z, {.doc = "seed run flat within (standard errors)"});
    if (k_from_plateau) v("k_from_plateau", *k_from_plateau, {.doc = "k from the plateau"});
  }
};

// The procedures' analysis of the log's block means, as the JSON's "gyro_model_fit".
struct GyroModelFitResult {
  double scale = 0.0;
  double scale_sd = 0.0;
  double bias_sd_rad_per_s = 0.0;
  double half_width_sd_rad_per_s = 0.0;
  double k_estimate = 0.0;
  double residual_rms_rad_per_s = 0.0;
  bool window_bounded_by_resets = false;

  template <class V>
  void visit(V& v) const {
    constexpr double r = kDegPerHPerRadPerS;
    v("scale", scale, {.doc = "crosstalk scale"});
    v("scale_sd", scale_sd, {.doc = "crosstalk scale sd"});
    v("bias_sd_deg_per_h", bias_sd_rad_per_s, {.doc = "bias sd", .scale = r, .unit = "deg/h", .summary = true,
                                               .digits = 2});
    v("half_width_sd_deg_per_h", half_width_sd_rad_per_s, {.doc = "half width sd", .scale = r, .unit = "deg/h",
                                                           .summary = true, .digits = 2});
    v("k_estimate", k_estimate, {.doc = "k", .summary = true, .digits = 5});
    v("residual_rms_deg_per_h", residual_rms_rad_per_s, {.doc = "residual rms", .scale = r, .unit = "deg/h"});
    v("window_bounded_by_resets", window_bounded_by_resets, {.doc = "window bounded by resets"});
  }
};

// The log-only fit's "fit" object.
struct LogFitDetails {
  bool converged = false;
  int iterations = 0;
  double residual_rms_rad_per_s = 0.0;
  double span_rad_per_s = 0.0;  // h
  std::size_t first_sample = 0;
  std::size_t end_sample = 0;
  std::size_t samples_fitted = 0;
  std::size_t far_blocks = 0;
  FitStart starts = FitStart::kLocked;
  std::optional<double> reset_time_s;  // when the model starts after a reset

  template <class V>
  void visit(V& v) const {
    constexpr double r = kDegPerHPerRadPerS;
    v("converged", converged, {.doc = "fit converged", .summary = true});
    v("iterations", iterations, {.doc = "iterations"});
    v("residual_rms_deg_per_h", residual_rms_rad_per_s, {.doc = "residual rms", .scale = r, .unit = "deg/h"});
    v("span_deg_per_h", span_rad_per_s, {.doc = "span h", .scale = r, .unit = "deg/h"});
    v("first_sample", first_sample, {.doc = "first sample fitted"});
    v("end_sample", end_sample, {.doc = "end sample"});
    v("samples_fitted", samples_fitted, {.doc = "samples fitted"});
    v("far_blocks", far_blocks, {.doc = "far blocks"});
    v("starts", starts, {.doc = "model starts"});
    if (reset_time_s) v("reset_time_s", *reset_time_s, {.doc = "reset time", .unit = "s"});
  }
};

// The log-only fit's sigmas and time constant (top-level fields of the JSON).
struct LogFitResult {
  double lower_sigma_rad_per_s = 0.0;
  double upper_sigma_rad_per_s = 0.0;
  double half_width_sigma_rad_per_s = 0.0;
  double bias_sigma_rad_per_s = 0.0;
  double scale_factor_error_sigma = 0.0;  // ratio
  double time_constant_s = 0.0;           // T = tau / k
  double time_constant_sigma_s = 0.0;
  LogFitDetails details;
};

struct AnalyzeResult {
  std::string log;
  std::size_t samples = 0;
  LockArchitecture ramp_reset = LockArchitecture::kBipolar;
  AnalyzeMethod method = AnalyzeMethod::kLine;
  // The best estimate of the static band (applied rate); empty for the straight line.
  std::optional<double> lower_rad_per_s;
  std::optional<double> upper_rad_per_s;
  std::optional<double> half_width_rad_per_s;
  std::optional<double> center_rad_per_s;
  double bias_rad_per_s = 0.0;
  std::optional<double> scale_factor_error;  // ratio; empty for the gyro-model fit (it has no such term)
  // With a gyro config: the gyro-model fit's k, or the log-only fit's h = 2 pi k / K_s solved for k.
  std::optional<double> k_estimate;
  std::optional<double> k_from_time_constant;  // with a gyro config and the log-only fit: tau / T
  std::optional<GyroModelFitResult> gyro_model_fit;
  std::optional<LogFitResult> fit;
  std::optional<ZeroOutputResult> zero_output_interval;
  std::size_t block_size = 0;
  std::vector<Block> blocks;  // rad/s

  // Not in the JSON: what the report draws.
  std::optional<SweptLockFit> log_fit;      // the log-only fit (its model curve)
  std::optional<DeadbandResult> gyro_model;  // the procedures' analysis (its charts)

  template <class V>
  void visit(V& v) const;
};

// Throws InputError (naming log.source) for fewer than 30 samples, a constant applied rate, or blocks of
// options.block_samples that leave fewer than 3 of them. gyro: optional (nullptr: the log alone). observer (may be
// empty) follows the fits: the gyro-model analysis's (analyze_sweep), then the log-only fit's stages over all its
// starts as one count ("the swept model", stage i of n).
AnalyzeResult analyze_log(const SweepLog& log, const AnalyzeOptions& options, const GyroConfig* gyro,
                          const FitObserver& observer = {});

// The log-only fit's model per sample (rad/s), NaN outside its window; empty without a log-only fit.
std::vector<double> log_fit_model_curve(const SweepLog& log, const AnalyzeResult& result);

template <class V>
void AnalyzeResult::visit(V& v) const {
  constexpr double r = kDegPerHPerRadPerS;
  v("log", log, {.doc = "log", .summary = true});
  v("samples", samples, {.doc = "samples", .summary = true});
  v("ramp_reset", ramp_reset, {.doc = "ramp reset", .summary = true});
  v("method", method, {.doc = "method", .summary = true});
  v("lower_deg_per_h", lower_rad_per_s, {.doc = "static band, lower", .scale = r, .unit = "deg/h", .summary = true});
  v("upper_deg_per_h", upper_rad_per_s, {.doc = "static band, upper", .scale = r, .unit = "deg/h", .summary = true});
  v("half_width_deg_per_h", half_width_rad_per_s, {.doc = "half width", .scale = r, .unit = "deg/h", .summary = true});
  v("center_deg_per_h", center_rad_per_s, {.doc = "center", .scale = r, .unit = "deg/h"});
  v("bias_deg_per_h", bias_rad_per_s, {.doc = "bias (input-equivalent)", .scale = r, .unit = "deg/h",
                                       .summary = true});
  v("scale_factor_error_ppm", scale_factor_error, {.doc = "scale-factor error", .scale = 1e6, .unit = "ppm",
                                                   .summary = true});
  if (gyro_model_fit) {
    v("k_estimate", k_estimate, {.doc = "k"});
    v("gyro_model_fit", *gyro_model_fit, {.doc = "gyro-model fit (--gyro)", .summary = true});
  }
  if (fit) {
    const LogFitResult& f = *fit;
    v("lower_sigma_deg_per_h", f.lower_sigma_rad_per_s, {.doc = "lower sigma", .scale = r, .unit = "deg/h",
                                                         .summary = true, .digits = 2});
    v("upper_sigma_deg_per_h", f.upper_sigma_rad_per_s, {.doc = "upper sigma", .scale = r, .unit = "deg/h",
                                                         .summary = true, .digits = 2});
    v("half_width_sigma_deg_per_h", f.half_width_sigma_rad_per_s, {.doc = "half width sigma", .scale = r,
                                                                   .unit = "deg/h", .summary = true, .digits = 2});
    v("bias_sigma_deg_per_h", f.bias_sigma_rad_per_s, {.doc = "bias sigma", .scale = r, .unit = "deg/h",
                                                       .summary = true, .digits = 2});
    v("scale_factor_error_sigma_ppm", f.scale_factor_error_sigma, {.doc = "scale-factor error sigma", .scale = 1e6,
                                                                   .unit = "ppm", .summary = true, .digits = 2});
    v("time_constant_s", f.time_constant_s, {.doc = "time constant tau/k", .unit = "s", .summary = true});
    v("time_constant_sigma_s", f.time_constant_sigma_s, {.doc = "time constant sigma", .unit = "s", .summary = true,
                                                         .digits = 2});
    v("k_estimate", k_estimate, {.doc = "k"});
    if (k_from_time_constant) v("k_from_time_constant", *k_from_time_constant, {.doc = "k from tau/k"});
    v("fit", f.details, {.doc = "log-only fit", .summary = true});
  }
  v("zero_output_interval", zero_output_interval, {.doc = "zero-output interval", .summary = true});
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
