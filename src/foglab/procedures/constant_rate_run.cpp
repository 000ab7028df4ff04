#include "foglab/procedures/constant_rate_run.hpp"

#include <algorithm>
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
#include "foglab/plant/circuit_equivalent.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {
namespace {

// The loop's slowest time constant T_c (see the header): tau / K for the integrator, tau / |k| for the crosstalk's
// slope at its steepest (the linear k, the sine's amplitude, the table's largest |de/dR|, a circuit's equivalent k).
double transient_time_constant_s(const GyroConfig& c, double tau_s) {
  const CrosstalkParams& x = c.crosstalk;
  double slope = 0.0;
  switch (x.model) {
    case CrosstalkModel::kLinear: slope = std::abs(x.k); break;
    case CrosstalkModel::kSine: slope = x.amplitude_rad; break;
    case CrosstalkModel::kTable: {
      const auto& r = c.table_data.ramp_phase_rad;
      const auto& e = c.table_data.error_rad;
      for (std::size_t i = 1; i < r.size(); ++i) {
        if (r[i] > r[i - 1]) slope = std::max(slope, std::abs((e[i] - e[i - 1]) / (r[i] - r[i - 1])));
      }
      break;
    }
    case CrosstalkModel::kCircuit:
      if (const auto eq = circuit_equivalent(c)) slope = std::abs(eq->k);
      break;
    case CrosstalkModel::kNone: break;
  }
  const double loop_s = tau_s / c.loop.gain;
  return slope > 0.0 ? std::max(loop_s, tau_s / slope) : loop_s;
}

// The run's two marks: the end of the transient left out (steady state) and the start of the last half (lock).
struct RunMarks {
  std::int64_t settle_step = 0;
  double settle_unwrapped_rad = 0.0;
  bool locked = false;
};

// Runs either engine (the same interface) for `steps` transit times, writing the trace and calling on_output;
// records the unwrapped ramp at marks.settle_step and whether it was locked over the last half.
template <class Engine>
void run_engine(Engine& engine, std::int64_t steps, TraceWriter* trace, const SimulateOptions& o, RunMarks& marks) {
  LockDetector lock;
  const std::int64_t outputs = steps / engine.steps_per_output();
  const std::int64_t half = steps / 2;
  bool settle_taken = false;
  bool lock_started = false;
  // Takes the marks that fall before step `until` (in step order: settle_step <= half).
  const auto take_marks = [&](std::int64_t until) {
    if (!settle_taken && marks.settle_step < until) {
      engine.advance(marks.settle_step - engine.steps());
      marks.settle_unwrapped_rad = engine.unwrapped_ramp_rad();
      settle_taken = true;
    }
    if (!lock_started && half < until) {
      engine.advance(half - engine.steps());
      lock.start(engine.unwrapped_ramp_rad(), engine.total_resets());
      lock_started = true;
    }
  };
  for (std::int64_t i = 0; i < outputs; ++i) {
    take_marks(engine.steps() + engine.steps_per_output() - engine.steps() % engine.steps_per_output());
    const OutputSample s = engine.next_output();
    if (trace) {
      const double row[] = {s.time_s, rad_per_s_to_deg_per_h(s.rate_rad_per_s),
                            rad_per_s_to_deg_per_h(s.input_rad_per_s), s.ramp_phase_rad,
                            static_cast<double>(s.resets)};
      trace->write_row(row);
    }
    if (o.on_output) o.on_output(s);
  }
  take_marks(steps + 1);
  engine.advance(steps - engine.steps());
  if (trace) trace->close();
  marks.locked = lock.locked(engine.unwrapped_ramp_rad(), engine.total_resets());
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
  r.transient_time_constant_s = transient_time_constant_s(config, d.tau_s);
  const double settle_steps = std::ceil(10.0 * r.transient_time_constant_s / d.tau_s);
  RunMarks marks;
  marks.settle_step = settle_steps < static_cast<double>(steps / 2) ? static_cast<std::int64_t>(settle_steps) : steps / 2;
  r.steady_state_settled = static_cast<double>(marks.settle_step) >= settle_steps;
  double unwrapped_ramp_rad = 0.0;
  const auto finish = [&](const auto& engine) {
    unwrapped_ramp_rad = engine.unwrapped_ramp_rad();
    r.resets = engine.total_resets();
    r.ramp_wraps = engine.total_wraps();
  };
  if (o.engine == EngineKind::kSample) {
    SampleEngine engine(config, applied);
    run_engine(engine, steps, trace.get(), o, marks);
    finish(engine);
  } else {
    PhaseEngine engine(config, applied);
    run_engine(engine, steps, trace.get(), o, marks);
    finish(engine);
  }
  r.locked = marks.locked;
  r.engine = o.engine;
  r.steps = steps;
  r.duration_s = static_cast<double>(steps) * d.tau_s;
  r.applied_rate_rad_per_s = o.applied_rate_rad_per_s;
  r.input_rate_rad_per_s = o.applied_rate_rad_per_s + d.earth_rate_input_rad_per_s;
  r.mean_rate_rad_per_s = -unwrapped_ramp_rad / (static_cast<double>(steps) * d.sagnac_scale_s);
  r.transient_excluded_s = static_cast<double>(marks.settle_step) * d.tau_s;
  r.steady_state_rate_rad_per_s = -(unwrapped_ramp_rad - marks.settle_unwrapped_rad) /
                                  (static_cast<double>(steps - marks.settle_step) * d.sagnac_scale_s);
  r.theory_rate_rad_per_s = measured_phase_rad(config, r.input_rate_rad_per_s * d.sagnac_scale_s) / d.sagnac_scale_s;
  r.seed = config.noise.seed;
  r.crosstalk_source = config.crosstalk.source;
  r.trace_path = o.trace_path;
  return r;
}

}  // namespace foglab
