// `foglab characterize GYRO.toml [--points P] [--taus N] [--engine phase|sample]`: open loop, the ramp frozen at P
// levels over the architecture's whole range, the demodulated error e(R) at each, and the dead band the lock rule
// predicts from it (loop/characterize.hpp). The phase engine reports its configured model per DAC code; the sample
// engine lets e(R) emerge from the detection board, averaging N slots per level.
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
#include "foglab/loop/characterize.hpp"
#include "foglab/report/analysis_charts.hpp"

namespace foglab::cli {
namespace {

struct CharacterizeCliOptions {
  CommonOptions common;
  ReportOptions report;
  int points = 64;
  std::int64_t taus = 200;
  std::string engine = "sample";
  bool allow_long = false;
};

int run_characterize(const CharacterizeCliOptions& o) {
  const GyroConfig config = load_gyro(o.common);
  const DerivedQuantities d = derive(config);
  check_report_option(o.report);
  const EngineKind kind = o.engine == "phase" ? EngineKind::kPhase : EngineKind::kSample;
  // The sample engine runs P x N transit times (1e6 x 1e8 at most); the phase engine reads its table per code.
  if (kind == EngineKind::kSample) {
    check_run_time("characterize", "--taus", static_cast<double>(o.points) * static_cast<double>(o.taus), kind,
                   config, o.allow_long, o.common.quiet);
  }
  const Characterization c = characterize(config, kind, {.points = o.points, .taus_per_point = o.taus});
  const double lower = rad_per_s_to_deg_per_h(c.predicted_rate_rad_per_s.lower_rad);
  const double upper = rad_per_s_to_deg_per_h(c.predicted_rate_rad_per_s.upper_rad);

  nlohmann::ordered_json j;
  j["engine"] = o.engine;
  j["ramp_reset"] = std::string(enum_to_name(config.loop.ramp_reset));
  j["crosstalk_model"] = std::string(enum_to_name(config.crosstalk.model));
  j["crosstalk_source"] = std::string(enum_to_name(config.crosstalk.source));
  j["points"] = o.points;
  if (kind == EngineKind::kSample) j["taus_per_point"] = o.taus;
  j["ramp_phase_rad"] = c.ramp_phase_rad;
  j["error_rad"] = c.error_rad;
  j["predicted_lower_deg_per_h"] = lower;
  j["predicted_upper_deg_per_h"] = upper;
  j["predicted_lower_applied_deg_per_h"] = lower - d.earth_rate_input_deg_per_h;
  j["predicted_upper_applied_deg_per_h"] = upper - d.earth_rate_input_deg_per_h;
  j["peak_to_peak_error_rad"] = c.predicted_phase.upper_rad - c.predicted_phase.lower_rad;
  write_command_report(o.report, "characterize",
                       fmt::format("foglab characterize: {}, open-loop e(R) on the {} engine", config.name, o.engine),
                       config_to_json(config), j, {error_curve_chart(c.ramp_phase_rad, c.error_rad, o.engine)});
  if (o.common.json) {
    print_json(j);
    return 0;
  }
  std::cout << fmt::format("foglab characterize: {} on the {} engine, {} levels over the {} range\n", config.name,
                           o.engine, o.points, j["ramp_reset"].get<std::string>());
  std::cout << fmt::format("  {:>16} {:>16}\n", "ramp_phase_rad", "error_rad");
  for (std::size_t i = 0; i < c.error_rad.size(); ++i) {
    std::cout << fmt::format("  {:>16.6g} {:>16.6g}\n", c.ramp_phase_rad[i], c.error_rad[i]);
  }
  std::cout << fmt::format(
      "  peak-to-peak e                 {:>14.6g} rad\n"
      "  predicted dead band (input)    [{:.6g}, {:.6g}] deg/h\n",
      j["peak_to_peak_error_rad"].get<double>(), lower, upper);
  return 0;
}

}  // namespace

Command register_characterize(CLI::App& root) {
  auto o = std::make_shared<CharacterizeCliOptions>();
  CLI::App* app = root.add_subcommand("characterize", "open-loop e(R) and the dead band it predicts");
  add_gyro_options(*app, o->common);
  add_report_options(*app, o->report);
  // Decimal syntax here (no octal 010, no clamp); the ranges are characterize()'s own ([2, 1e6], [1, 1e8]).
  app->add_option("--points", o->points, "ramp levels over the architecture's range")
      ->type_name("P")
      ->check(whole_number<int>());
  app->add_option("--taus", o->taus, "sample engine: transit times averaged per level")
      ->type_name("N")
      ->check(whole_number<std::int64_t>());
  app->add_option("--engine", o->engine, "phase | sample")->check(CLI::IsMember({"phase", "sample"}));
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_characterize(*o); }};
}

}  // namespace foglab::cli
