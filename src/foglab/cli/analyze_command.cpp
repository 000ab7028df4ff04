// `foglab analyze LOG [--time-col C --rate-col C --applied-col C --units U --profile FILE --ramp-reset R
//                      --gyro GYRO.toml --block N --z Z]`: dead band, bias and scale factor from a recorded sweep.
// The output is paired with the applied rate (a column of the log, or a profile file of time and applied rate,
// interpolated onto the log's times). Three results:
//   block averages of output against applied rate;
//   the zero-output interval, model-free: the longest flat run of blocks (analysis/zero_output_interval.hpp; the
//     locked output of a swept gyro is the plateau (tau/k) dOmega/dt, not zero);
//   the fit of the exact swept model (analysis/swept_lock_fit.hpp), seeded by the interval: the static band, bias,
//     scale-factor error and time constant tau/k, each with its sigma. The SPEC fields come from the fit.
// bias is the input-equivalent offset inside the loop (Omega_in = applied + bias), so the band is centred on -bias.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "foglab/analysis/block_average.hpp"
#include "foglab/plant/crosstalk.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/analysis/swept_lock_fit.hpp"
#include "foglab/analysis/zero_output_interval.hpp"
#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/log_options.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/report/sweep_charts.hpp"

namespace foglab::cli {
namespace {

struct AnalyzeOptions {
  CommonOptions common;
  ReportOptions report;
  LogOptions log;
  std::string profile;
  std::string ramp_reset;
  std::int64_t block = 0;  // 0: 1/400 of the log
  double z = 4.0;
};

struct Series {
  std::vector<double> time_s, applied, output;
  std::vector<std::int64_t> resets;  // per sample, when the log has a `resets` column
};

// With --gyro and a phase-domain crosstalk model: the dead-band procedures' own analysis (zero-output reading bounded
// by resets, windowed fit of the swept loop with the gyro's tau, K_s and crosstalk shape) on block means of the log.
std::optional<DeadbandResult> gyro_model_analysis(const GyroConfig& config, const Series& s) {
  // The procedures' reading bounds the lock by the ramp's resets: a log without a `resets` column takes the log-only fit.
  if (!has_phase_crosstalk(config.crosstalk) || s.output.size() < 64 || s.resets.size() != s.output.size()) {
    return std::nullopt;
  }
  const std::size_t m = std::max<std::size_t>(1, s.output.size() / 3000);
  SweepRecord rec;
  const double dt = (s.time_s.back() - s.time_s.front()) / static_cast<double>(s.time_s.size() - 1);
  rec.block_s = dt * static_cast<double>(m);
  for (std::size_t b = 0; b + m <= s.output.size(); b += m) {
    double t = 0.0, in = 0.0, out = 0.0;
    std::int64_t resets = 0;
    for (std::size_t i = b; i < b + m; ++i) {
      t += s.time_s[i];
      in += deg_per_h_to_rad_per_s(s.applied[i]);
      out += deg_per_h_to_rad_per_s(s.output[i]);
      if (!s.resets.empty()) resets += s.resets[i];
    }
    rec.time_s.push_back(t / static_cast<double>(m));
    rec.input_rad_per_s.push_back(in / static_cast<double>(m));
    rec.output_rad_per_s.push_back(out / static_cast<double>(m));
    if (!s.resets.empty()) rec.resets.push_back(resets);
  }
  DeadbandResult r = analyze_sweep(config, std::move(rec), DeadbandMethod::kInjected);
  if (!r.fit_ok) return std::nullopt;
  return r;
}

// Applied rate from a profile file (time_s or column 0, applied_deg_per_h or column 1), linear in between.
// The profile is read under the log's limits (--max-rows, the rate and time bounds of log_options.hpp).
std::vector<double> applied_from_profile(const std::string& path, const LogOptions& lo, double to_deg_per_h,
                                         const std::vector<double>& times) {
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
      pa.push_back(block[2 * i + 1] * to_deg_per_h);
    }
  }
  if (pt.size() < 2) throw InputError(located_message(path, 0, "--profile", "needs at least two rows"));
  std::vector<double> out(times.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if (t < pt.front() || t > pt.back()) {
      throw InputError(located_message(path, 0, "--profile",
                                       fmt::format("the log's time {:.9g} s is outside the profile's [{:.9g}, {:.9g}] s",
                                                   t, pt.front(), pt.back())));
    }
    while (j + 2 < pt.size() && pt[j + 1] < t) ++j;
    const double w = (t - pt[j]) / (pt[j + 1] - pt[j]);
    out[i] = pa[j] + w * (pa[j + 1] - pa[j]);
  }
  return out;
}

