#include "foglab/procedures/allan_log.hpp"

#include <sstream>

#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"

namespace foglab {

void parse_allan_taus(const std::string& text, AllanOptions& out) {
  out.grid.reset();
  out.taus_s.clear();
  if (text == "octave") out.grid = TauGrid::kOctave;
  if (text == "decade") out.grid = TauGrid::kDecade;
  if (text == "all") out.grid = TauGrid::kAll;
  if (out.grid) return;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const double tau = parse_duration_s(item, "--taus");
    if (!(tau > 0.0)) throw InputError("--taus: '" + item + "' must be a positive duration");
    out.taus_s.push_back(tau);
  }
  if (out.taus_s.empty()) throw InputError("--taus: expected octave, decade, all or a list like 0.1,1,10");
}

AllanLogResult analyze_allan_log(const LogOptions& o, const AllanOptions& opt,
                                 const std::function<void(double done, double total)>& progress) {
  OpenedLog log = open_rate_log(o, /*want_applied=*/false);
  const std::size_t nrates = log.rate_columns.size();
  std::vector<IntegratedAngle> angles(nrates);
  for (auto& a : angles) a.reserve(log.reader->rows_hint());
  std::optional<TimestampCheck> check;
  if (log.time_column) check.emplace(o.path, log.reader->columns()[*log.time_column], log.nominal_interval_s);
  const std::size_t width = log.reader->selected().size();
  std::vector<double> block(width * 16384);
  const auto hint = static_cast<double>(log.reader->rows_hint());
  double rows_read = 0.0;
  while (const std::size_t rows = log.reader->read(block)) {
    rows_read += static_cast<double>(rows);
    if (progress && hint > 0.0) progress(rows_read, hint);
    if (check) {
      try {
        for (std::size_t r = 0; r < rows; ++r) {
          check->add(block[r * width + width - 1] * log.time_factor, log.reader->line_of(r));
        }
      } catch (const InputError& e) {
        if (log.assumed.empty()) throw;
        throw InputError(std::string(e.what()) + " (column 0 taken as time: give --rate-col and --rate-hz if it is not)");
      }
    }
    for (std::size_t c = 0; c < nrates; ++c) {
      if (log.rate_factors[c] == 1.0) continue;
      for (std::size_t r = 0; r < rows; ++r) block[r * width + c] *= log.rate_factors[c];
    }
    for (std::size_t c = 0; c < nrates; ++c) angles[c].add_strided(block.data() + c, rows, width);
  }
  double tau0 = log.nominal_interval_s;
  std::optional<TimestampReport> report;
  if (check) report = check->report();
  if (!(tau0 > 0.0)) {
    if (!report || report->samples < 2) throw InputError(o.path + ": no time column: give --rate-hz");
    tau0 = report->mean_interval_s;
  }

  AllanLogResult r;
  r.log = o.path;
  r.units_in = o.units;
  for (std::size_t c = 0; c < nrates; ++c) {
    r.axes.push_back(analyze_allan_axis(o.path, log.reader->columns()[log.rate_columns[c]], angles[c], tau0, opt));
  }
  if (!log.assumed.empty()) r.warnings.push_back(log.assumed);
  if (report) {
    r.timestamps = *report;
    for (std::string& w : timestamp_warnings(*report, log.nominal_interval_s)) r.warnings.push_back(std::move(w));
  }
  r.tau0_source = log.nominal_interval_s > 0.0 ? "--rate-hz" : "time column (mean interval)";
  return r;
}

}  // namespace foglab
