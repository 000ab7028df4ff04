// The result of a dead-band run (procedures/deadband_procedure.hpp): SI values, the unit in each member's name, and
// a visit() over the fields of SPEC.md's `deadband --json` (core/result_field.hpp; io/result_json.hpp writes it).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/procedures/deadband_options.hpp"
#include "foglab/procedures/sweep_record.hpp"
#include "foglab/procedures/swept_fit.hpp"
#include "foglab/procedures/zero_output.hpp"

namespace foglab {

// Where the best estimate of the band comes from: the swept-model fit, else the model-free zero-output reading.
enum class BandSource { kFit, kZeroOutput, kNone };
inline constexpr std::array kBandSourceNames{std::pair{std::string_view("fit"), BandSource::kFit},
                                             std::pair{std::string_view("zero-output"), BandSource::kZeroOutput},
                                             std::pair{std::string_view("none"), BandSource::kNone}};
constexpr EnumNames<BandSource> enum_names(BandSource) { return kBandSourceNames; }

// The model the fit used: the swept loop, deterministic or with noise the ramp's density (swept_loop_model.hpp); or,
// for a sine in the bipolar range with noise, the regression of the output on the ramp it implies
// (ramp_regression.hpp).
enum class FitModel { kDeterministic, kNoiseAware, kRampRegression };
inline constexpr std::array kFitModelNames{std::pair{std::string_view("deterministic"), FitModel::kDeterministic},
                                           std::pair{std::string_view("noise-aware"), FitModel::kNoiseAware},
                                           std::pair{std::string_view("ramp-regression"), FitModel::kRampRegression}};
constexpr EnumNames<FitModel> enum_names(FitModel) { return kFitModelNames; }

// A band whose half width's sd exceeds this fraction of the half width is reported "not resolved".
inline constexpr double kResolvedSdFraction = 1.0 / 3.0;

struct DeadbandResult {
  DeadbandMethod method = DeadbandMethod::kInjected;
  // Best estimate (input rates, rad/s) and where it came from.
  double lower_rad_per_s = 0.0;
  double upper_rad_per_s = 0.0;
  BandSource source = BandSource::kFit;
  double k_estimate = 0.0;
  double gyro_time_s = 0.0;
  // The best estimate's standard deviations (analyze_sweep: the fit's, or the model-free reading's scatter, block
  // and lag terms), the loop's time constant T = tau / k_eff it implies, and whether the band is resolved: found,
  // with the half width's sd at most kResolvedSdFraction of the half width.
  double lower_sd_rad_per_s = 0.0;
  double upper_sd_rad_per_s = 0.0;
  double half_width_sd_rad_per_s = 0.0;
  double center_sd_rad_per_s = 0.0;
  double k_sd = 0.0;
  double time_constant_s = 0.0;
  double time_constant_sd_s = 0.0;
  bool resolved = false;
  ZeroOutputReading raw;
  // k = tau (dOmega/dt) / plateau (zero_output.hpp); empty when it does not apply: no reading, or a loop whose lock
  // has no plateau (k < 0: the ramp chatters at the wrap, the output is 0).
  std::optional<double> k_plateau;
  SweptFit fit;
  bool fit_ok = false;
  std::string fit_failure;  // why the fit is no measurement ("" when it is, or when it never ran)
  double fit_lower_rad_per_s = 0.0;
  double fit_upper_rad_per_s = 0.0;
  double fit_half_width_sd_rad_per_s = 0.0;
  // The fit's edges and centre propagated from (s, b) with their covariance (judge_fit): an edge is e0(s) - b, and
  // on a band that is not symmetric about zero (a wrap ramp, a table) the centre moves with the scale too.
  double fit_lower_sd_rad_per_s = 0.0;
  double fit_upper_sd_rad_per_s = 0.0;
  double fit_center_sd_rad_per_s = 0.0;
  std::optional<double> theory_lower_rad_per_s;
  std::optional<double> theory_upper_rad_per_s;
  double eq10_half_width_rad_per_s = 0.0;  // turntable only
  // The zero-output reading's lag |S| T at the record's sweep rate S and the closed form's T = tau/k
  // (procedures/deadband_plan.hpp; 0 without a closed form): the exit edge reads late by it.
  double lag_rad_per_s = 0.0;
  // What the reader should know before trusting the numbers (the fit failed, the lag is large).
  std::vector<std::string> warnings;
  // The ramp's diffusion constant estimated from the record's noise (0: no noise seen), and the fit model it chose.
  double diffusion_rad2_per_s = 0.0;
  double arw_estimate_deg_per_sqrt_h = 0.0;  // the ARW that diffusion means: sigma_phi = sqrt(2 D tau) per tau
  double locked_spread_rad = 0.0;            // sqrt(D tau / k) at the fitted scale
  double exit_time_sd_s = 0.0;               // the noise-aware model's spread of the exit time
  FitModel fit_model = FitModel::kDeterministic;
  SweepRecord record;
  // The gyro and the run: what the JSON echoes.
  DeadbandOptions options;  // as run, with the defaults filled in (progress and fit_progress cleared)
  CrosstalkSource crosstalk_source = CrosstalkSource::kFeedback;
  double lsb_rate_rad_per_s = 0.0;
  std::int64_t seed = 0;

