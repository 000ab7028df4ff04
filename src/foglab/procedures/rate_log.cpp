#include "foglab/procedures/rate_log.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/timestamp_check.hpp"
#include "foglab/stimulus/rate_profile.hpp"

namespace foglab {
namespace {

std::optional<std::size_t> find_name(const LogReader& r, const std::string& name) {
  for (std::size_t i = 0; i < r.columns().size(); ++i) {
    if (r.columns()[i] == name) return i;
  }
  return std::nullopt;
}

// The profile's knots (time_s or column 0, applied_deg_per_h or column 1), in the log's rate unit.
PiecewiseLinearRate read_profile(const std::string& path, const LogOptions& lo, double to_deg_per_h) {
  auto r = open_log(path, lo.max_rows);
  auto pick = [&](const char* name, const char* index) {
    for (std::size_t i = 0; i < r->columns().size(); ++i) {
      if (r->columns()[i] == name) return i;
    }
    return r->column_index(index, "--profile");
  };
  const std::size_t tc = pick("time_s", "0");
  const std::size_t ac = pick("applied_deg_per_h", "1");
  r->select({tc, ac});
  r->bound_values({time_bound(), rate_bound(to_deg_per_h, lo.units)});
  std::vector<double> pt, pa;
  std::vector<double> block(2 * 4096);
  TimestampCheck check(path, r->columns()[tc]);
  while (const std::size_t rows = r->read(block)) {
    for (std::size_t i = 0; i < rows; ++i) {
      check.add(block[2 * i], r->line_of(i));
      pt.push_back(block[2 * i]);
      pa.push_back(deg_per_h_to_rad_per_s(block[2 * i + 1] * to_deg_per_h));
    }
  }
  if (pt.size() < 2) throw InputError(located_message(path, 0, "--profile", "needs at least two rows"));
  return PiecewiseLinearRate(std::move(pt), std::move(pa));
}

std::vector<double> applied_from_profile(const std::string& path, const PiecewiseLinearRate& profile,
                                         const std::vector<double>& times) {
  std::vector<double> out(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if (t < profile.start_s() || t > profile.duration_s()) {
      throw InputError(located_message(path, 0, "--profile",
                                       fmt::format("the log's time {:.9g} s is outside the profile's [{:.9g}, {:.9g}] s",
                                                   t, profile.start_s(), profile.duration_s())));
    }
    out[i] = profile.at(t);
  }
  return out;
}

}  // namespace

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

namespace {

// A plain log of two unnamed columns ("0", "1") with neither --time-col, --rate-col nor --rate-hz given.
bool headerless_time_and_rate(const LogReader& r, const LogOptions& o) {
  return r.columns().size() == 2 && r.columns()[0] == "0" && r.columns()[1] == "1" && o.time_col.empty() &&
         !(o.rate_hz > 0.0);
}

}  // namespace

OpenedLog open_rate_log(const LogOptions& o, bool want_applied, bool allow_several_rates) {
  OpenedLog log;
  log.to_deg_per_h = unit_to_deg_per_h(o.units, o.gyro);
  log.nominal_interval_s = o.rate_hz > 0.0 ? 1.0 / o.rate_hz : 0.0;
  if (o.open) {
    log.reader = o.open();
    log.reader->limit_rows(o.max_rows);
  } else {
    log.reader = open_log(o.path, o.max_rows);
  }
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
  } else if (headerless_time_and_rate(r, o)) {
    // Two unnamed columns: a DAQ's time, rate. The time check refuses a column 0 that is not increasing.
    log.time_column = 0;
    log.rate_columns.push_back(1);
    log.assumed = "assumed column 0 is the time in s and column 1 the rate (--time-col, --rate-col choose others)";
  } else {
    std::string known;
    for (std::size_t i = 0; i < r.columns().size(); ++i) known += (i ? ", " : "") + r.columns()[i];
    const bool unnamed = !r.columns().empty() && r.columns()[0] == "0";
    throw InputError(o.path + ": --rate-col: which column holds the rate? (columns: " + known + ")" +
                     (unnamed && !log.time_column ? "; a time column: --time-col 0" : ""));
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


SweepLog read_sweep_log(const LogOptions& o) {
  const std::string& profile_path = o.profile;
  OpenedLog log = open_rate_log(o, /*want_applied=*/profile_path.empty(), /*allow_several_rates=*/false);
  if (profile_path.empty() && !log.applied_column) {
    throw InputError(o.path + ": --applied-col: no applied_deg_per_h column; name one or give --profile FILE");
  }
  if (!log.time_column && !(log.nominal_interval_s > 0.0)) {
    throw InputError(o.path + ": no time column: name one with --time-col or give --rate-hz");
  }
  SweepLog s;
  s.source = o.path;
  std::optional<TimestampCheck> check;
  if (log.time_column) check.emplace(o.path, log.reader->columns()[*log.time_column], log.nominal_interval_s);
  const std::size_t width = log.reader->selected().size();
  std::vector<double> block(width * 8192);
  while (const std::size_t rows = log.reader->read(block)) {
    for (std::size_t r = 0; r < rows; ++r) {
      const double* row = block.data() + r * width;
      const double t = log.time_column ? row[width - 1] : static_cast<double>(s.size()) * log.nominal_interval_s;
      if (check) check->add(t, log.reader->line_of(r));
      s.time_s.push_back(t);
      s.output_rad_per_s.push_back(deg_per_h_to_rad_per_s(row[0] * log.to_deg_per_h));
      if (log.applied_column) s.applied_rad_per_s.push_back(deg_per_h_to_rad_per_s(row[1] * log.to_deg_per_h));
      if (log.resets_column) s.resets.push_back(static_cast<std::int64_t>(row[2]));
    }
  }
  if (s.size() < 30) throw InputError(fmt::format("{}: {} samples; analyze needs at least 30", o.path, s.size()));
  if (!profile_path.empty()) {
    s.applied_rad_per_s = applied_from_profile(profile_path, read_profile(profile_path, o, log.to_deg_per_h), s.time_s);
  }
  return s;
}

}  // namespace foglab
