// `foglab deadband GYRO.toml --method injected [--from R1 --to R2 --sweep-rate S] [--true-rate R]`
// `foglab deadband GYRO.toml --method turntable [--table-rate W --span A --tilt B]`
// The dead-band procedures of procedures/deadband_procedure.hpp, with SPEC.md's fields and the per-block data a
// plot needs. Defaults come from the configured model's closed-form band (with_defaults).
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
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/adaptive_edge_search.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/procedures/firmware_selftest.hpp"
#include "foglab/report/sweep_charts.hpp"

namespace foglab::cli {
namespace {

struct DeadbandCliOptions {
  CommonOptions common;
  ReportOptions report;
  std::string method = "injected";
  SweepCliOptions sweep;
  std::string true_rate = "0";
  double table_rate_deg_per_s = 0.001;
  double span_deg = 0.0;
  double tilt_deg = 0.0;
  std::string block;
  std::string out;
  std::string strategy = "linear";
  std::string engine;  // phase, sample; empty: sample for --strategy firmware, else phase
  bool points = true;
  bool allow_long = false;
};

// The adaptive search's dwells: the input level of each against the gyro time at its start.
Chart adaptive_dwell_chart(const AdaptiveSearchResult& a) {
  Chart c =
      make_chart("dwells", "Dwell levels of the adaptive edge search", "gyro time at the dwell's start (s)",
                 "input rate (deg/h)");
  std::vector<double> level;
  double t = 0.0;
  for (const Dwell& d : a.dwells) {
    c.x.push_back(t);
    level.push_back(rad_per_s_to_deg_per_h(d.input_rad_per_s));
    t += d.duration_s;
  }
  c.add("dwell input rate", level, "points");
  c.caption = "Each dwell holds the input at one level and tells locked from not; the brackets close on the edges.";
  return c;
}

// The library's options from the command line's, with the gyro's defaults filled in and checked.
DeadbandOptions deadband_options(const GyroConfig& config, const DeadbandCliOptions& o) {
  const DerivedQuantities d = derive(config);
  DeadbandOptions opt;
  opt.method = o.method == "turntable" ? DeadbandMethod::kTurntable : DeadbandMethod::kInjected;
  opt.true_rate_rad_per_s = parse_rate_arg(o.true_rate, "--true-rate", d);
  // The input during the sweep is true + earth + injected: at both ends inside the loop's unambiguous range.
  const double offset = opt.true_rate_rad_per_s + d.earth_rate_input_rad_per_s;
  check_unambiguous_rate(offset, "--true-rate", o.true_rate, config);
  parse_sweep_options(o.sweep, d, offset, config, opt);
  opt.table_rate_deg_per_s = o.table_rate_deg_per_s;
  opt.span_deg = o.span_deg;
  opt.tilt_deg = o.tilt_deg;
  if (!o.block.empty()) opt.block_s = parse_duration_s(o.block, "--block");
  opt.trace_path = o.out;
  const bool sample = o.engine == "sample" || (o.engine.empty() && o.strategy == "firmware");
  opt.engine = sample ? EngineKind::kSample : EngineKind::kPhase;
  if (o.strategy != "linear" && opt.method != DeadbandMethod::kInjected) {
    throw InputError("--strategy " + o.strategy + ": needs --method injected");
  }
  opt = with_defaults(config, opt);
  check_deadband_options(config, opt);
  return opt;
}

int run_deadband_cli(const DeadbandCliOptions& o) {
  const GyroConfig config = load_gyro(o.common);
  check_report_option(o.report);
  DeadbandOptions opt = deadband_options(config, o);
  const std::string method(enum_to_name(opt.method));
  if (o.strategy == "firmware") {
    const FirmwareSelftestResult f = run_firmware_selftest(config, opt);
    const nlohmann::ordered_json j = to_json(f);
    write_command_report(o.report, "deadband", "foglab deadband: " + config.name + ", self-test firmware in the loop",
                         config_to_json(config), j, {});
    print_result(o.common, j, fmt::format("foglab deadband: {}, self-test firmware in the loop", config.name), f);
    return 0;
  }
  if (o.strategy == "adaptive") {
    const AdaptiveSearchResult a = run_adaptive_search(config, opt);
    const nlohmann::ordered_json j = to_json(a);
    write_command_report(o.report, "deadband", "foglab deadband: " + config.name + ", injected method, adaptive edge search",
                         config_to_json(config), j, {adaptive_dwell_chart(a)});
    print_result(o.common, j, fmt::format("foglab deadband: {}, adaptive edge search", config.name), a);
    return 0;
  }
  check_run_time("deadband", opt.method == DeadbandMethod::kInjected ? "--sweep-rate" : "--table-rate",
                 sweep_duration_s(opt) / derive(config).tau_s, opt.engine, config, o.allow_long, o.common.quiet);
  const std::unique_ptr<Progress> progress = make_command_progress("deadband", 0.0, "gyro s", o.common, o.report);
  if (progress) opt.progress = [&progress](double done_s, double total_s) { progress->update(done_s, total_s); };
  const DeadbandResult r = run_deadband(config, opt);
  if (progress) progress->finish();
  if (r.source != BandSource::kFit) {
    // The best estimate is then only the model-free reading, which noise and the sweep's lag shift: say so.
    std::cerr << fmt::format("foglab deadband: warning: the swept-model fit failed; the band reported is the {} "
                             "reading (a slower sweep or a wider --from/--to may let the fit converge)\n",
                             enum_to_name(r.source));
  }
  nlohmann::ordered_json j = to_json(r);
  if (!o.points) j.erase("points");
  write_command_report(o.report, "deadband", fmt::format("foglab deadband: {}, {} method", config.name, method),
                       config_to_json(config), j, sweep_charts(config, r));
  print_result(o.common, j, fmt::format("foglab deadband: {} by the {} method", config.name, method), r);
  if (!o.common.json && !o.out.empty()) std::cout << "  trace written to " << o.out << "\n";
  return 0;
}

}  // namespace

Command register_deadband(CLI::App& root) {
  auto o = std::make_shared<DeadbandCliOptions>();
  CLI::App* app = root.add_subcommand("deadband", "measure the dead band: simulated-rate self-test or turntable");
  add_gyro_options(*app, o->common);
  add_report_options(*app, o->report);
  app->add_option("--method", o->method, "injected | turntable")->check(CLI::IsMember({"injected", "turntable"}));
  add_sweep_options(*app, o->sweep, "the sweep");
  app->add_option("--true-rate", o->true_rate, "true applied rotation during the self-test (deg/h unless suffixed)");
  // A rate table turns at most ~100 deg/s while still resolving the earth rate's sine; the span is at most a turn;
  // a tilt beyond +-90 deg turns the axis over. --span 0: from the expected band (with_defaults).
  app->add_option("--table-rate", o->table_rate_deg_per_s, "turntable rate, deg/s")
      ->check(number_in({.min = 0.0, .max = 100.0, .min_open = true, .unit = "deg/s"}));
  app->add_option("--span", o->span_deg, "turntable sweep through east, deg (0: from the expected band)")
      ->check(number_in({.min = 0.0, .max = 360.0, .unit = "deg"}));
  app->add_option("--tilt", o->tilt_deg, "tilt of the input axis, deg")
      ->check(number_in({.min = -90.0, .max = 90.0, .unit = "deg"}));
  app->add_option("--block", o->block, "analysis block length (s unless suffixed)");
  app->add_option("--out", o->out, "write the output trace (.csv or .npy)")->check(trace_file_name());
  app->add_flag("!--no-points", o->points, "leave the per-block data out of the JSON");
  app->add_option("--engine", o->engine, "phase | sample (default: sample for --strategy firmware, else phase)")
      ->check(CLI::IsMember({"phase", "sample"}));
  app->add_option("--strategy", o->strategy,
                  "linear (a sweep) | adaptive (dwell levels bracketing each edge) | firmware (hw/firmware in the loop)")
      ->check(CLI::IsMember({"linear", "adaptive", "firmware"}));
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_deadband_cli(*o); }};
}

}  // namespace foglab::cli
