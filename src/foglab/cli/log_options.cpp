#include "foglab/cli/log_options.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "foglab/cli/option_checks.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"

namespace foglab::cli {
namespace {

std::optional<std::size_t> find_name(const LogReader& r, const std::string& name) {
  for (std::size_t i = 0; i < r.columns().size(); ++i) {
    if (r.columns()[i] == name) return i;
  }
  return std::nullopt;
}

}  // namespace

void add_log_options(CLI::App& app, LogOptions& o, bool with_applied, std::size_t default_max_rows) {
  o.max_rows = default_max_rows;
  app.add_option("log", o.path, "log file: .csv/.tsv/.txt, .jsonl or .npy")->required()->type_name("LOG");
  app.add_option("--rate-col", o.rate_col,
                 with_applied ? "gyro output column, name or 0-based index (default rate_deg_per_h)"
                              : "rate column(s), name or 0-based index, comma-separated (default rate_deg_per_h)")
      ->type_name("C");
  app.add_option("--time-col", o.time_col, "time column in s (default time_s when present; 'none' to ignore)")
      ->type_name("C");
  if (with_applied) {
    app.add_option("--applied-col", o.applied_col, "applied-rate column (default applied_deg_per_h)")->type_name("C");
  }
  app.add_option("--units", o.units, "rate unit of the log: deg/h, deg/s, rad/s, lsb (default deg/h)")
      ->type_name("U");
  app.add_option("--gyro", o.gyro, "gyro configuration, for --units lsb")->type_name("GYRO.toml");
  // A gyro log's sample rate: from one sample per 11.6 days (1e-6 Hz, a drift log) to 1e8 Hz (a 10 ns transit
  // time, a 2 m coil, sampled every transit time). Outside, the sample times n / F overflow or underflow.
  app.add_option("--rate-hz", o.rate_hz, "nominal sample rate, for a missing or jittered time column")
      ->type_name("F")
      ->check(number_in({.min = 1e-6, .max = 1e8, .unit = "Hz"}));
  app.add_option("--max-rows", o.max_rows,
                 fmt::format("refuse a log of more rows than this (default {}; memory grows with it)",
                             default_max_rows))
      ->type_name("N")
      ->check(whole_number_in(1, std::int64_t{1} << 40));
}

ValueBound rate_bound(double to_deg_per_h, const std::string& units) {
  const double bound = kMaxLogRateDegPerH / std::abs(to_deg_per_h);
  const std::string in_deg_per_h = to_deg_per_h == 1.0 ? "" : fmt::format(" = {:g} deg/h", kMaxLogRateDegPerH);
  return {bound, fmt::format("|rate| must not exceed {:g} {}{}, far beyond any gyro", bound, units, in_deg_per_h)};
}

ValueBound time_bound() { return {kMaxLogTimeS, fmt::format("|time| must not exceed {:g} s", kMaxLogTimeS)}; }

double unit_to_deg_per_h(const std::string& units, const std::string& gyro_path) {
  const RateUnit unit = parse_rate_unit(units, "--units");
  switch (unit) {
    case RateUnit::kDegPerHour: return 1.0;
    case RateUnit::kDegPerSecond: return kSecondsPerHour;
    case RateUnit::kRadPerSecond: return rad_per_s_to_deg_per_h(1.0);
    case RateUnit::kLsbPerTau:
      if (gyro_path.empty()) throw InputError("--units lsb: needs --gyro GYRO.toml for the rate of one LSB");
      return derive(load_gyro_config(gyro_path)).lsb_rate_deg_per_h;
  }
  return 1.0;
}

OpenedLog open_rate_log(const LogOptions& o, bool want_applied, bool allow_several_rates) {
  OpenedLog log;
  log.to_deg_per_h = unit_to_deg_per_h(o.units, o.gyro);
  log.nominal_interval_s = o.rate_hz > 0.0 ? 1.0 / o.rate_hz : 0.0;
  log.reader = open_log(o.path, o.max_rows);
  const LogReader& r = *log.reader;

  if (o.time_col == "none") {
  } else if (!o.time_col.empty()) {
    log.time_column = r.column_index(o.time_col, "--time-col");
  } else {
    log.time_column = find_name(r, "time_s");
  }
  if (!o.rate_col.empty()) {
    std::stringstream ss(o.rate_col);
    std::string item;
    while (std::getline(ss, item, ',')) log.rate_columns.push_back(r.column_index(item, "--rate-col"));
    if (log.rate_columns.empty()) throw InputError("--rate-col: empty");
    if (!allow_several_rates && log.rate_columns.size() > 1) throw InputError("--rate-col: give one column");
  } else if (auto c = find_name(r, "rate_deg_per_h")) {
    log.rate_columns.push_back(*c);
  } else if (r.columns().size() == 1) {
    log.rate_columns.push_back(0);
  } else {
    std::string known;
    for (std::size_t i = 0; i < r.columns().size(); ++i) known += (i ? ", " : "") + r.columns()[i];
    throw InputError(o.path + ": --rate-col: which column holds the rate? (columns: " + known + ")");
  }
  if (want_applied) {
    if (!o.applied_col.empty()) {
      log.applied_column = r.column_index(o.applied_col, "--applied-col");
    } else {
      log.applied_column = find_name(r, "applied_deg_per_h");
    }
  }
  if (want_applied && log.applied_column) log.resets_column = find_name(r, "resets");
  std::vector<std::size_t> selected = log.rate_columns;
  if (log.applied_column) selected.push_back(*log.applied_column);
  if (log.resets_column) selected.push_back(*log.resets_column);
  if (log.time_column) selected.push_back(*log.time_column);
  log.reader->select(selected);
  std::vector<std::optional<ValueBound>> bounds;
  const ValueBound rate = rate_bound(log.to_deg_per_h, o.units);
  for (std::size_t i = 0; i < log.rate_columns.size(); ++i) bounds.emplace_back(rate);
  if (log.applied_column) bounds.emplace_back(rate);
  if (log.resets_column) {
    bounds.emplace_back(ValueBound{kMaxLogResets, "a reset count must be an exact integer (|resets| <= 2^53)"});
  }
  if (log.time_column) bounds.emplace_back(time_bound());
  log.reader->bound_values(std::move(bounds));
  return log;
}

}  // namespace foglab::cli
