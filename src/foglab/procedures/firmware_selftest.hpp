// The self-test firmware in the loop (`foglab deadband CONFIG --strategy firmware`): hw/firmware/fog_selftest.c, the
// C the gyro's processor runs, driven as in the gyro. Its command bytes (START with the range's rate words, STATUS
// until done, RESULT) go through fst_command; once per output period it reads the engine's integer output sum and
// reset count (OutputSample::sum_units, resets) and returns the injector's rate word, which the engine's
// SigmaDeltaInjector applies from the next period, through its DAC and the adder (sample engine) or as its phase
// steps (phase engine). Nothing else passes between the two.
// Rates: a rate word W is W 2^-32 Omega_LSB of injected rate; the firmware's edges are injected rates, reported
// here as input rates (true + earth + injected) beside the closed form's band (loop/lock_theory.hpp), with each
// edge's error as a percentage of the closed form's half width.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/procedures/deadband_options.hpp"
#include "foglab/procedures/deadband_result.hpp"

namespace foglab {

struct FirmwareSelftestResult {
  // The firmware's RESULT, in input rates (rad/s) and seconds.
  double lower_rad_per_s = 0.0;
  double upper_rad_per_s = 0.0;
  double lower_uncertainty_rad_per_s = 0.0;  // about 95 % (fog_selftest.h)
  double upper_uncertainty_rad_per_s = 0.0;
  double time_constant_s = 0.0;  // T = tau / k
  double k_estimate = 0.0;
  int quality = 0;               // FST_Q_* flags
  std::string quality_text;      // "ok" or the flags' names
  std::string state;             // done | failed
  int lower_readings = 0;
  int upper_readings = 0;
  std::int64_t lower_word = 0;  // the edges as the firmware reports them (injector rate words)
  std::int64_t upper_word = 0;
  std::int64_t output_periods = 0;
  double gyro_time_s = 0.0;
  int state_size_bytes = 0;
  // The simulator's truth: the closed form of the configured crosstalk (none for a model without one).
  std::optional<double> theory_lower_rad_per_s;
  std::optional<double> theory_upper_rad_per_s;
  std::optional<double> lower_error_percent;  // (firmware - closed form) / closed-form half width, in %
  std::optional<double> upper_error_percent;
  EngineKind engine = EngineKind::kSample;
  double from_rad_per_s = 0.0;  // the range START was given (injected rates)
  double to_rad_per_s = 0.0;

  double half_width_rad_per_s() const { return 0.5 * (upper_rad_per_s - lower_rad_per_s); }
  double center_rad_per_s() const { return 0.5 * (upper_rad_per_s + lower_rad_per_s); }

  template <class V>
  void visit(V& v) const {
    using deadband_result_detail::rate;
    const std::string_view method = "injected";
    const std::string_view strategy = "firmware";
    v("method", method, {.doc = "method", .summary = true});
    v("strategy", strategy, {.doc = "strategy", .summary = true});
    v("lower_deg_per_h", lower_rad_per_s, rate("dead band lower edge (firmware)", true));
    v("upper_deg_per_h", upper_rad_per_s, rate("dead band upper edge (firmware)", true));
    v("half_width_deg_per_h", half_width_rad_per_s(), rate("half width", true));
    v("center_deg_per_h", center_rad_per_s(), rate("center", true));
    v("lower_uncertainty_deg_per_h", lower_uncertainty_rad_per_s, rate("lower edge uncertainty (95 %)", true));
    v("upper_uncertainty_deg_per_h", upper_uncertainty_rad_per_s, rate("upper edge uncertainty (95 %)", true));
    v("time_constant_s", time_constant_s, {.doc = "time constant tau/k", .unit = "s", .summary = true, .digits = 5});
    v("k_estimate", k_estimate, {.doc = "k estimate", .summary = true, .digits = 5});
    v("quality", quality, {});
    v("quality_text", quality_text, {.doc = "quality", .summary = true});
    v("state", state, {.doc = "firmware state", .summary = true});
    v("lower_readings", lower_readings, {.doc = "lower edge readings", .summary = true});
    v("upper_readings", upper_readings, {.doc = "upper edge readings", .summary = true});
    v("lower_word", lower_word, {});
    v("upper_word", upper_word, {});
    v("output_periods", output_periods, {});
    v("gyro_time_s", gyro_time_s, {.doc = "gyro time", .unit = "s", .summary = true});
    v("engine", engine, {.doc = "engine", .summary = true});
    v("theory_lower_deg_per_h", theory_lower_rad_per_s, rate("closed form lower edge", true));
    v("theory_upper_deg_per_h", theory_upper_rad_per_s, rate("closed form upper edge", true));
    v("lower_error_percent_of_half_width", lower_error_percent,
      {.doc = "lower edge error, % of the half width", .unit = "%", .summary = true, .digits = 3});
    v("upper_error_percent_of_half_width", upper_error_percent,
      {.doc = "upper edge error, % of the half width", .unit = "%", .summary = true, .digits = 3});
    v("from_deg_per_h", from_rad_per_s, rate("search range from (injected)"));
    v("to_deg_per_h", to_rad_per_s, rate("search range to (injected)"));
    v("firmware_state_bytes", state_size_bytes, {});
  }
};

// The options of a dead-band run: the search range from/to (injected rates; defaults as for the adaptive search),
// the true rate and the engine. InputError for options that cannot run.
FirmwareSelftestResult run_firmware_selftest(const GyroConfig& config, const DeadbandOptions& options);

}  // namespace foglab