LockArchitecture architecture(const AnalyzeOptions& o) {
  std::string name = o.ramp_reset;
  if (name.empty() && !o.log.gyro.empty()) {
    switch (load_gyro_config(o.log.gyro).loop.ramp_reset) {
      case RampReset::kWrap: name = "wrap"; break;
      case RampReset::kCentered: name = "centered"; break;
      case RampReset::kBipolar: name = "bipolar"; break;
    }
  }
  if (name == "wrap") return LockArchitecture::kWrap;
  if (name == "centered") return LockArchitecture::kCentered;
  return LockArchitecture::kBipolar;
}

nlohmann::ordered_json or_null(bool ok, double v) { return ok ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }

int run_analyze(const AnalyzeOptions& o) {
  check_report_option(o.report);
  const LockArchitecture arch = architecture(o);
  OpenedLog log = open_rate_log(o.log, /*want_applied=*/o.profile.empty(), /*allow_several_rates=*/false);
  if (o.profile.empty() && !log.applied_column) {
    throw InputError(o.log.path + ": --applied-col: no applied_deg_per_h column; name one or give --profile FILE");
  }
  if (!log.time_column && !(log.nominal_interval_s > 0.0)) {
    throw InputError(o.log.path + ": no time column: name one with --time-col or give --rate-hz");
  }
  Series s;
  {
    std::optional<TimestampCheck> check;
    if (log.time_column) check.emplace(o.log.path, log.reader->columns()[*log.time_column], log.nominal_interval_s);
    const std::size_t width = log.reader->selected().size();
    std::vector<double> block(width * 8192);
    while (const std::size_t rows = log.reader->read(block)) {
      for (std::size_t r = 0; r < rows; ++r) {
        const double* row = block.data() + r * width;
        const double t = log.time_column ? row[width - 1]
                                         : static_cast<double>(s.output.size()) * log.nominal_interval_s;
        if (check) check->add(t, log.reader->line_of(r));
        s.time_s.push_back(t);
        s.output.push_back(row[0] * log.to_deg_per_h);
        if (log.applied_column) s.applied.push_back(row[1] * log.to_deg_per_h);
        if (log.resets_column) s.resets.push_back(static_cast<std::int64_t>(row[2]));
      }
    }
  }
  if (s.output.size() < 30) throw InputError(fmt::format("{}: {} samples; analyze needs at least 30", o.log.path,
                                                         s.output.size()));
  if (!o.profile.empty()) s.applied = applied_from_profile(o.profile, o.log, log.to_deg_per_h, s.time_s);
  // A dead band is read from the output against an applied rate that crosses it: a log whose applied rate does not
  // vary is no sweep (a static log is for `foglab allan`).
  const auto [applied_min, applied_max] = std::minmax_element(s.applied.begin(), s.applied.end());
  if (!(*applied_max > *applied_min)) {
    throw InputError(fmt::format("{}: the applied rate is constant ({:.6g} deg/h): analyze reads a dead band from a "
                                 "sweep of the applied rate (for a static log, use foglab allan)",
                                 o.log.path, *applied_min));
  }

  // The zero-output interval is a run of blocks around a seed block: at least 3 blocks.
  if (o.block > 0 && static_cast<std::size_t>(o.block) > s.output.size() / 3) {
    throw InputError(fmt::format("--block: {} samples per block leave fewer than 3 blocks of the log's {} samples",
                                 o.block, s.output.size()));
  }
  const std::size_t block_size =
      o.block > 0 ? static_cast<std::size_t>(o.block) : std::max<std::size_t>(1, s.output.size() / 400);
  const auto blocks = block_averages(s.time_s, s.applied, s.output, block_size);
  const auto zone = zero_output_interval(blocks, o.z);

  nlohmann::ordered_json j;
  j["log"] = o.log.path;
  j["samples"] = s.output.size();
  j["ramp_reset"] = arch == LockArchitecture::kWrap ? "wrap" : arch == LockArchitecture::kCentered ? "centered"
                                                                                                   : "bipolar";
  std::optional<DerivedQuantities> gyro;
  if (!o.log.gyro.empty()) gyro = derive(load_gyro_config(o.log.gyro));

  // The gyro-model analysis first: when it fits, the slower log-only fit is not needed.
  std::optional<DeadbandResult> model;
  if (!o.log.gyro.empty()) model = gyro_model_analysis(load_gyro_config(o.log.gyro), s);
  std::optional<SweptLockFit> fit;
  if (zone && !model) {
    // Seeds: the exit edge is where the lock broke less the lag of u behind -Omega_in (the plateau); the entry edge
    // is near the applied rate of the last reset before lock (the reset period diverges at the edge).
    const double sign = zone->sweep_rate_per_s >= 0.0 ? 1.0 : -1.0;
    double exit_edge = (sign > 0.0 ? zone->upper : zone->lower) - zone->plateau;
    double entry_edge = sign > 0.0 ? zone->lower : zone->upper;
    const SweepStart last = find_sweep_start(s.output, blocks[zone->first_block].first,
                                             0.5 * (zone->upper - zone->lower), sign, 1);
    if (last.after_reset) entry_edge = s.applied[last.first_sample - 1];
    const double lo = std::min(entry_edge, exit_edge), hi = std::max(entry_edge, exit_edge);
    SweptLockParams guess;
    const double width = hi - lo;
    guess.span = std::max(arch == LockArchitecture::kBipolar ? 0.5 * width : width, 1e-12);
    guess.bias = arch == LockArchitecture::kWrap ? -hi : -0.5 * (hi + lo);
    const double duration = blocks[zone->first_block + zone->blocks - 1].time_s - blocks[zone->first_block].time_s;
    const double tc = zone->sweep_rate_per_s != 0.0 ? zone->plateau / zone->sweep_rate_per_s : 0.0;
    guess.time_constant_s = tc > 0.0 && tc < duration ? tc : std::max(duration / 50.0, 1e-6);
    const std::size_t end =
        find_sweep_end(s.output, blocks[zone->first_block + zone->blocks - 1].first + block_size - 1, guess.span, sign);
    // Far blocks of ~20 T hold >= 10 reset periods down to 1.3 half-widths from a bipolar band.
    const double period = (s.time_s.back() - s.time_s.front()) / static_cast<double>(s.time_s.size() - 1);
    const auto far_block = static_cast<std::size_t>(std::max(1.0, std::round(20.0 * guess.time_constant_s / period)));
    // Start after the third-, second- or last reset before lock: the earlier, the more the entry edge is measured,
    // but the more the sawtooth's phase can trap the fit. Keep the one whose window fits best.
    for (int resets = 3; resets >= 1; --resets) {
      const SweepStart start = find_sweep_start(s.output, blocks[zone->first_block].first, guess.span, sign, resets);
      if (start.first_sample + 10 > end) continue;
      SweptLockFit f = fit_swept_lock(s.time_s, s.applied, s.output, arch, guess, start, end, far_block);
      if (!f.failed && (!fit || f.residual_rms < fit->residual_rms)) fit = f;
      if (!start.after_reset) break;
    }
  }
  // Without a band: the straight line output = (1 + eps)(applied + bias).
  double line_eps = 0.0, line_bias = 0.0;
  {
    const double n = static_cast<double>(s.output.size());
    double ma = 0.0, my = 0.0;
    for (std::size_t i = 0; i < s.output.size(); ++i) {
      ma += s.applied[i];
      my += s.output[i];
    }
    ma /= n;
    my /= n;
    double saa = 0.0, say = 0.0;
    for (std::size_t i = 0; i < s.output.size(); ++i) {
      saa += (s.applied[i] - ma) * (s.applied[i] - ma);
      say += (s.applied[i] - ma) * (s.output[i] - my);
    }
    const double gain = saa > 0.0 ? say / saa : 1.0;
    line_eps = gain - 1.0;
    line_bias = gain != 0.0 ? (my - gain * ma) / gain : 0.0;
  }

  const bool have = fit.has_value();
  j["method"] = model ? "gyro-model fit" : have ? "fit" : "line (no zero-output interval found)";
  j["lower_deg_per_h"] = or_null(have, have ? fit->lower : 0.0);
  j["upper_deg_per_h"] = or_null(have, have ? fit->upper : 0.0);
  j["half_width_deg_per_h"] = or_null(have, have ? fit->half_width : 0.0);
  j["center_deg_per_h"] = or_null(have, have ? 0.5 * (fit->lower + fit->upper) : 0.0);
  j["bias_deg_per_h"] = have ? fit->value.bias : line_bias;
  j["scale_factor_error_ppm"] = 1e6 * (have ? fit->value.scale_error : line_eps);
  if (model) {
    // The gyro-model fit is the best estimate; the log-only fit stays below under "fit".
    j["lower_deg_per_h"] = rad_per_s_to_deg_per_h(model->lower_rad_per_s);
    j["upper_deg_per_h"] = rad_per_s_to_deg_per_h(model->upper_rad_per_s);
    j["half_width_deg_per_h"] = rad_per_s_to_deg_per_h(0.5 * (model->upper_rad_per_s - model->lower_rad_per_s));
    j["center_deg_per_h"] = rad_per_s_to_deg_per_h(0.5 * (model->upper_rad_per_s + model->lower_rad_per_s));
    j["bias_deg_per_h"] = rad_per_s_to_deg_per_h(model->fit.params.bias_rad_per_s);
    j["scale_factor_error_ppm"] = nullptr;  // the gyro-model fit has no scale-factor term
    j["k_estimate"] = model->k_estimate;
    j["gyro_model_fit"] = {{"scale", model->fit.params.scale},
                           {"scale_sd", model->fit.scale_sd},
                           {"bias_sd_deg_per_h", rad_per_s_to_deg_per_h(model->fit.bias_sd_rad_per_s)},
                           {"half_width_sd_deg_per_h", rad_per_s_to_deg_per_h(model->fit_half_width_sd_rad_per_s)},
                           {"k_estimate", model->k_estimate},
                           {"residual_rms_deg_per_h", rad_per_s_to_deg_per_h(model->fit.residual_rms_rad_per_s)},
                           {"window_bounded_by_resets", model->raw.from_resets}};
  }
  if (have) {
    const SweptLockFit& f = *fit;
    j["lower_sigma_deg_per_h"] = f.lower_sigma;
    j["upper_sigma_deg_per_h"] = f.upper_sigma;
    j["half_width_sigma_deg_per_h"] = f.half_width_sigma;
    j["bias_sigma_deg_per_h"] = f.sigma.bias;
    j["scale_factor_error_sigma_ppm"] = 1e6 * f.sigma.scale_error;
    j["time_constant_s"] = f.value.time_constant_s;
    j["time_constant_sigma_s"] = f.sigma.time_constant_s;
    if (gyro) {
      // h = 2 pi k / K_s and T = tau / k.
      j["k_estimate"] = deg_per_h_to_rad_per_s(f.value.span) * gyro->sagnac_scale_s / kTwoPi;
      j["k_from_time_constant"] = gyro->tau_s / f.value.time_constant_s;
    } else {
      j["k_estimate"] = nullptr;
    }
    j["fit"] = {{"converged", f.converged}, {"iterations", f.iterations},
                {"residual_rms_deg_per_h", f.residual_rms}, {"span_deg_per_h", f.value.span},
                {"first_sample", f.start.first_sample}, {"end_sample", f.end}, {"samples_fitted", f.samples_fitted},
                {"far_blocks", f.far_blocks},
                {"starts", f.start.after_reset ? "after the last reset before lock" : "locked"}};
    if (f.start.after_reset) j["fit"]["reset_time_s"] = f.value.start_time_s;
  }
  if (zone) {
    nlohmann::ordered_json zj;
    zj["lower_deg_per_h"] = zone->lower;
    zj["upper_deg_per_h"] = zone->upper;
    zj["plateau_deg_per_h"] = zone->plateau;
    zj["plateau_se_deg_per_h"] = zone->plateau_se;
    zj["sweep_rate_deg_per_h_per_s"] = zone->sweep_rate_per_s;
    zj["blocks"] = zone->blocks;
    zj["z"] = o.z;
    if (gyro && zone->plateau != 0.0) zj["k_from_plateau"] = gyro->tau_s * zone->sweep_rate_per_s / zone->plateau;
    j["zero_output_interval"] = zj;
  } else {
    j["zero_output_interval"] = nullptr;
  }
  nlohmann::ordered_json ba = nlohmann::ordered_json::array(), bo = ba, bs = ba;
  for (const Block& b : blocks) {
    ba.push_back(b.applied);
    bo.push_back(b.output);
    bs.push_back(b.output_se);
  }
  j["block_size"] = block_size;
  j["block_applied_deg_per_h"] = ba;
  j["block_output_deg_per_h"] = bo;
  j["block_output_se_deg_per_h"] = bs;
  if (!o.report.path.empty()) {
    LogSweep sweep{s.time_s, s.applied, s.output, blocks, std::nullopt, std::nullopt, {}};
    if (model) {
      sweep.band_deg_per_h = {{j["lower_deg_per_h"].get<double>(), j["upper_deg_per_h"].get<double>()}};
    } else if (have) {
      sweep.band_deg_per_h = {{fit->lower, fit->upper}};
      const std::vector<double> predicted = swept_lock_model(fit->value, arch, s.time_s, s.applied, fit->start);
      sweep.model_deg_per_h.assign(s.output.size(), std::numeric_limits<double>::quiet_NaN());
      for (std::size_t i = fit->start.first_sample; i < std::min(fit->end, s.output.size()) && !predicted.empty(); ++i) {
        sweep.model_deg_per_h[i] = predicted[i - fit->start.first_sample];
      }
    }
    if (zone) {
      sweep.zero_output_time_s = {{blocks[zone->first_block].time_s,
                                   blocks[zone->first_block + zone->blocks - 1].time_s}};
    }
    std::vector<Chart> charts = log_sweep_charts(sweep);
    if (model) {
      for (Chart& c : sweep_charts(load_gyro_config(o.log.gyro), *model)) {
        c.id = "gyro-model-" + c.id;
        c.title = "Gyro-model fit on the log's block means: " + c.title;
        charts.push_back(std::move(c));
      }
    }
    write_command_report(o.report, "analyze", "foglab analyze: " + o.log.path,
                         o.log.gyro.empty() ? nlohmann::ordered_json() : config_to_json(load_gyro_config(o.log.gyro)),
                         j, std::move(charts));
  }

  if (o.common.json) {
    print_json(j);
    return 0;
  }
  std::cout << fmt::format("foglab analyze: {}, {} samples, {} blocks of {}, ramp reset {}\n", o.log.path,
                           s.output.size(), blocks.size(), block_size, j["ramp_reset"].get<std::string>());
  if (zone) {
    std::cout << fmt::format("  zero-output interval (flat within {} se)  [{:.6g}, {:.6g}] deg/h, plateau {:.4g} deg/h\n",
                             o.z, zone->lower, zone->upper, zone->plateau);
  } else {
    std::cout << "  no zero-output interval: the output follows the applied rate everywhere\n";
  }
  if (model) {
    std::cout << fmt::format(
        "  gyro-model fit (--gyro)                [{:.6g}, {:.6g}] deg/h, half width {:.6g} +- {:.2g} deg/h\n"
        "  bias (input-equivalent)                 {:.6g} +- {:.2g} deg/h, k {:.5g}\n"
        "  scale-factor error                      not measured by the gyro-model fit\n",
        j["lower_deg_per_h"].get<double>(), j["upper_deg_per_h"].get<double>(), j["half_width_deg_per_h"].get<double>(),
        rad_per_s_to_deg_per_h(model->fit_half_width_sd_rad_per_s), j["bias_deg_per_h"].get<double>(),
        rad_per_s_to_deg_per_h(model->fit.bias_sd_rad_per_s), model->k_estimate);
  } else if (have) {
    const SweptLockFit& f = *fit;
    std::cout << fmt::format(
        "  fitted static band                     [{:.6g} +- {:.2g}, {:.6g} +- {:.2g}] deg/h\n"
        "  half width                              {:.6g} +- {:.2g} deg/h\n"
        "  bias (input-equivalent)                 {:.6g} +- {:.2g} deg/h\n"
        "  scale-factor error                      {:.6g} +- {:.2g} ppm\n"
        "  time constant tau/k                     {:.6g} +- {:.2g} s{}\n",
        f.lower, f.lower_sigma, f.upper, f.upper_sigma, f.half_width, f.half_width_sigma, f.value.bias,
        f.sigma.bias, 1e6 * f.value.scale_error, 1e6 * f.sigma.scale_error, f.value.time_constant_s,
        f.sigma.time_constant_s, f.converged ? "" : "  (fit did not converge)");
  } else {
    std::cout << fmt::format("  bias {:.6g} deg/h, scale-factor error {:.6g} ppm (straight line)\n", line_bias,
                             1e6 * line_eps);
  }
  return 0;
}

}  // namespace

