// `foglab simulate GYRO.toml --rate R --duration T [--engine phase|sample] [--out FILE]`: a constant-rate run.
// --rate is the applied rotation about the sensitive axis, added to the earth-rate component of [site]/[mount].
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/help_text.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/command_arguments.hpp"
#include "foglab/procedures/constant_rate_run.hpp"
#include "foglab/report/command_reports.hpp"
#include "foglab/report/simulate_charts.hpp"

namespace foglab::cli {
namespace {

struct SimulateCliOptions {
  CommonOptions common;
  ReportOptions report;
  SimulateArguments run;  // --rate, --duration, --engine, --out (procedures/command_arguments.hpp)
  bool allow_long = false;
};

int run_simulate_cli(const SimulateCliOptions& o) {
  const GyroConfig config = load_gyro(o.common);
  const DerivedQuantities d = derive(config);
  SimulateOptions opt = simulate_options_from(o.run, config);
  const std::int64_t steps = simulate_steps(config, opt);
  check_report_option(o.report);
  check_run_time("simulate", "--duration", static_cast<double>(steps), opt.engine, config, o.allow_long,
                 o.common.quiet);
  std::unique_ptr<SimulateCharts> charts;
  if (!o.report.path.empty()) {
    charts = std::make_unique<SimulateCharts>(steps / d.steps_per_output, static_cast<double>(steps) * d.tau_s);
  }
  const std::unique_ptr<Progress> progress =
      make_command_progress("simulate", static_cast<double>(steps) * d.tau_s, "gyro s", o.common, o.report);
  std::int64_t outputs = 0;
  if (charts || progress) {
    opt.on_output = [&](const OutputSample& s) {
      if (charts) charts->add(s);
      if (progress && (outputs++ & 63) == 0) progress->update(s.time_s);
    };
  }
  const SimulateResult r = run_simulate(config, opt);
  if (progress) progress->finish();
  const nlohmann::ordered_json j = to_json(r);
  if (charts) write_simulate_report(o.report.path, config, j, charts->charts());
  print_result(o.common, j, fmt::format("foglab simulate: {} on the {} engine", config.name, o.run.engine), r);
  return 0;
}

}  // namespace

Command register_simulate(CLI::App& root) {
  auto o = std::make_shared<SimulateCliOptions>();
  CLI::App* app = root.add_subcommand("simulate", "constant-rate closed-loop run");
  add_gyro_options(*app, o->common);
  add_report_options(*app, o->report);
  app->add_option("--rate", o->run.rate, rate_help("applied rate, added to the earth rate about the axis"))->type_name("R");
  app->add_option("--duration", o->run.duration, duration_help("run length"))->type_name("T");
  app->add_option("--engine", o->run.engine, "phase | sample")->check(CLI::IsMember({"phase", "sample"}));
  app->add_option("--out", o->run.out, "write the output trace (.csv or .npy)")
      ->type_name("FILE")
      ->check(trace_file_name());
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_simulate_cli(*o); }};
}

}  // namespace foglab::cli
