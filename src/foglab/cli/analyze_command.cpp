// `foglab analyze LOG [--time-col C --rate-col C --applied-col C --units U --profile FILE --ramp-reset R
//                      --gyro GYRO.toml --block N --angle-col C --latitude DEG]`: dead band, bias, T = tau/k and
// scale factor from a recorded sweep.
// The output is paired with the applied rate (a column of the log, or a profile file of time and applied rate,
// interpolated onto the log's times: procedures/rate_log.hpp read_sweep_log). The analysis is procedures/log_analysis.hpp's
// analyze_log(); this file parses the options, reads the log, calls it and prints its result.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/log_options.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/command_arguments.hpp"
#include "foglab/procedures/log_analysis.hpp"
#include "foglab/report/command_reports.hpp"

namespace foglab::cli {
namespace {

struct AnalyzeCliOptions {
  CommonOptions common;
  ReportOptions report;
  LogOptions log;
  AnalyzeArguments run;  // --ramp-reset, --block (procedures/command_arguments.hpp)
};

int run_analyze(const AnalyzeCliOptions& o) {
  check_report_option(o.report);
  std::optional<GyroConfig> gyro;
  if (!o.log.gyro.empty()) gyro = load_gyro_config(o.log.gyro);
  const SweepLog log = read_sweep_log(o.log);
  // The fit of a noisy record takes seconds: its passes on the progress line.
  const std::unique_ptr<Progress> progress = make_command_progress("analyze", 0.0, "samples", o.common, o.report);
  FitObserver observer;
  if (progress) observer = [&progress](const FitProgress& f) { progress->fit(f); };
  const AnalyzeResult result = analyze_log(log, analyze_options_from(o.run), gyro ? &*gyro : nullptr, observer);
  if (progress) progress->finish();
  const nlohmann::ordered_json j = to_json(result);
  write_analyze_report(o.report.path, log, result, gyro ? &*gyro : nullptr, j);
  if (o.common.json) {
    print_json(j);
    return 0;
  }
  for (const std::string& w : result.warnings) std::cerr << "foglab analyze: warning: " << w << '\n';
  std::cout << fmt::format("foglab analyze: {}, {} samples, {} blocks of {}, ramp reset {}\n", o.log.path,
                           result.samples, result.blocks.size(), result.block_size, enum_to_name(result.ramp_reset))
            << summary_text(result);
  return 0;
}

}  // namespace

Command register_analyze(CLI::App& root) {
  auto o = std::make_shared<AnalyzeCliOptions>();
  CLI::App* app = root.add_subcommand("analyze", "dead band, bias and scale factor from a recorded sweep");
  add_log_options(*app, o->log, /*with_applied=*/true, kDefaultAnalyzeMaxRows);
  app->add_option("--profile", o->log.profile, "applied-rate profile: time_s, applied_deg_per_h (or columns 0, 1)")
      ->type_name("FILE");
  app->add_option("--angle-col", o->log.angle_col,
                  "table angle column of a turntable log (deg about the vertical; default table_angle_deg when the "
                  "log has no applied column): applied = earth rate on the axis")
      ->type_name("C");
  app->add_option("--latitude", o->log.latitude_deg, "site latitude for --angle-col, deg (default: --gyro's [site])")
      ->type_name("DEG")
      ->check(number_in(kLatitudeRange));
  app->add_option("--ramp-reset", o->run.ramp_reset, "reset architecture of the gyro (default: --gyro's, else bipolar)")
      ->check(CLI::IsMember({"wrap", "centered", "bipolar"}));
  // A block of up to 1e12 samples: far beyond any log that fits in memory (three doubles per sample are kept).
  app->add_option("--block", o->run.block, "samples per displayed block average (default: 1/400 of the log)")
      ->type_name("N")
      ->check(whole_number_in(1, kMaxAnalyzeBlock));
  add_output_options(*app, o->common);
  add_report_options(*app, o->report);
  return {app, [o] { return run_analyze(*o); }};
}

}  // namespace foglab::cli
