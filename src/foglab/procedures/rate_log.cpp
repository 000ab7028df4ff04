#include "foglab/procedures/rate_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/core/earth_rate.hpp"
#include "foglab/io/timestamp_check.hpp"
#include "foglab/procedures/log_columns.hpp"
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

// A plain log of unnamed columns ("0", "1", ...) with neither --time-col, --rate-col nor --rate-hz given.
bool headerless(const LogReader& r, const LogOptions& o, std::size_t columns) {
  if (r.columns().size() != columns || !o.time_col.empty() || !o.rate_col.empty() || o.rate_hz > 0.0) return false;
  for (std::size_t i = 0; i < columns; ++i) {
    if (r.columns()[i] != std::to_string(i)) return false;
  }
  return true;
}

// The first column whose name says `role` (log_columns.hpp); among applied columns, "applied" before the others.
std::optional<std::size_t> find_role(const std::vector<ColumnName>& names, ColumnRole role) {
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].role != role) continue;
    if (!found || (role == ColumnRole::kApplied && names[i].base == "applied" && names[*found].base != "applied")) {
      found = i;
    }
  }
  return found;
}

std::vector<std::size_t> rate_columns_of(const LogReader& r, const LogOptions& o, const std::vector<ColumnName>& names,
                                         bool allow_several, OpenedLog& log) {
  std::vector<std::size_t> out;
  if (!o.rate_col.empty()) {
    std::stringstream ss(o.rate_col);
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(r.column_index(item, "--rate-col"));
    if (out.empty()) throw InputError("--rate-col: empty");
    if (!allow_several && out.size() > 1) throw InputError("--rate-col: give one column");
  } else if (auto c = find_name(r, "rate_deg_per_h")) {
    out.push_back(*c);
  } else if (auto c2 = find_role(names, ColumnRole::kOutput)) {
    out.push_back(*c2);
  } else if (r.columns().size() == 1) {
    out.push_back(0);
  } else if (headerless(r, o, 2)) {
    // Two unnamed columns: a DAQ's time, rate. The time check refuses a column 0 that is not increasing.
    log.time_column = 0;
    out.push_back(1);
    log.assumed = "assumed column 0 is the time in s and column 1 the rate (--time-col, --rate-col choose others)";
  } else {
    std::string known;
    for (std::size_t i = 0; i < r.columns().size(); ++i) known += (i ? ", " : "") + r.columns()[i];
    const bool unnamed = !r.columns().empty() && r.columns()[0] == "0";
    throw InputError(o.path + ": --rate-col: which column holds the rate? (columns: " + known + ")" +
                     (unnamed && !log.time_column ? "; a time column: --time-col 0" : ""));
  }
  return out;
}

// analyze's columns beside the output: applied (or a turntable's table angle) and resets.
void sweep_columns_of(const LogReader& r, const LogOptions& o, const std::vector<ColumnName>& names, OpenedLog& log) {
  if (!o.applied_col.empty()) {
    log.applied_column = r.column_index(o.applied_col, "--applied-col");
  } else {
    log.applied_column = find_role(names, ColumnRole::kApplied);
  }
  if (!o.angle_col.empty()) {
    log.angle_column = r.column_index(o.angle_col, "--angle-col");
  } else if (!log.applied_column && o.profile.empty()) {
    log.angle_column = find_role(names, ColumnRole::kAngle);
  }
  if (log.applied_column || log.angle_column) log.resets_column = find_role(names, ColumnRole::kResets);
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
  std::vector<ColumnName> names;
  for (const std::string& c : r.columns()) names.push_back(parse_column_name(c, o.path));

  if (o.time_col == "none") {
  } else if (!o.time_col.empty()) {
    log.time_column = r.column_index(o.time_col, "--time-col");
  } else {
    log.time_column = find_name(r, "time_s");
    if (!log.time_column) log.time_column = find_role(names, ColumnRole::kTime);
  }
  if (want_applied && headerless(r, o, 3)) {
    // Three unnamed columns: a DAQ's time, applied rate, output.
    log.time_column = 0;
    log.rate_columns = {2};
    log.applied_column = 1;
    log.assumed = "assumed column 0 is the time in s, column 1 the applied rate and column 2 the output "
                  "(--time-col, --applied-col, --rate-col choose others)";
  } else {
    log.rate_columns = rate_columns_of(r, o, names, allow_several_rates, log);
    if (want_applied) sweep_columns_of(r, o, names, log);
  }
  // Each column's unit: its name's, else --units (rates), s (time) or deg (angle).
  const double lsb = o.gyro.empty() ? 0.0 : derive(load_gyro_config(o.gyro)).lsb_rate_deg_per_h;
  const auto& cols = r.columns();
  // A rate column's factor and the unit its bound names: --units when given, else its name's, else --units' default.
  std::vector<std::string> rate_units;
  const auto rate_factor = [&](std::size_t c) {
    const std::optional<double> named = o.units_given ? std::nullopt : rate_factor_of(names[c], cols[c], o.path, lsb);
    rate_units.push_back(named ? std::string(written_unit(names[c].unit)) : o.units);
    return named.value_or(log.to_deg_per_h);
  };
  for (std::size_t c : log.rate_columns) log.rate_factors.push_back(rate_factor(c));
  if (log.applied_column) log.applied_factor = rate_factor(*log.applied_column);
  if (log.angle_column) {
    log.angle_factor = angle_factor_of(names[*log.angle_column], cols[*log.angle_column], o.path).value_or(1.0);
  }
  if (log.time_column) {
    log.time_factor = time_factor_of(names[*log.time_column], cols[*log.time_column], o.path).value_or(1.0);
  }
  std::vector<std::size_t> selected = log.rate_columns;
  std::vector<std::optional<ValueBound>> bounds;
  for (std::size_t i = 0; i < log.rate_factors.size(); ++i) {
    bounds.emplace_back(rate_bound(log.rate_factors[i], rate_units[i]));
  }
  if (log.applied_column) {
    selected.push_back(*log.applied_column);
    bounds.emplace_back(rate_bound(log.applied_factor, rate_units.back()));
  }
  if (log.resets_column) {
    selected.push_back(*log.resets_column);
    bounds.emplace_back(ValueBound{kMaxLogResets, "a reset count must be an exact integer (|resets| <= 2^53)"});
  }
  if (log.angle_column) {
    selected.push_back(*log.angle_column);
    bounds.emplace_back(ValueBound{1e9, "|table angle| must not exceed 1e9 (deg or rad)"});
  }
  if (log.time_column) {
    selected.push_back(*log.time_column);
    bounds.emplace_back(ValueBound{kMaxLogTimeS / log.time_factor, fmt::format("|time| must not exceed {:g} s",
                                                                            kMaxLogTimeS)});
  }
  log.reader->select(selected);
  log.reader->bound_values(std::move(bounds));
  return log;
}

