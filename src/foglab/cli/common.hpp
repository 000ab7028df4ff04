// Pieces the commands share: the gyro-config argument, --json / --quiet / --seed, JSON printing that refuses
// non-finite numbers, and rate parsing against a gyro.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"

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

// Prints exactly one JSON object on stdout. Throws InternalError if it holds a NaN or an infinity.
void print_json(const nlohmann::ordered_json& object);

// The configuration as JSON, section by section, through the parameter visitors.
nlohmann::ordered_json config_to_json(GyroConfig config);

}  // namespace foglab::cli
