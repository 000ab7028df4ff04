#include "foglab/cli/log_options.hpp"

#include <cstdint>

#include <fmt/format.h>

#include "foglab/cli/option_checks.hpp"

namespace foglab::cli {

void add_log_options(CLI::App& app, LogOptions& o, bool with_applied, std::size_t default_max_rows) {
  o.max_rows = default_max_rows;
  app.add_option("log", o.path, "log file: .csv/.tsv/.txt, .jsonl or .npy")->required()->type_name("LOG");
  app.add_option("--rate-col", o.rate_col,
                 with_applied ? "gyro output column, name or 0-based index (default rate_deg_per_h)"
                              : "rate column(s), name or 0-based index, comma-separated (default rate_deg_per_h)")
      ->type_name("C");
  app.add_option("--time-col", o.time_col, "time column, s unless its name gives a unit ('t [ms]'; default time_s or t when present; 'none' to ignore)")
      ->type_name("C");
  if (with_applied) {
    app.add_option("--applied-col", o.applied_col, "applied-rate column (default applied_deg_per_h)")->type_name("C");
  }
  app.add_option("--units", o.units,
                 "rate unit of the log: deg/h, deg/s, rad/s, lsb (default: the unit a column's name gives, as "
                 "rate_deg_per_h or 'rate [dps]', else deg/h)")
      ->each([&o](const std::string&) { o.units_given = true; })
      ->type_name("U");
  app.add_option("--gyro", o.gyro,
                 with_applied ? "gyro configuration: adds k = tau/T and the LSB size (--units lsb, LSB columns), "
                                "the default --ramp-reset and --latitude; the band, bias and T come from the log alone"
                              : "gyro configuration, for --units lsb")
      ->type_name("GYRO.toml");
  // kLogRateHzRange (procedures/rate_log.hpp).
  app.add_option("--rate-hz", o.rate_hz, "nominal sample rate, for a missing or jittered time column")
      ->type_name("F")
      ->check(number_in(kLogRateHzRange));
  app.add_option("--max-rows", o.max_rows,
                 fmt::format("refuse a log of more rows than this (default {}; memory grows with it)",
                             default_max_rows))
      ->type_name("N")
      ->check(whole_number_in(1, std::int64_t{1} << 40));
}

}  // namespace foglab::cli
