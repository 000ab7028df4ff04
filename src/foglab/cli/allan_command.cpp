// `foglab allan LOG [--rate-col C[,C...] --time-col C --units U --rate-hz F --taus octave|decade|all|LIST
//                    --modified --confidence P --gyro GYRO.toml]`: overlapping Allan deviation and the IEEE 952 noise
// terms of one or more rate columns (procedures/allan_log.hpp analyze_allan_log). With several rate columns the SPEC fields at the top describe the first, and "axes" holds every column.
#include <iostream>
#include <memory>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/log_options.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/allan_log.hpp"
#include "foglab/procedures/command_arguments.hpp"
#include "foglab/report/command_reports.hpp"
#include "foglab/report/result_tables.hpp"

namespace foglab::cli {
namespace {

struct AllanCliOptions {
  CommonOptions common;
  ReportOptions report;
  LogOptions log;
  AllanArguments run;  // --taus, --modified, --confidence (procedures/command_arguments.hpp)
};

int run_allan(const AllanCliOptions& o) {
  check_report_option(o.report);
  const AllanOptions opt = allan_options_from(o.run);
  const std::unique_ptr<Progress> progress = make_command_progress("allan", 0.0, "samples", o.common, o.report);
  const AllanLogResult r = analyze_allan_log(o.log, opt, [&progress](double done, double total) {
    if (progress) progress->update(done, total);
  });
  if (progress) progress->finish();
  const nlohmann::ordered_json j = to_json(r);
  write_allan_report(o.report.path, r, o.run.confidence, j);
  if (!o.common.json) {
    for (const auto& w : r.warnings) std::cerr << "foglab allan: warning: " << w << '\n';
  }
  if (o.common.json) {
    print_json(j);
    return 0;
  }
  std::cout << "foglab allan: " << o.log.path << '\n';
  for (const AllanAxisResult& a : r.axes) std::cout << allan_axis_text(a);
  return 0;
}

}  // namespace

Command register_allan(CLI::App& root) {
  auto o = std::make_shared<AllanCliOptions>();
  CLI::App* app = root.add_subcommand("allan", "overlapping Allan deviation and IEEE 952 noise terms of a rate log");
  add_log_options(*app, o->log, /*with_applied=*/false, kDefaultAllanMaxRows);
  app->add_option("--taus", o->run.taus, "octave | decade (1-2-5) | all | a list of taus: 0.1,1,10 (s unless suffixed)")
      ->type_name("GRID");
  app->add_flag("--modified", o->run.modified, "also the modified Allan deviation (mdev_* fields)");
  // Up to 1 - 1e-6: kAllanConfidenceRange.
  app->add_option("--confidence", o->run.confidence, "two-sided confidence of the intervals")
      ->type_name("P")
      ->check(number_in(kAllanConfidenceRange));
  add_output_options(*app, o->common);
  add_report_options(*app, o->report);
  return {app, [o] { return run_allan(*o); }};
}

}  // namespace foglab::cli
