#include "foglab/cli/sweep_log_reader.hpp"

#include <optional>
#include <vector>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/stimulus/rate_profile.hpp"

namespace foglab::cli {
namespace {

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

SweepLog read_sweep_log(const LogOptions& o, const std::string& profile_path) {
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

}  // namespace foglab::cli
