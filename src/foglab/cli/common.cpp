#include "foglab/cli/common.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "foglab/cli/option_checks.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/loop/drive_block.hpp"
#include "foglab/procedures/gyro_info.hpp"

namespace foglab::cli {
namespace {

void check_finite(const nlohmann::ordered_json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    throw InternalError("non-finite number in JSON output at " + where);
  }
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) check_finite(v, where + "." + k);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], where + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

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

double parse_rate_arg(const std::string& text, const std::string& option, const DerivedQuantities& derived) {
  return parse_rate(text, option).to_rad_per_s(derived.lsb_rate_rad_per_s);
}

void check_unambiguous_rate(double input_rad_per_s, const std::string& option, const std::string& text,
                            const GyroConfig& config) {
  check_input_rate(input_rad_per_s, config, option + ": " + text);
}

void add_sweep_options(CLI::App& app, SweepCliOptions& o, const std::string& what) {
  app.add_option("--from", o.from, "injected rate at the start of " + what + " (deg/h unless suffixed)");
  app.add_option("--to", o.to, "injected rate at the end of " + what);
  app.add_option("--sweep-rate", o.sweep_rate, "sweep rate, (deg/h)/s");
}

void parse_sweep_options(const SweepCliOptions& o, const DerivedQuantities& d, double offset, const GyroConfig& config,
                         DeadbandOptions& out) {
  if (!o.from.empty() || !o.to.empty()) {
    if (o.from.empty() || o.to.empty()) throw InputError("--from and --to go together");
    out.from_rad_per_s = parse_rate_arg(o.from, "--from", d);
    out.to_rad_per_s = parse_rate_arg(o.to, "--to", d);
    check_unambiguous_rate(offset + out.from_rad_per_s, "--from", o.from, config);
    check_unambiguous_rate(offset + out.to_rad_per_s, "--to", o.to, config);
    if (out.from_rad_per_s == out.to_rad_per_s) throw InputError("--from and --to: must differ");
  }
  if (!o.sweep_rate.empty()) {
    out.sweep_rate_rad_per_s2 = parse_rate_arg(o.sweep_rate, "--sweep-rate", d);
    if (!(out.sweep_rate_rad_per_s2 > 0.0)) throw InputError("--sweep-rate: must be positive ((deg/h)/s)");
  }
}

void print_json(const nlohmann::ordered_json& object) {
  check_finite(object, "$");
  std::cout << object.dump(2) << '\n';
}

nlohmann::ordered_json config_to_json(const GyroConfig& config) { return to_json(ConfigView{config}); }

}  // namespace foglab::cli
