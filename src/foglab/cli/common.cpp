#include "foglab/cli/common.hpp"

#include <iostream>
#include <limits>

#include <fmt/format.h>

#include "foglab/cli/help_text.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/json_check.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/gyro_info.hpp"
#include "foglab/procedures/run_time_estimate.hpp"

namespace foglab::cli {

void add_allow_long_option(CLI::App& app, bool& allow_long) {
  app.add_flag("--allow-long", allow_long,
               fmt::format("run even when the estimated run time exceeds {:g} h", kMaxRunWithoutConsent_s / 3600.0));
}

void check_run_time(const std::string& command, const std::string& option, double transit_times, EngineKind engine,
                    const GyroConfig& config, bool allow_long, bool quiet) {
  const auto said = check_run_time_consent(option, transit_times, engine, config, allow_long);
  if (said && !quiet) std::cerr << "foglab " << command << ": " << *said << '\n';
}

void add_gyro_options(CLI::App& app, CommonOptions& o) {
  app.add_option("gyro", o.gyro_path, "gyro configuration (TOML)")->required()->type_name("GYRO.toml");
  add_seed_option(app, o.seed, std::numeric_limits<std::int64_t>::max(), "override [noise] seed");
  add_output_options(app, o);
}

void add_seed_option(CLI::App& app, std::optional<std::int64_t>& seed, std::int64_t max, const std::string& help) {
  app.add_option("--seed", seed, help)->type_name("N")->check(whole_number_in(0, max));
}

void add_output_options(CLI::App& app, CommonOptions& o) {
  app.add_flag("--json", o.json, "print exactly one JSON object on stdout");
  app.add_flag("--quiet", o.quiet, "no progress on stderr");
}

GyroConfig load_gyro(const CommonOptions& o) {
  GyroConfig config = load_gyro_config(o.gyro_path);
  if (o.seed) config.noise.seed = *o.seed;
  return config;
}

void add_sweep_options(CLI::App& app, SweepCliOptions& o, const std::string& what) {
  app.add_option("--from", o.from,
                 rate_help("injected rate at the start of " + what + "; default: the expected band less 2.5 half widths"))
      ->type_name("R1");
  app.add_option("--to", o.to, rate_help("injected rate at the end of " + what + "; default: the band plus 2.5 half widths"))
      ->type_name("R2");
  app.add_option("--sweep-rate", o.sweep_rate,
                 rate_help("sweep rate, per second; default: --from to --to in 2400 s", "(deg/h)/s"))
      ->type_name("S");
}

void print_json(const nlohmann::ordered_json& object) {
  check_finite_json(object);
  std::cout << object.dump(2) << '\n';
}

nlohmann::ordered_json config_to_json(const GyroConfig& config) { return to_json(ConfigView{config}); }

}  // namespace foglab::cli
