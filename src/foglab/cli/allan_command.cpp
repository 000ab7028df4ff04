// `foglab allan LOG [--rate-col C[,C...] --time-col C --units U --rate-hz F --taus octave|decade|all|LIST
//                    --modified --confidence P --gyro GYRO.toml]`: overlapping Allan deviation and the IEEE 952 noise
// terms of one or more rate columns. The log streams through: per column one double per sample (the integrated
// angle) stays in memory, time is checked on the fly. Rates are converted to deg/h as they are read.
// With several rate columns the SPEC fields at the top describe the first, and "axes" holds every column.
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "foglab/analysis/allan_deviation.hpp"
#include "foglab/analysis/integrated_angle.hpp"
#include "foglab/analysis/noise_terms.hpp"
#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/log_options.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/log_reader.hpp"
#include "foglab/io/timestamp_check.hpp"
#include "foglab/report/analysis_charts.hpp"

namespace foglab::cli {
namespace {

struct AllanOptions {
  CommonOptions common;
  ReportOptions report;
  LogOptions log;
  std::string taus = "octave";
  bool modified = false;
  double confidence = 0.683;
};

struct TauChoice {
  std::optional<TauGrid> grid;
  std::vector<double> list_s;
};

TauChoice parse_taus(const std::string& text) {
  if (text == "octave") return {TauGrid::kOctave, {}};
  if (text == "decade") return {TauGrid::kDecade, {}};
  if (text == "all") return {TauGrid::kAll, {}};
  TauChoice c;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const double tau = parse_duration_s(item, "--taus");
    if (!(tau > 0.0)) throw InputError("--taus: '" + item + "' must be a positive duration");
    c.list_s.push_back(tau);
  }
  if (c.list_s.empty()) throw InputError("--taus: expected octave, decade, all or a list like 0.1,1,10");
  return c;
}

// The conversions from the deg/h-based readouts to the units of the JSON names.
constexpr double kArwScale = 1.0 / 60.0;       // deg/h sqrt(s) -> deg/sqrt(h)
constexpr double kRrwScale = 60.0;             // deg/h / sqrt(s) -> deg/h/sqrt(h)
constexpr double kQuantScale = 1.0 / 3600.0;   // deg/h s -> deg
constexpr double kRampScale = 3600.0;          // deg/h / s -> deg/h/h

struct TermName {
  NoiseTerm term;
  const char* key;
  double scale;
};
constexpr TermName kTerms[] = {
    {NoiseTerm::kQuantization, "quantization_deg", kQuantScale},
    {NoiseTerm::kAngleRandomWalk, "arw_deg_per_sqrt_h", kArwScale},
    {NoiseTerm::kBiasInstability, "bias_instability_deg_per_h", 1.0},
    {NoiseTerm::kRateRandomWalk, "rate_random_walk_deg_per_h_per_sqrt_h", kRrwScale},
    {NoiseTerm::kRateRamp, "rate_ramp_deg_per_h_per_h", kRampScale},
};

// charts: when a report is wanted, the axis's chart goes there.
nlohmann::ordered_json axis_json(const std::string& column, const IntegratedAngle& angle, double tau0,
                                 const AllanOptions& o, const TauChoice& taus, std::vector<Chart>* charts) {
  const auto samples = static_cast<std::int64_t>(angle.samples());
  if (samples < 4) {
    throw InputError(fmt::format("{}: column '{}': {} samples, at least 4 are needed", o.log.path, column, samples));
  }
  auto sizes = [&](AllanKind kind) {
    if (!taus.grid) return cluster_sizes_for_taus(taus.list_s, tau0, samples, kind, "--taus");
    if (*taus.grid == TauGrid::kAll && samples > 200000) {
      throw InputError("--taus all: " + std::to_string(samples) +
                       " samples would need O(N^2) work; use octave, decade or a list (all allows 200000)");
    }
    return cluster_sizes(*taus.grid, samples, kind);
  };
  const auto adev = allan_deviation(angle.angle(), tau0, sizes(AllanKind::kOverlapping), AllanKind::kOverlapping,
                                    o.confidence);
  nlohmann::ordered_json j;
  j["column"] = column;
  j["samples"] = samples;
  j["tau0_s"] = tau0;
  j["mean_rate_deg_per_h"] = angle.mean_rate();
  j["confidence"] = o.confidence;
  auto arrays = [&](const std::vector<AllanPoint>& c, const std::string& prefix) {
    nlohmann::ordered_json tau = nlohmann::ordered_json::array(), dev = tau, lo = tau, hi = tau, edf = tau, m = tau,
                           noise = tau;
    for (const AllanPoint& p : c) {
      tau.push_back(p.tau_s);
      dev.push_back(p.deviation);
      lo.push_back(p.lower);
      hi.push_back(p.upper);
      edf.push_back(p.edf);
      m.push_back(p.m);
      noise.push_back(noise_type_name(p.noise));
    }
    if (prefix == "adev") j["tau_s"] = tau;
    else j[prefix + "_tau_s"] = tau;
    j[prefix + "_deg_per_h"] = dev;
    j[prefix + "_lower_deg_per_h"] = lo;
    j[prefix + "_upper_deg_per_h"] = hi;
    j[prefix + "_edf"] = edf;
    if (prefix == "adev") {
      j["cluster_size"] = m;
      j["noise_type"] = noise;
    }
  };
  arrays(adev, "adev");

  const NoiseReadouts readouts = read_noise_terms(adev);
  const bool can_fit = adev.size() >= 2;
  const NoiseFit fit = can_fit ? fit_noise_model(adev) : NoiseFit{};
  nlohmann::ordered_json read_j = nlohmann::ordered_json::object();
  nlohmann::ordered_json fit_j = nlohmann::ordered_json::object();
  for (const TermName& t : kTerms) {
    const auto idx = static_cast<std::size_t>(t.term);
    const auto& r = readouts[t.term];
    if (r) {
      read_j[t.key] = {{"value", r->value * t.scale}, {"lower", r->lower * t.scale}, {"upper", r->upper * t.scale},
                       {"tau_s", r->tau_s}};
    } else {
      read_j[t.key] = nullptr;
    }
    if (can_fit) {
      fit_j[t.key] = {{"value", fit.value[idx] * t.scale}, {"sigma", fit.sigma[idx] * t.scale},
                      {"active", fit.active[idx]}};
    }
  }
  if (can_fit) fit_j["chi2_per_dof"] = fit.chi2_per_dof;
  if (charts) charts->push_back(allan_chart(column, adev, can_fit ? &fit : nullptr, o.confidence));
  // The SPEC fields: the IEEE 952 readout, else the fitted term when the fit found it, else null.
  for (const TermName& t : kTerms) {
    const auto idx = static_cast<std::size_t>(t.term);
    if (const auto& r = readouts[t.term]) j[t.key] = r->value * t.scale;
    else if (can_fit && fit.active[idx]) j[t.key] = fit.value[idx] * t.scale;
    else j[t.key] = nullptr;
  }
  j["readouts"] = read_j;
  j["fit"] = fit_j;
  if (o.modified) arrays(allan_deviation(angle.angle(), tau0, sizes(AllanKind::kModified), AllanKind::kModified,
                                         o.confidence),
                         "mdev");
  return j;
}

int run_allan(const AllanOptions& o) {
  check_report_option(o.report);
  const TauChoice taus = parse_taus(o.taus);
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

  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  std::vector<Chart> charts;
  for (std::size_t c = 0; c < nrates; ++c) {
    axes.push_back(axis_json(log.reader->columns()[log.rate_columns[c]], angles[c], tau0, o, taus,
                             o.report.path.empty() ? nullptr : &charts));
  }
  nlohmann::ordered_json j;
  j["log"] = o.log.path;
  j["units_in"] = o.log.units;
  for (const auto& [k, v] : axes[0].items()) j[k] = v;
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  if (report) {
    j["timestamps"] = timestamps_json(*report);
    for (const std::string& w : timestamp_warnings(*report, log.nominal_interval_s)) warnings.push_back(w);
  } else {
    j["timestamps"] = nullptr;
  }
  j["tau0_source"] = log.nominal_interval_s > 0.0 ? "--rate-hz" : "time column (mean interval)";
  j["warnings"] = warnings;
  if (nrates > 1) j["axes"] = axes;
  write_command_report(o.report, "allan", "foglab allan: " + o.log.path, nullptr, j, std::move(charts));

  if (o.common.json) {
    print_json(j);
    return 0;
  }
  for (const auto& w : warnings) std::cerr << "foglab allan: warning: " << w.get<std::string>() << '\n';
  for (const auto& a : axes) {
    std::cout << fmt::format("foglab allan: {} column '{}', {} samples, tau0 {:.6g} s, mean {:.6g} deg/h\n",
                             o.log.path, a["column"].get<std::string>(), a["samples"].get<std::int64_t>(), tau0,
                             a["mean_rate_deg_per_h"].get<double>());
    std::cout << fmt::format("  {:>12} {:>14} {:>14} {:>14} {:>9}  {}\n", "tau_s", "adev_deg/h", "lower", "upper",
                             "edf", "noise");
    for (std::size_t i = 0; i < a["tau_s"].size(); ++i) {
      std::cout << fmt::format("  {:>12.6g} {:>14.6g} {:>14.6g} {:>14.6g} {:>9.4g}  {}\n", a["tau_s"][i].get<double>(),
                               a["adev_deg_per_h"][i].get<double>(), a["adev_lower_deg_per_h"][i].get<double>(),
                               a["adev_upper_deg_per_h"][i].get<double>(), a["adev_edf"][i].get<double>(),
                               a["noise_type"][i].get<std::string>());
    }
    for (const TermName& t : kTerms) {
      const auto& r = a["readouts"][t.key];
      const auto& f = a["fit"].contains(t.key) ? a["fit"][t.key] : nlohmann::ordered_json();
      std::string read = r.is_null() ? "not on the curve"
                                     : fmt::format("{:.4g} [{:.4g}, {:.4g}] at tau {:.4g} s", r["value"].get<double>(),
                                                   r["lower"].get<double>(), r["upper"].get<double>(),
                                                   r["tau_s"].get<double>());
      std::string fitted = f.is_null() ? "" : fmt::format("fit {:.4g} +- {:.2g}{}", f["value"].get<double>(),
                                                          f["sigma"].get<double>(),
                                                          f["active"].get<bool>() ? "" : " (bound)");
      std::cout << fmt::format("  {:<40} {:<44} {}\n", t.key, read, fitted);
    }
  }
  return 0;
}

}  // namespace

Command register_allan(CLI::App& root) {
  auto o = std::make_shared<AllanOptions>();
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