namespace {

// The earth rate on the axis of a turntable at table angle az (deg, about the vertical) and latitude lat, the axis
// elevated by el, the table turning at W = d az / dt (stimulus/turntable.hpp).
std::vector<double> applied_from_table_angle(const std::vector<double>& time_s, const std::vector<double>& az_deg,
                                             double latitude_deg, double elevation_deg) {
  std::vector<double> out(az_deg.size());
  for (std::size_t i = 0; i < az_deg.size(); ++i) {
    const std::size_t a = i > 0 ? i - 1 : 0;
    const std::size_t b = std::min(i + 1, az_deg.size() - 1);
    const double w_deg_per_s = b > a ? (az_deg[b] - az_deg[a]) / (time_s[b] - time_s[a]) : 0.0;
    out[i] = earth_rate_input_rad_per_s(latitude_deg, az_deg[i], elevation_deg) -
             w_deg_per_s * kRadPerDeg * sin_deg(elevation_deg);
  }
  return out;
}

void set_applied_from_angle(const LogOptions& o, const std::vector<double>& angle_deg, SweepLog& s) {
  std::optional<GyroConfig> gyro;
  if (!o.gyro.empty()) gyro = load_gyro_config(o.gyro);
  if (!o.latitude_deg && !gyro) {
    throw InputError(o.path + ": a table angle column gives the applied rate through the earth rate: give "
                              "--latitude DEG or --gyro GYRO.toml");
  }
  const double lat = o.latitude_deg ? *o.latitude_deg : gyro->site.latitude_deg;
  const double el = gyro ? gyro->mount.axis_elevation_deg : 0.0;
  s.applied_rad_per_s = applied_from_table_angle(s.time_s, angle_deg, lat, el);
}

}  // namespace

SweepLog read_sweep_log(const LogOptions& o) {
  const std::string& profile_path = o.profile;
  OpenedLog log = open_rate_log(o, /*want_applied=*/profile_path.empty(), /*allow_several_rates=*/false);
  if (profile_path.empty() && !log.applied_column && !log.angle_column) {
    throw InputError(o.path + ": --applied-col: no applied-rate column (applied_deg_per_h, 'applied [dph]', ...); name "
                              "one, give --profile FILE, or a table angle column (--angle-col)");
  }
  if (!log.time_column && !(log.nominal_interval_s > 0.0)) {
    throw InputError(o.path + ": no time column: name one with --time-col or give --rate-hz");
  }
  SweepLog s;
  s.source = o.path;
  s.assumed = log.assumed;
  std::optional<TimestampCheck> check;
  if (log.time_column) check.emplace(o.path, log.reader->columns()[*log.time_column], log.nominal_interval_s);
  const std::size_t width = log.reader->selected().size();
  // Positions in a row, in open_rate_log's order.
  const std::size_t applied_at = 1;
  const std::size_t resets_at = applied_at + (log.applied_column ? 1 : 0);
  const std::size_t angle_at = resets_at + (log.resets_column ? 1 : 0);
  std::vector<double> angle_deg;
  std::vector<double> block(width * 8192);
  while (const std::size_t rows = log.reader->read(block)) {
    for (std::size_t r = 0; r < rows; ++r) {
      const double* row = block.data() + r * width;
      const double t = log.time_column ? row[width - 1] * log.time_factor
                                       : static_cast<double>(s.size()) * log.nominal_interval_s;
      if (check) check->add(t, log.reader->line_of(r));
      s.time_s.push_back(t);
      s.output_rad_per_s.push_back(deg_per_h_to_rad_per_s(row[0] * log.rate_factors[0]));
      if (log.applied_column) {
        s.applied_rad_per_s.push_back(deg_per_h_to_rad_per_s(row[applied_at] * log.applied_factor));
      }
      if (log.resets_column) s.resets.push_back(static_cast<std::int64_t>(row[resets_at]));
      if (log.angle_column) angle_deg.push_back(row[angle_at] * log.angle_factor);
    }
  }
  if (s.size() < 30) throw InputError(fmt::format("{}: {} samples; analyze needs at least 30", o.path, s.size()));
  if (!profile_path.empty()) {
    s.applied_rad_per_s = applied_from_profile(profile_path, read_profile(profile_path, o, log.to_deg_per_h), s.time_s);
  } else if (!log.applied_column) {
    set_applied_from_angle(o, angle_deg, s);
  }
  return s;
}

}  // namespace foglab
