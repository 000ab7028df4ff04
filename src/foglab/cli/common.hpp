// Pieces the commands share: the gyro-config argument, --json / --quiet / --seed, JSON printing that refuses
// non-finite numbers, --from/--to/--sweep-rate and --allow-long.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/io/result_text.hpp"
#include "foglab/loop/engine_kind.hpp"
#include "foglab/procedures/rate_arguments.hpp"

namespace foglab::cli {

struct CommonOptions {
  std::string gyro_path;
  bool json = false;
  bool quiet = false;
  std::optional<std::int64_t> seed;
};

// --seed N: a whole number in [0, max] (the engines' streams take a non-negative int64; `max` leaves room for a
// per-axis offset), checked before conversion.
void add_seed_option(CLI::App& app, std::optional<std::int64_t>& seed, std::int64_t max, const std::string& help);

// Adds GYRO.toml (positional), --json, --quiet and --seed to `app`.
void add_gyro_options(CLI::App& app, CommonOptions& options);
void add_output_options(CLI::App& app, CommonOptions& options);

// Loads the config and applies --seed.
GyroConfig load_gyro(const CommonOptions& options);

// --from R1 --to R2 --sweep-rate S of an injected sweep (deadband, board): procedures/rate_arguments.hpp.
using SweepCliOptions = SweepArguments;
void add_sweep_options(CLI::App& app, SweepCliOptions& options, const std::string& what);

// Adds --allow-long to `app`.
void add_allow_long_option(CLI::App& app, bool& allow_long);

// The long-run policy (procedures/run_time_estimate.hpp) for `command`: throws for a run too long without
// --allow-long; prints the estimate on stderr ("foglab <command>: ...") when the run is long and not `quiet`.
void check_run_time(const std::string& command, const std::string& option, double transit_times, EngineKind engine,
                    const GyroConfig& config, bool allow_long, bool quiet);

// Prints exactly one JSON object on stdout. Throws InternalError if it holds a NaN or an infinity.
void print_json(const nlohmann::ordered_json& object);

// Prints a result: its JSON object with --json, else the header line and the result's summary lines.
template <class R>
void print_result(const CommonOptions& options, const nlohmann::ordered_json& json, const std::string& header,
                  const R& result) {
  if (options.json) {
    print_json(json);
  } else {
    std::cout << header << '\n' << summary_text(result);
  }
}

// The configuration as JSON, section by section, through the parameter visitors.
nlohmann::ordered_json config_to_json(const GyroConfig& config);

}  // namespace foglab::cli