  double half_width_rad_per_s() const { return 0.5 * (upper_rad_per_s - lower_rad_per_s); }
  double center_rad_per_s() const { return 0.5 * (upper_rad_per_s + lower_rad_per_s); }

  template <class V>
  void visit(V& v) const;
};

namespace deadband_result_detail {

// The dead-band results' rates, to 5 significant digits in the text.
constexpr ResultField rate(std::string_view doc, bool summary = false) { return deg_per_h(doc, summary, 5); }

// The field f printed with its standard deviation (stored units, as the value).
constexpr ResultField with_sd(ResultField f, double sd) {
  f.sd = sd;
  return f;
}

// The "fit" object: the swept-model fit's parameters, their sds and its window.
struct FitView {
  const DeadbandResult& r;
  template <class V>
  void visit(V& v) const {
    const SweptFit& f = r.fit;
    const SweepRecord& rec = r.record;
    v("ok", r.fit_ok, {.doc = "swept-model fit ok"});
    if (!r.fit_failure.empty()) v("failure", r.fit_failure, {.doc = "fit failed", .summary = true});
    v("scale", f.params.scale, {.doc = "fitted crosstalk scale"});
    v("scale_sd", f.scale_sd, {});
    v("bias_deg_per_h", f.params.bias_rad_per_s, rate("fitted bias"));
    v("bias_sd_deg_per_h", f.bias_sd_rad_per_s, rate("sd of the fitted bias"));
    v("lower_deg_per_h", r.fit_lower_rad_per_s, rate("fitted lower edge"));
    v("upper_deg_per_h", r.fit_upper_rad_per_s, rate("fitted upper edge"));
    v("half_width_sd_deg_per_h", r.fit_half_width_sd_rad_per_s, rate("sd of the fit's half width"));
    v("residual_rms_deg_per_h", f.residual_rms_rad_per_s, rate("fit residual rms"));
    v("iterations", f.iterations, {});
    v("model", r.fit_model, {.doc = "fit model", .summary = r.fit_ok});
    v("locked_ramp_spread_rad", r.locked_spread_rad, {});
    v("exit_time_sd_s", r.exit_time_sd_s, {});
    v("arw_estimate_deg_per_sqrt_h", r.arw_estimate_deg_per_sqrt_h, {});
    v("initial_ramp_rad", f.window.initial_ramp_rad, {});
    const double start = rec.size() ? rec.time_s[f.window.first] - 0.5 * rec.block_s : 0.0;
    const double end = rec.size() && f.window.last > 0 ? rec.time_s[f.window.last - 1] + 0.5 * rec.block_s : 0.0;
    v("window_start_s", start, {});
    v("window_end_s", end, {});
  }
};

// The "zero_output" object: the model-free reading.
struct ZeroOutputView {
  const DeadbandResult& r;
  template <class V>
  void visit(V& v) const {
    const ZeroOutputReading& z = r.raw;
    v("found", z.found, {});
    v("lower_deg_per_h", z.lower_rad_per_s, rate("zero-output lower edge", z.found));
    v("upper_deg_per_h", z.upper_rad_per_s, rate("zero-output upper edge", z.found));
    v("half_width_deg_per_h", 0.5 * (z.upper_rad_per_s - z.lower_rad_per_s), rate("zero-output half width"));
    v("start_s", z.start_s, {});
    v("end_s", z.end_s, {});
    v("plateau_deg_per_h", z.plateau_rad_per_s, rate("locked plateau", z.found));
    v("k_plateau", r.k_plateau, {.doc = "k from the plateau", .summary = r.k_plateau.has_value(), .digits = 4});
    v("sweep_rate_deg_per_h_per_s", z.sweep_rate_rad_per_s2, deg_per_h("sweep rate", false, 5, "(deg/h)/s"));
    v("block_noise_deg_per_h", z.noise_rad_per_s, rate("block noise"));
    // The reading with its exit edge (the upper one of a rising sweep) moved back by the lag; the entry edge is
    // kept (it reads early rather than late: the output nears zero logarithmically before the loop locks).
    const bool rising = z.sweep_rate_rad_per_s2 >= 0.0;
    v("lag_deg_per_h", r.lag_rad_per_s, rate("lag of the exit edge (sweep rate x tau/k)", z.found));
    v("lag_corrected_lower_deg_per_h", z.lower_rad_per_s + (rising ? 0.0 : r.lag_rad_per_s),
      rate("lag-corrected lower edge", z.found));
    v("lag_corrected_upper_deg_per_h", z.upper_rad_per_s - (rising ? r.lag_rad_per_s : 0.0),
      rate("lag-corrected upper edge", z.found));
    v("window_blocks", z.window_blocks, {});
  }
};

// The "points" object: the record's block means.
struct PointsView {
  const SweepRecord& rec;
  template <class V>
  void visit(V& v) const {
    v("block_s", rec.block_s, {});
    v("time_s", rec.time_s, {});
    v("input_deg_per_h", rec.input_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("output_deg_per_h", rec.output_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("resets", rec.resets, {});
  }
};

}  // namespace deadband_result_detail

template <class V>
void DeadbandResult::visit(V& v) const {
  using deadband_result_detail::rate;
  const DeadbandOptions& o = options;
  using deadband_result_detail::with_sd;
  v("method", method, {.doc = "method", .summary = true});
  v("found", raw.found, {.doc = "zero output found", .summary = !raw.found});
  v("resolved", resolved, {.doc = "band resolved", .summary = true});
  v("lower_deg_per_h", lower_rad_per_s, with_sd(rate("dead band lower edge", true), lower_sd_rad_per_s));
  v("upper_deg_per_h", upper_rad_per_s, with_sd(rate("dead band upper edge", true), upper_sd_rad_per_s));
  v("half_width_deg_per_h", half_width_rad_per_s(), with_sd(rate("half width", true), half_width_sd_rad_per_s));
  v("center_deg_per_h", center_rad_per_s(), with_sd(rate("center", true), center_sd_rad_per_s));
  v("lower_sd_deg_per_h", lower_sd_rad_per_s, rate("sd of the lower edge"));
  v("upper_sd_deg_per_h", upper_sd_rad_per_s, rate("sd of the upper edge"));
  v("half_width_sd_deg_per_h", half_width_sd_rad_per_s, rate("sd of the half width"));
  v("center_sd_deg_per_h", center_sd_rad_per_s, rate("sd of the center"));
  v("half_width_source", source, {.doc = "read from", .summary = true});
  v("k_estimate", k_estimate, with_sd({.doc = "k estimate", .summary = true, .digits = 5}, k_sd));
  v("k_sd", k_sd, {.doc = "sd of k"});
  v("time_constant_s", time_constant_s,
    with_sd({.doc = "tau/k (loop time constant)", .unit = "s", .summary = true, .digits = 5}, time_constant_sd_s));
  v("time_constant_sd_s", time_constant_sd_s, {.doc = "sd of tau/k", .unit = "s"});
  v("gyro_time_s", gyro_time_s, {.doc = "gyro time", .unit = "s", .summary = true});
  if (method == DeadbandMethod::kTurntable) {
    v("zero_output_duration_s", raw.found ? raw.end_s - raw.start_s : 0.0,
      {.doc = "zero-output duration", .unit = "s", .summary = true});
    v("eq10_half_width_deg_per_h", eq10_half_width_rad_per_s, rate("eq. 10 half width", true));
    v("table_rate_deg_per_s", o.table_rate_deg_per_s, {.doc = "table rate", .unit = "deg/s", .summary = true});
    v("span_deg", o.span_deg, {.doc = "span through east", .unit = "deg", .summary = true});
    v("tilt_deg", o.tilt_deg, {});
  } else {
    v("from_deg_per_h", o.from_rad_per_s, rate("injected sweep from", true));
    v("to_deg_per_h", o.to_rad_per_s, rate("injected sweep to", true));
    v("sweep_rate_deg_per_h_per_s", o.sweep_rate_rad_per_s2, deg_per_h("sweep rate", true, 4, "(deg/h)/s"));
    v("true_rate_deg_per_h", o.true_rate_rad_per_s, rate("true rate"));
  }
  v("crosstalk_source", crosstalk_source, {});
  v("engine", o.engine, {.doc = "engine", .summary = true});
  v("fit", deadband_result_detail::FitView{*this}, {.summary = true});
  v("zero_output", deadband_result_detail::ZeroOutputView{*this}, {.summary = true});
  v("theory_lower_deg_per_h", theory_lower_rad_per_s, rate("closed form lower edge", true));
  v("theory_upper_deg_per_h", theory_upper_rad_per_s, rate("closed form upper edge", true));
  // The truth a study compares half_width_deg_per_h with (null when the closed form has no band).
  std::optional<double> theory_half_width;
  if (theory_lower_rad_per_s && theory_upper_rad_per_s) {
    theory_half_width = 0.5 * (*theory_upper_rad_per_s - *theory_lower_rad_per_s);
  }
  v("theory_half_width_deg_per_h", theory_half_width, rate("closed form half width"));
  v("lsb_rate_deg_per_h", lsb_rate_rad_per_s, rate("LSB rate"));
  v("warnings", warnings, {});
  v("seed", seed, {});
  v("points", deadband_result_detail::PointsView{record}, {});
}

}  // namespace foglab
