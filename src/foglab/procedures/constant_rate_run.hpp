// `simulate`: a constant-rate closed-loop run (SPEC.md). The applied rate is added to the earth-rate component of
// [site]/[mount]; the run lasts round(duration / tau) transit times on the phase or the sample engine. Its mean
// output rate is the unwrapped ramp's drift, -R(T) / (K_s T), against the closed-form steady state of
// loop/lock_theory.hpp (measured_phase_rad / K_s); it is "locked" when the ramp neither resets nor drifts over the
// last half of the run (loop/lock_detector.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/loop/engine_kind.hpp"
#include "foglab/loop/output_period.hpp"

namespace foglab {

struct SimulateOptions {
  double applied_rate_rad_per_s = 0.0;
  double duration_s = 10.0;
  EngineKind engine = EngineKind::kPhase;
  std::string trace_path;  // the output trace (.csv or .npy); "" for none
  // Called with every output sample (report charts, progress); may be empty.
  std::function<void(const OutputSample&)> on_output;
};

struct SimulateResult {
  EngineKind engine = EngineKind::kPhase;
  double mean_rate_rad_per_s = 0.0;
  double input_rate_rad_per_s = 0.0;  // applied + earth
  double applied_rate_rad_per_s = 0.0;
  double theory_rate_rad_per_s = 0.0;
  double duration_s = 0.0;
  std::int64_t steps = 0;
  std::int64_t resets = 0;
  bool locked = false;
  std::int64_t seed = 0;
  CrosstalkSource crosstalk_source = CrosstalkSource::kFeedback;
  std::string trace_path;

  template <class V>
  void visit(V& v) const {
    const auto rate = [](std::string_view doc) { return deg_per_h(doc, true); };
    v("engine", engine, {.doc = "engine", .summary = true});
    v("mean_rate_deg_per_h", mean_rate_rad_per_s, rate("mean output rate"));
    v("input_rate_deg_per_h", input_rate_rad_per_s, rate("input rate (applied + earth)"));
    v("applied_rate_deg_per_h", applied_rate_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("theory_rate_deg_per_h", theory_rate_rad_per_s, rate("closed-form steady state"));
    v("duration_s", duration_s, {.doc = "duration", .unit = "s", .summary = true});
    v("steps", steps, {.doc = "transit times", .summary = true});
    v("resets", resets, {.doc = "ramp resets", .summary = true});
    v("locked", locked, {.doc = "locked (last half of the run)", .summary = true});
    v("seed", seed, {});
    if (engine == EngineKind::kSample) v("crosstalk_source", crosstalk_source, {});
    if (!trace_path.empty()) v("out", trace_path, {.doc = "trace written to", .summary = true});
  }
};

// The transit times the run takes: InputError (naming --duration / --rate) for a duration outside (0, 1e7] s or
// shorter than one transit time, or an input rate outside the loop's unambiguous range.
std::int64_t simulate_steps(const GyroConfig& config, const SimulateOptions& options);

SimulateResult run_simulate(const GyroConfig& config, const SimulateOptions& options);

}  // namespace foglab
