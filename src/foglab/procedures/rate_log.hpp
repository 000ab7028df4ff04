// Reading a gyro's rate log (`allan`, `analyze`, the Python package): which columns (by name or 0-based index), the
// rate unit, the nominal sample rate, and the bounds every value is checked against as its row is read.
// Column defaults follow the simulator's trace (SPEC.md "Output trace columns"): time_s, rate_deg_per_h,
// applied_deg_per_h; a log with a single column uses it as the rate. Error messages name the CLI's options
// (--rate-col, ...), which are the Python keywords' names too.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foglab/analysis/sweep_log.hpp"
#include "foglab/core/number_range.hpp"
#include "foglab/io/log_reader.hpp"

namespace foglab {

// The bounds on a log's values, checked as each row is read (LogReader::bound_values) so that a finite but absurd
// value is a bad row naming file:line:column instead of an overflow downstream.
// Rates, after conversion to deg/h: 1e9 deg/h is 2.8e5 deg/s (770 rev/s), two orders above the fastest gyros and
// rate tables (~1e3 deg/s). The Allan arithmetic stays finite far beyond it: the integrated angle of N samples is at
// most N * 1e9 * tau0 deg/h s, and its squared differences summed over N terms stay below 1e70 for N = 1e12 rows and
// tau0 = 1e4 s, against the 1.8e308 of a double.
inline constexpr double kMaxLogRateDegPerH = 1e9;
// Times: 1e13 s is 300000 years; a Unix time in seconds is 1.7e9. The time check squares intervals (jitter rms).
inline constexpr double kMaxLogTimeS = 1e13;
// A trace's reset count per sample is converted to an integer: it must be exact in a double (2^53).
inline constexpr double kMaxLogResets = 9007199254740992.0;

// Default max_rows: allan keeps one double per sample and rate column (1e8 rows = 0.8 GB a column); analyze keeps
// about four (time, output, applied, resets: 32 bytes a row, twice that while a vector grows), so 2e7 rows (~0.6 GB).
inline constexpr std::size_t kDefaultAllanMaxRows = kDefaultMaxLogRows;
inline constexpr std::size_t kDefaultAnalyzeMaxRows = 20'000'000;

// A gyro log's sample rate: from one sample per 11.6 days (1e-6 Hz, a drift log) to 1e8 Hz (a 10 ns transit time, a
// 2 m coil, sampled every transit time). Outside, the sample times n / F overflow or underflow.
inline constexpr NumberRange kLogRateHzRange{.min = 1e-6, .max = 1e8, .unit = "Hz"};
// analyze --latitude: a site on the earth.
inline constexpr NumberRange kLatitudeRange{.min = -90.0, .max = 90.0, .unit = "deg"};

struct LogOptions {
  std::string path;
  std::string rate_col;     // comma-separated list for allan; "" = rate_deg_per_h, or the only column
  std::string time_col;     // "" = time_s when present, "none" = ignore the time column
  std::string applied_col;  // analyze: "" = applied_deg_per_h when present
  std::string units = "deg/h";
  bool units_given = false;  // --units was given: it overrides the units that column names give
  std::string gyro;         // a gyro config, for units lsb
  double rate_hz = 0.0;     // nominal sample rate, 0 = from the time column
  std::size_t max_rows = kDefaultMaxLogRows;
  std::string profile;      // analyze: a file of time_s, applied_deg_per_h instead of an applied column
  std::string angle_col;    // analyze: a turntable's table angle (deg), when the log has no applied column
  std::optional<double> latitude_deg;  // analyze: the site's latitude for the table angle (default: --gyro's)
  // Opens the log instead of the file at `path` (which then only names it in messages): arrays the caller holds,
  // as the Python package's (io/array_log_reader.hpp). Everything after opening is the same as for a file.
  std::function<std::unique_ptr<LogReader>()> open;
};

// The bound of a rate column in the log's own unit (to_deg_per_h: the factor to deg/h; units: its name).
ValueBound rate_bound(double to_deg_per_h, const std::string& units);
ValueBound time_bound();

// The rate-unit factor to deg/h for `units` (lsb needs a gyro config: InputError without one).
double unit_to_deg_per_h(const std::string& units, const std::string& gyro_path);

// The reader with its columns selected in the order: rate columns, the applied column (when wanted), resets, the
// table angle, time. Columns are found by name, or by the role and unit their names say (log_columns.hpp); a unit in
// a column's name overrides --units for that column.
struct OpenedLog {
  std::unique_ptr<LogReader> reader;
  std::vector<std::size_t> rate_columns;
  std::optional<std::size_t> applied_column;
  std::optional<std::size_t> resets_column;  // a simulated trace's `resets`, selected after the applied column
  std::optional<std::size_t> angle_column;   // a turntable's table angle (analyze, without an applied column)
  std::optional<std::size_t> time_column;
  double to_deg_per_h = 1.0;         // factor from --units
  std::vector<double> rate_factors;  // per rate column: to deg/h (its name's unit, else --units)
  double applied_factor = 1.0;       // to deg/h
  double angle_factor = 1.0;         // to deg
  double time_factor = 1.0;          // to s
  double nominal_interval_s = 0.0;   // 1 / rate_hz, or 0
  // What open_rate_log assumed for a log without names (a headerless time, rate pair), for the caller to say; "".
  std::string assumed;
};

OpenedLog open_rate_log(const LogOptions& options, bool want_applied, bool allow_several_rates = true);

// A recorded sweep (`analyze LOG`) as a SweepLog in rad/s: the log's output, its applied rate (the column; or the
// profile's time_s, applied_deg_per_h interpolated onto the log's times by stimulus/rate_profile.hpp
// PiecewiseLinearRate; or, from a turntable's table angle az about the vertical, the earth rate on the axis
//   Omega_e (cos(lat) cos(el) cos(az) + sin(lat) sin(el)) - W sin(el),  W = d az / dt
// as stimulus/turntable.hpp, lat from latitude_deg or the gyro's [site], el the gyro's [mount] elevation, else 0),
// its times (the column, or rate_hz) and its `resets`. The profile is read under the log's
// limits (max_rows, the rate and time bounds). InputError for fewer than 30 samples.
SweepLog read_sweep_log(const LogOptions& options);

}  // namespace foglab