Command register_analyze(CLI::App& root) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* app = root.add_subcommand("analyze", "dead band, bias and scale factor from a recorded sweep");
  add_log_options(*app, o->log, /*with_applied=*/true, kDefaultAnalyzeMaxRows);
  app->add_option("--profile", o->profile, "applied-rate profile: time_s, applied_deg_per_h (or columns 0, 1)")
      ->type_name("FILE");
  app->add_option("--ramp-reset", o->ramp_reset, "reset architecture of the gyro (default: --gyro's, else bipolar)")
      ->check(CLI::IsMember({"wrap", "centered", "bipolar"}));
  // A block of up to 1e12 samples: far beyond any log that fits in memory (three doubles per sample are kept).
  app->add_option("--block", o->block, "samples per block average (default: 1/400 of the log)")
      ->type_name("N")
      ->check(whole_number_in(1, 1'000'000'000'000));
  // Blocks within z standard errors count as flat. Beyond 10 se a Gaussian block is never rejected (p < 1e-23)
  // while the sweep's slope merges into the plateau: a larger z only hides the band (and 1e308 overflowed).
  app->add_option("--z", o->z, "flatness criterion in standard errors, (0, 10] (default 4)")
      ->type_name("Z")
      ->check(number_in({.min = 0.0, .max = 10.0, .min_open = true}));
  add_output_options(*app, o->common);
  add_report_options(*app, o->report);
  return {app, [o] { return run_analyze(*o); }};
}

}  // namespace foglab::cli
