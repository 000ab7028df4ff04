// `foglab allan LOG [--rate-col C[,C...] --time-col C --units U --rate-hz F --taus octave|decade|all|LIST
//                    --modified --confidence P --gyro GYRO.toml]`: overlapping Allan deviation and the IEEE 952 noise
// terms of one or more rate columns. The log streams through: per column one double per sample (the integrated
// angle) stays in memory, time is checked on the fly. Rates are converted to deg/h as they are read.
// With several rate columns the SPEC fields at the top describe the first, and "axes" holds every column.
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "foglab/analysis/allan_analysis.hpp"
#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/log_options.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/log_reader.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/io/timestamp_check.hpp"
#include "foglab/procedures/allan_log.hpp"
#include "foglab/report/analysis_charts.hpp"

namespace foglab::cli {
namespace {

struct AllanCliOptions {
  CommonOptions common;
  ReportOptions report;
  LogOptions log;
  std::string taus = "octave";
  bool modified = false;
  double confidence = 0.683;
};

// --taus: a grid name or a list of durations.
void parse_taus(const std::string& text, AllanOptions& out) {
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

// The text table of one column: the curve, then each noise term's readout and fit.
std::string axis_text(const AllanAxisResult& a) {
  std::string out = fmt::format("  column '{}', {} samples, tau0 {:.6g} s, mean {:.6g} deg/h\n", a.column, a.samples,
                                a.tau0_s, a.mean_rate_deg_per_h);
  out += fmt::format("  {:>12} {:>14} {:>14} {:>14} {:>9}  {}\n", "tau_s", "adev_deg/h", "lower", "upper", "edf",
                     "noise");
  for (const AllanPoint& p : a.adev) {
    out += fmt::format("  {:>12.6g} {:>14.6g} {:>14.6g} {:>14.6g} {:>9.4g}  {}\n", p.tau_s, p.deviation, p.lower,
                       p.upper, p.edf, noise_type_name(p.noise));
  }
  for (const NoiseTermKey& t : kNoiseTermKeys) {
    const auto i = static_cast<std::size_t>(t.term);
    const auto& r = a.readouts[t.term];
    const std::string read = r ? fmt::format("{:.4g} [{:.4g}, {:.4g}] at tau {:.4g} s", r->value * t.scale,
                                             r->lower * t.scale, r->upper * t.scale, r->tau_s)
                               : "not on the curve";
    const std::string fitted = a.fit ? fmt::format("fit {:.4g} +- {:.2g}{}", a.fit->value[i] * t.scale,
                                                   a.fit->sigma[i] * t.scale, a.fit->active[i] ? "" : " (bound)")
                                     : "";
    out += fmt::format("  {:<40} {:<44} {}\n", t.key, read, fitted);
  }
  return out;
}

int run_allan(const AllanCliOptions& o) {
  check_report_option(o.report);
  AllanOptions opt;
  opt.modified = o.modified;
  opt.confidence = o.confidence;
  parse_taus(o.taus, opt);
  OpenedLog log = open_rate_log(o.log, /*want_applied=*/false);
  const std::size_t nrates = log.rate_columns.size();
  std::vector<IntegratedAngle> angles(nrates);
  for (auto& a : angles) a.reserve(log.reader->rows_hint());
  std::optional<TimestampCheck> check;
  if (log.time_column) check.emplace(o.log.path, log.reader->columns()[*log.time_column], log.nominal_interval_s);
  const std::size_t width = log.reader->selected().size();
  std::vector<double> block(width * 16384);
  // Progress over the reading when the format states its length (.npy).
  const auto hint = static_cast<double>(log.reader->rows_hint());
  const std::unique_ptr<Progress> progress =
      hint > 0.0 ? make_command_progress("allan", hint, "samples", o.common, o.report) : nullptr;
  double rows_read = 0.0;
  while (const std::size_t rows = log.reader->read(block)) {
    rows_read += static_cast<double>(rows);
    if (progress) progress->update(rows_read);
    if (check) {
      for (std::size_t r = 0; r < rows; ++r) check->add(block[r * width + width - 1], log.reader->line_of(r));
    }
    if (log.to_deg_per_h != 1.0) {
      for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t c = 0; c < nrates; ++c) block[r * width + c] *= log.to_deg_per_h;
      }
    }
    for (std::size_t c = 0; c < nrates; ++c) angles[c].add_strided(block.data() + c, rows, width);
  }
  if (progress) progress->finish();
  double tau0 = log.nominal_interval_s;
  std::optional<TimestampReport> report;
  if (check) report = check->report();
  if (!(tau0 > 0.0)) {
    if (!report || report->samples < 2) throw InputError(o.log.path + ": no time column: give --rate-hz");
    tau0 = report->mean_interval_s;
  }

  AllanLogResult r;
  r.log = o.log.path;
  r.units_in = o.log.units;
  std::vector<Chart> charts;
  for (std::size_t c = 0; c < nrates; ++c) {
    r.axes.push_back(analyze_allan_axis(o.log.path, log.reader->columns()[log.rate_columns[c]], angles[c], tau0, opt));
    const AllanAxisResult& a = r.axes.back();
    if (!o.report.path.empty()) charts.push_back(allan_chart(a.column, a.adev, a.fit ? &*a.fit : nullptr, o.confidence));
  }
  if (report) {
    r.timestamps = *report;
    r.warnings = timestamp_warnings(*report, log.nominal_interval_s);
  }
  r.tau0_source = log.nominal_interval_s > 0.0 ? "--rate-hz" : "time column (mean interval)";
  const nlohmann::ordered_json j = to_json(r);
  write_command_report(o.report, "allan", "foglab allan: " + o.log.path, nullptr, j, std::move(charts));
  if (!o.common.json) {
    for (const auto& w : r.warnings) std::cerr << "foglab allan: warning: " << w << '\n';
  }
  if (o.common.json) {
    print_json(j);
    return 0;
  }
  std::cout << "foglab allan: " << o.log.path << '\n';
  for (const AllanAxisResult& a : r.axes) std::cout << axis_text(a);
  return 0;
}

}  // namespace

Command register_allan(CLI::App& root) {
  auto o = std::make_shared<AllanCliOptions>();
  CLI::App* app = root.add_subcommand("allan", "overlapping Allan deviation and IEEE 952 noise terms of a rate log");
  add_log_options(*app, o->log, /*with_applied=*/false, kDefaultAllanMaxRows);
  app->add_option("--taus", o->taus, "octave | decade (1-2-5) | all | a list of taus: 0.1,1,10 (s unless suffixed)")
      ->type_name("GRID");
  app->add_flag("--modified", o->modified, "also the modified Allan deviation (mdev_* fields)");
  // Up to 1 - 1e-6 (4.9 sigma): beyond, (1 + P) / 2 rounds toward 1 in double and the chi-square quantile of the
  // interval's lower end overflows (0.9999999999999999 did).
  app->add_option("--confidence", o->confidence, "two-sided confidence of the intervals (default 0.683)")
      ->type_name("P")
      ->check(number_in({.min = 0.0, .max = 0.999999, .min_open = true}));
  add_output_options(*app, o->common);
  add_report_options(*app, o->report);
  return {app, [o] { return run_allan(*o); }};
}

}  // namespace foglab::cli
