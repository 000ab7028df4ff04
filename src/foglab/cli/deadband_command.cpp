// `foglab deadband GYRO.toml --method injected [--from R1 --to R2 --sweep-rate S] [--true-rate R]`
// `foglab deadband GYRO.toml --method turntable [--table-rate W --span A --tilt B]`
// The dead-band procedures of procedures/deadband_procedure.hpp, with SPEC.md's fields and the per-block data a
// plot needs. Defaults come from the configured model's closed-form band (with_defaults).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/help_text.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/adaptive_edge_search.hpp"
#include "foglab/procedures/deadband_arguments.hpp"
#include "foglab/procedures/firmware_selftest.hpp"
#include "foglab/report/command_reports.hpp"

namespace foglab::cli {
namespace {

struct DeadbandCliOptions {
  CommonOptions common;
  ReportOptions report;
  DeadbandArguments arguments;
  bool points = true;
  bool allow_long = false;
};

int run_deadband_cli(const DeadbandCliOptions& o) {
  const GyroConfig config = load_gyro(o.common);
  check_report_option(o.report);
  DeadbandOptions opt = deadband_options_from(o.arguments, config);
  const std::string method(enum_to_name(opt.method));
  // The strategies other than the linear sweep: their result, its report (with its charts) and its print.
  if (o.arguments.strategy == "firmware") {
    const FirmwareSelftestResult f = run_firmware_selftest(config, opt);
    const nlohmann::ordered_json j = to_json(f);
    write_firmware_selftest_report(o.report.path, config, j);
    print_result(o.common, j, deadband_strategy_title(config, "firmware"), f);
    return 0;
  }
  if (o.arguments.strategy == "adaptive") {
    const std::unique_ptr<Progress> progress = make_command_progress("deadband", 0.0, "gyro s", o.common, o.report);
    if (progress) opt.progress = [&progress](double done_s, double total_s) { progress->update(done_s, total_s); };
    const AdaptiveSearchResult a = run_adaptive_search(config, opt);
    if (progress) progress->finish();
    const nlohmann::ordered_json j = to_json(a);
    write_adaptive_search_report(o.report.path, config, a, j);
    print_result(o.common, j, deadband_strategy_title(config, "adaptive"), a);
    return 0;
  }
  check_run_time("deadband", opt.method == DeadbandMethod::kInjected ? "--sweep-rate" : "--table-rate",
                 sweep_duration_s(opt) / derive(config).tau_s, opt.engine, config, o.allow_long, o.common.quiet);
  const std::unique_ptr<Progress> progress = make_command_progress("deadband", 0.0, "gyro s", o.common, o.report);
  if (progress) {
    opt.progress = [&progress](double done_s, double total_s) { progress->update(done_s, total_s); };
    opt.fit_progress = [&progress](const FitProgress& f) { progress->fit(f); };
  }
  const DeadbandResult r = run_deadband(config, opt);
  if (progress) progress->finish();
  for (const std::string& w : r.warnings) std::cerr << "foglab deadband: warning: " << w << '\n';
  nlohmann::ordered_json j = to_json(r);
  if (!o.points) j.erase("points");
  write_deadband_report(o.report.path, config, r, j);
  print_result(o.common, j, fmt::format("foglab deadband: {} by the {} method", config.name, method), r);
  if (!o.common.json && !o.arguments.out.empty()) std::cout << "  trace written to " << o.arguments.out << "\n";
  return 0;
}

}  // namespace

Command register_deadband(CLI::App& root) {
  auto o = std::make_shared<DeadbandCliOptions>();
  CLI::App* app = root.add_subcommand("deadband", "measure the dead band: simulated-rate self-test or turntable");
  add_gyro_options(*app, o->common);
  add_report_options(*app, o->report);
  app->add_option("--method", o->arguments.method, "injected | turntable")->check(CLI::IsMember({"injected", "turntable"}));
  add_sweep_options(*app, o->arguments.sweep, "the sweep");
  app->add_option("--true-rate", o->arguments.true_rate, rate_help("true applied rotation during the self-test"))
      ->type_name("R");
  // The turntable's options take their units (procedures/deadband_arguments.hpp checks their ranges); the method
  // that does not use them refuses them.
  app->add_option("--table-rate", o->arguments.table_rate,
                  rate_help("turntable rate; default (or 0): the rate whose lag is 2 % of the expected half width", "deg/s"))
      ->type_name("W");
  app->add_option("--span", o->arguments.span,
                  angle_help("turntable sweep through east; default from the expected band"))
      ->type_name("A");
  app->add_option("--tilt", o->arguments.tilt, angle_help("tilt of the input axis; default 0"))->type_name("B");
  app->add_option("--block", o->arguments.block, duration_help("analysis block length; default the longer of one output period and 1/3000 of the sweep"))
      ->type_name("T");
  app->add_option("--out", o->arguments.out, "write the output trace (.csv or .npy)")->check(trace_file_name());
  app->add_flag("!--no-points", o->points, "leave the per-block data out of the JSON");
  app->add_option("--engine", o->arguments.engine, "phase | sample (default: sample for --strategy firmware, else phase)")
      ->check(CLI::IsMember({"phase", "sample"}));
  app->add_option("--strategy", o->arguments.strategy,
                  "linear (a sweep) | adaptive (dwell levels bracketing each edge) | firmware (hw/firmware in the loop)")
      ->check(CLI::IsMember({"linear", "adaptive", "firmware"}));
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_deadband_cli(*o); }};
}

}  // namespace foglab::cli
