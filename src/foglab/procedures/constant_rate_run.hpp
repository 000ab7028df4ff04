// `simulate`: a constant-rate closed-loop run (SPEC.md). The applied rate is added to the earth-rate component of
// [site]/[mount]; the run lasts round(duration / tau) transit times on the phase or the sample engine. Its mean
// output rate is the unwrapped ramp's drift, -R(T) / (K_s T), against the closed-form steady state of
// loop/lock_theory.hpp (measured_phase_rad / K_s); it is "locked" when the ramp neither resets nor drifts over the
// last half of the run (loop/lock_detector.hpp).
// Inside the band the whole-run mean holds the lock-entry transient: the ramp travels from 0 to R* = -phi_s / k,
// which reads as input x (tau / k) / duration. The steady-state mean leaves out the first t_x = min(10 T_c,
// duration / 2), T_c = max(tau / K, tau / |k|) the loop's slowest time constant (k: the linear k, the sine's A, the
// table's steepest slope, a circuit's equivalent k), where the transient has decayed to exp(-10) = 4.5e-5 of its
// start: steady = -(U(T) - U(t_x)) / (K_s (T - t_x)), U the unwrapped ramp. `steady_state_settled` says whether
// t_x reached 10 T_c (a run shorter than 20 T_c leaves only its first half out).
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
  std::int64_t ramp_wraps = 0;
  double steady_state_rate_rad_per_s = 0.0;
  double transient_excluded_s = 0.0;
  double transient_time_constant_s = 0.0;
  bool steady_state_settled = false;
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
    v("resets", resets, {.doc = "ramp resets (periods)", .summary = true});
    v("ramp_wraps", ramp_wraps, {.doc = "2 pi jumps of the ramp register, chatter across the wrap included"});
    v("steady_state_rate_deg_per_h", steady_state_rate_rad_per_s, rate("steady-state mean (transient left out)"));
    v("transient_excluded_s", transient_excluded_s, {.doc = "transient left out", .unit = "s", .summary = true});
    v("transient_time_constant_s", transient_time_constant_s, {.doc = "slowest loop time constant T_c", .unit = "s"});
    v("steady_state_settled", steady_state_settled, {.doc = "transient left out covers 10 T_c"});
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
