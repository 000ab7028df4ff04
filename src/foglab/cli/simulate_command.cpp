// `foglab simulate GYRO.toml --rate R --duration T [--engine phase|sample] [--out FILE]`: a constant-rate run.
// --rate is the applied rotation about the sensitive axis, added to the earth-rate component of [site]/[mount].
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/cli/run_time_estimate.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/loop/lock_detector.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/report/simulate_charts.hpp"

namespace foglab::cli {
namespace {

struct SimulateOptions {
  CommonOptions common;
  ReportOptions report;
  std::string rate = "0";
  std::string duration = "10";
  std::string engine = "phase";
  std::string out;
  bool allow_long = false;
};

// Runs either engine (PhaseEngine, SampleEngine: the same interface) for `steps` transit times, writing the trace;
// returns whether it was locked over the last half. Each output sample also feeds the report's charts, and every
// 64th the progress line (when given).
template <class Engine>
bool run_engine(Engine& engine, std::int64_t steps, TraceWriter* trace, SimulateCharts* charts, Progress* progress) {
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
    if (charts) charts->add(s);
    if (progress && (i & 63) == 0) progress->update(s.time_s);
  }
  if (!lock_started) {
    engine.advance(half - engine.steps());
    lock.start(engine.unwrapped_ramp_rad(), engine.total_resets());
  }
  engine.advance(steps - engine.steps());
  if (trace) trace->close();
  return lock.locked(engine.unwrapped_ramp_rad(), engine.total_resets());
}

int run_simulate(const SimulateOptions& o) {
  const GyroConfig config = load_gyro(o.common);
  const DerivedQuantities d = derive(config);
  const double applied = parse_rate_arg(o.rate, "--rate", d);
  // 1e7 s (116 days) bounds the step count far inside int64 whatever tau; check_run_time asks for consent long before.
  const double duration = parse_duration_s(o.duration, "--duration");
  if (!(duration > 0.0) || duration > 1e7) throw InputError("--duration: must lie in (0, 1e7] s");
  const double input = applied + deg_per_h_to_rad_per_s(d.earth_rate_input_deg_per_h);
  check_unambiguous_rate(input, "--rate", o.rate, config);
  const auto steps = static_cast<std::int64_t>(std::llround(duration / d.tau_s));
  if (steps < 1) throw InputError("--duration: shorter than one transit time");
  check_report_option(o.report);
  check_run_time("simulate", "--duration", static_cast<double>(steps),
                 o.engine == "sample" ? EngineKind::kSample : EngineKind::kPhase, config, o.allow_long,
                 o.common.quiet);

  std::unique_ptr<TraceWriter> trace;
  if (!o.out.empty()) {
    trace = make_trace_writer(o.out, {{"time_s"}, {"rate_deg_per_h"}, {"applied_deg_per_h"}, {"ramp_phase_rad"},
                                      {"resets", true}});
  }

  std::unique_ptr<SimulateCharts> charts;
  if (!o.report.path.empty()) {
    charts = std::make_unique<SimulateCharts>(steps / d.steps_per_output, static_cast<double>(steps) * d.tau_s);
  }
  const std::unique_ptr<Progress> progress =
      make_command_progress("simulate", static_cast<double>(steps) * d.tau_s, "gyro s", o.common, o.report);
  double unwrapped_ramp_rad = 0.0;
  std::int64_t resets = 0;
  bool locked = false;
  if (o.engine == "sample") {
    SampleEngine engine(config, std::make_shared<ConstantRate>(applied));
    locked = run_engine(engine, steps, trace.get(), charts.get(), progress.get());
    unwrapped_ramp_rad = engine.unwrapped_ramp_rad();
    resets = engine.total_resets();
  } else {
    PhaseEngine engine(config, std::make_shared<ConstantRate>(applied));
    locked = run_engine(engine, steps, trace.get(), charts.get(), progress.get());
    unwrapped_ramp_rad = engine.unwrapped_ramp_rad();
    resets = engine.total_resets();
  }

  if (progress) progress->finish();
  const double mean_rate = -unwrapped_ramp_rad / (static_cast<double>(steps) * d.sagnac_scale_s);
  const double theory = measured_phase_rad(config, input * d.sagnac_scale_s) / d.sagnac_scale_s;

  nlohmann::ordered_json j;
  j["engine"] = o.engine;
  j["mean_rate_deg_per_h"] = rad_per_s_to_deg_per_h(mean_rate);
  j["input_rate_deg_per_h"] = rad_per_s_to_deg_per_h(input);
  j["applied_rate_deg_per_h"] = rad_per_s_to_deg_per_h(applied);
  j["theory_rate_deg_per_h"] = rad_per_s_to_deg_per_h(theory);
  j["duration_s"] = static_cast<double>(steps) * d.tau_s;
  j["steps"] = steps;
  j["resets"] = resets;
  j["locked"] = locked;
  j["seed"] = config.noise.seed;
  if (o.engine == "sample") j["crosstalk_source"] = std::string(enum_to_name(config.crosstalk.source));
  if (!o.out.empty()) j["out"] = o.out;
  if (charts) {
    write_command_report(o.report, "simulate",
                         fmt::format("foglab simulate: {}, {:.6g} deg/h applied, {} engine", config.name,
                                     j["applied_rate_deg_per_h"].get<double>(), o.engine),
                         config_to_json(config), j, charts->charts());
  }
  if (o.common.json) {
    print_json(j);
  } else {
    std::cout << fmt::format(
        "foglab simulate: {} on the {} engine, {:.6g} s ({} transit times)\n"
        "  input rate (applied + earth)   {:>14.6g} deg/h\n"
        "  mean output rate               {:>14.6g} deg/h\n"
        "  closed-form steady state       {:>14.6g} deg/h\n"
        "  ramp resets                    {:>14}\n"
        "  locked (last half of the run)  {:>14}\n",
        config.name, o.engine, j["duration_s"].get<double>(), steps, j["input_rate_deg_per_h"].get<double>(),
        j["mean_rate_deg_per_h"].get<double>(), j["theory_rate_deg_per_h"].get<double>(), resets,
        locked ? "yes" : "no");
    if (!o.out.empty()) std::cout << "  trace written to " << o.out << "\n";
  }
  return 0;
}

}  // namespace

Command register_simulate(CLI::App& root) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* app = root.add_subcommand("simulate", "constant-rate closed-loop run");
  add_gyro_options(*app, o->common);
  add_report_options(*app, o->report);
  app->add_option("--rate", o->rate, "applied rate (deg/h unless suffixed: deg/s, rad/s, lsb)")->type_name("R");
  app->add_option("--duration", o->duration, "run length (s unless suffixed: ms, min, h)")->type_name("T");
  app->add_option("--engine", o->engine, "phase | sample")->check(CLI::IsMember({"phase", "sample"}));
  app->add_option("--out", o->out, "write the output trace (.csv or .npy)")
      ->type_name("FILE")
      ->check(trace_file_name());
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_simulate(*o); }};
}

}  // namespace foglab::cli
