#include "foglab/procedures/constant_rate_run.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/loop/drive_block.hpp"
#include "foglab/loop/lock_detector.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {
namespace {

// Runs either engine (the same interface) for `steps` transit times, writing the trace and calling on_output;
// returns whether it was locked over the last half.
template <class Engine>
bool run_engine(Engine& engine, std::int64_t steps, TraceWriter* trace, const SimulateOptions& o) {
  LockDetector lock;
  const std::int64_t outputs = steps / engine.steps_per_output();
  const std::int64_t half = steps / 2;
  bool lock_started = false;
  for (std::int64_t i = 0; i < outputs; ++i) {
    if (!lock_started && engine.steps() + engine.steps_per_output() > half) {
      engine.advance(half - engine.steps());
      lock.start(engine.unwrapped_ramp_rad(), engine.total_resets());
      lock_started = true;
    }
    const OutputSample s = engine.next_output();
    if (trace) {
      const double row[] = {s.time_s, rad_per_s_to_deg_per_h(s.rate_rad_per_s),
                            rad_per_s_to_deg_per_h(s.input_rad_per_s), s.ramp_phase_rad,
                            static_cast<double>(s.resets)};
      trace->write_row(row);
    }
    if (o.on_output) o.on_output(s);
  }
  if (!lock_started) {
    engine.advance(half - engine.steps());
    lock.start(engine.unwrapped_ramp_rad(), engine.total_resets());
  }
  engine.advance(steps - engine.steps());
  if (trace) trace->close();
  return lock.locked(engine.unwrapped_ramp_rad(), engine.total_resets());
}

}  // namespace

std::int64_t simulate_steps(const GyroConfig& config, const SimulateOptions& o) {
  const DerivedQuantities d = derive(config);
  // 1e7 s (116 days) bounds the step count far inside int64 whatever tau.
  if (!(o.duration_s > 0.0) || !(o.duration_s <= 1e7)) throw InputError("--duration: must lie in (0, 1e7] s");
  const auto steps = static_cast<std::int64_t>(std::llround(o.duration_s / d.tau_s));
  if (steps < 1) throw InputError("--duration: shorter than one transit time");
  const double input = o.applied_rate_rad_per_s + d.earth_rate_input_rad_per_s;
  check_input_rate(input, config,
                   fmt::format("--rate: {:.6g} deg/h", rad_per_s_to_deg_per_h(o.applied_rate_rad_per_s)));
  return steps;
}

SimulateResult run_simulate(const GyroConfig& config, const SimulateOptions& o) {
  const std::int64_t steps = simulate_steps(config, o);
  const DerivedQuantities d = derive(config);
  std::unique_ptr<TraceWriter> trace;
  if (!o.trace_path.empty()) {
    trace = make_trace_writer(o.trace_path, {{"time_s"}, {"rate_deg_per_h"}, {"applied_deg_per_h"},
                                             {"ramp_phase_rad"}, {"resets", true}});
  }
  SimulateResult r;
  const auto applied = std::make_shared<ConstantRate>(o.applied_rate_rad_per_s);
  double unwrapped_ramp_rad = 0.0;
  if (o.engine == EngineKind::kSample) {
    SampleEngine engine(config, applied);
    r.locked = run_engine(engine, steps, trace.get(), o);
    unwrapped_ramp_rad = engine.unwrapped_ramp_rad();
    r.resets = engine.total_resets();
  } else {
    PhaseEngine engine(config, applied);
    r.locked = run_engine(engine, steps, trace.get(), o);
    unwrapped_ramp_rad = engine.unwrapped_ramp_rad();
    r.resets = engine.total_resets();
  }
  r.engine = o.engine;
  r.steps = steps;
  r.duration_s = static_cast<double>(steps) * d.tau_s;
  r.applied_rate_rad_per_s = o.applied_rate_rad_per_s;
  r.input_rate_rad_per_s = o.applied_rate_rad_per_s + d.earth_rate_input_rad_per_s;
  r.mean_rate_rad_per_s = -unwrapped_ramp_rad / (static_cast<double>(steps) * d.sagnac_scale_s);
  r.theory_rate_rad_per_s = measured_phase_rad(config, r.input_rate_rad_per_s * d.sagnac_scale_s) / d.sagnac_scale_s;
  r.seed = config.noise.seed;
  r.crosstalk_source = config.crosstalk.source;
  r.trace_path = o.trace_path;
  return r;
}

}  // namespace foglab
