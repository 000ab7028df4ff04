// Pieces the commands share: the gyro-config argument, --json / --quiet / --seed, JSON printing that refuses
// non-finite numbers, and rate parsing against a gyro.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/io/result_text.hpp"
#include "foglab/procedures/deadband_options.hpp"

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

// A rate argument ("0.11", "3e-5deg/s", "0.01lsb", ...) in rad/s for this gyro.
double parse_rate_arg(const std::string& text, const std::string& option, const DerivedQuantities& derived);

// The closed loop is unambiguous only while |Omega_in| K_s <= pi - max|e| - 8 sigma_w (loop/drive_block.hpp: the
// Sagnac phase within one fringe, less the crosstalk and the noise): InputError("<option>: <text> ...") when the
// input rate `input_rad_per_s` that `text` leads to lies outside.
void check_unambiguous_rate(double input_rad_per_s, const std::string& option, const std::string& text,
                            const GyroConfig& config);

// --from R1 --to R2 --sweep-rate S of an injected sweep (deadband, board).
struct SweepCliOptions {
  std::string from;
  std::string to;
  std::string sweep_rate;
};
void add_sweep_options(CLI::App& app, SweepCliOptions& options, const std::string& what);

// The sweep's ends and rate in rad/s for this gyro (left at 0 when not given: with_defaults fills them): --from and
// --to go together, differ, and with `offset` (true + earth rate) lie inside the loop's unambiguous range.
void parse_sweep_options(const SweepCliOptions& options, const DerivedQuantities& derived, double offset_rad_per_s,
                         const GyroConfig& config, DeadbandOptions& out);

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
