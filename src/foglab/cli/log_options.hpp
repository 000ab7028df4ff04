// The options `allan` and `analyze` share for reading a log: which columns (by name or 0-based index), the rate
// unit, the nominal sample rate; and the JSON / warnings of the timestamp check.
// Column defaults follow the simulator's trace (SPEC.md "Output trace columns"): time_s, rate_deg_per_h,
// applied_deg_per_h; a log with a single column uses it as the rate.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "foglab/io/log_reader.hpp"
#include "foglab/io/timestamp_check.hpp"

namespace foglab::cli {

struct LogOptions {
  std::string path;
  std::string rate_col;     // comma-separated list for allan
  std::string time_col;     // "" = time_s when present, "none" = ignore the time column
  std::string applied_col;  // analyze
  std::string units = "deg/h";
  std::string gyro;         // a gyro config, for --units lsb
  double rate_hz = 0.0;
};

void add_log_options(CLI::App& app, LogOptions& options, bool with_applied);

// The reader with its columns selected in the order: rate columns, the applied column (when wanted), time (last).
struct OpenedLog {
  std::unique_ptr<LogReader> reader;
  std::vector<std::size_t> rate_columns;
  std::optional<std::size_t> applied_column;
  std::optional<std::size_t> resets_column;  // a simulated trace's `resets`, selected after the applied column
  std::optional<std::size_t> time_column;
  double to_deg_per_h = 1.0;         // factor from the log's unit
  double nominal_interval_s = 0.0;   // 1 / --rate-hz, or 0
};

OpenedLog open_rate_log(const LogOptions& options, bool want_applied, bool allow_several_rates = true);

// The rate-unit factor to deg/h for `units` (lsb needs --gyro).
double unit_to_deg_per_h(const std::string& units, const std::string& gyro_path);

nlohmann::ordered_json timestamps_json(const TimestampReport& report);
std::vector<std::string> timestamp_warnings(const TimestampReport& report, double nominal_interval_s);

}  // namespace foglab::cli
