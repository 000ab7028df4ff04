// `foglab characterize GYRO.toml [--points P] [--taus N] [--engine phase|sample]`: open loop, the ramp frozen at P
// levels over the architecture's whole range, the demodulated error e(R) at each, and the dead band the lock rule
// predicts from it (loop/characterize.hpp). The phase engine reports its configured model per DAC code; the sample
// engine lets e(R) emerge from the detection board, averaging N slots per level.
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/loop/characterize.hpp"
#include "foglab/procedures/command_arguments.hpp"
#include "foglab/report/command_reports.hpp"
#include "foglab/report/result_tables.hpp"

namespace foglab::cli {
namespace {

struct CharacterizeCliOptions {
  CommonOptions common;
  ReportOptions report;
  CharacterizeArguments run;  // --points, --taus, --engine (procedures/command_arguments.hpp)
  bool allow_long = false;
};

int run_characterize(const CharacterizeCliOptions& o) {
  const GyroConfig config = load_gyro(o.common);
  check_report_option(o.report);
  const CharacterizeRun run = characterize_run_from(o.run);
  const EngineKind kind = run.engine;
  // The sample engine runs P x N transit times (1e6 x 1e8 at most); the phase engine reads its table per code.
  if (kind == EngineKind::kSample) {
    check_run_time("characterize", "--taus", static_cast<double>(o.run.points) * static_cast<double>(o.run.taus), kind,
                   config, o.allow_long, o.common.quiet);
  }
  const Characterization c = characterize(config, kind, run.options);
  const nlohmann::ordered_json j = to_json(c);
  write_characterize_report(o.report.path, config, c, j);
  print_result(o.common, j,
               fmt::format("foglab characterize: {} on the {} engine\n{}", config.name, o.run.engine,
                           characterization_table(c)),
               c);
  return 0;
}

}  // namespace

Command register_characterize(CLI::App& root) {
  auto o = std::make_shared<CharacterizeCliOptions>();
  CLI::App* app = root.add_subcommand("characterize", "open-loop e(R) and the dead band it predicts");
  add_gyro_options(*app, o->common);
  add_report_options(*app, o->report);
  // Decimal syntax here (no octal 010, no clamp); the ranges are characterize()'s own ([2, 1e6], [1, 1e8]).
  app->add_option("--points", o->run.points, "ramp levels over the architecture's range")
      ->type_name("P")
      ->check(whole_number<int>());
  app->add_option("--taus", o->run.taus, "sample engine: transit times averaged per level")
      ->type_name("N")
      ->check(whole_number<std::int64_t>());
  app->add_option("--engine", o->run.engine, "phase | sample")->check(CLI::IsMember({"phase", "sample"}));
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_characterize(*o); }};
}

}  // namespace foglab::cli
