// `foglab deadband GYRO.toml --method injected [--from R1 --to R2 --sweep-rate S] [--true-rate R]`
// `foglab deadband GYRO.toml --method turntable [--table-rate W --span A --tilt B]`
// The dead-band procedures of procedures/deadband_procedure.hpp, with SPEC.md's fields and the per-block data a
// plot needs. Defaults come from the configured model's closed-form band (with_defaults).
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/cli/report_options.hpp"
#include "foglab/cli/run_time_estimate.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/procedures/adaptive_edge_search.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/report/sweep_charts.hpp"

namespace foglab::cli {
namespace {

struct DeadbandCliOptions {
  CommonOptions common;
  ReportOptions report;
  std::string method = "injected";
  std::string from;
  std::string to;
  std::string sweep_rate;
  std::string true_rate = "0";
  double table_rate_deg_per_s = 0.001;
  double span_deg = 0.0;
  double tilt_deg = 0.0;
  std::string block;
  std::string out;
  std::string strategy = "linear";
  std::string engine = "phase";
  bool points = true;
  bool allow_long = false;
};

double dph(double rad_per_s) { return rad_per_s_to_deg_per_h(rad_per_s); }

nlohmann::ordered_json to_json(const GyroConfig& c, const DeadbandResult& r, const DeadbandOptions& o,
                               bool points) {
  const DerivedQuantities d = derive(c);
  nlohmann::ordered_json j;
  j["method"] = r.method == DeadbandMethod::kInjected ? "injected" : "turntable";
  j["lower_deg_per_h"] = dph(r.lower_rad_per_s);
  j["upper_deg_per_h"] = dph(r.upper_rad_per_s);
  j["half_width_deg_per_h"] = dph(0.5 * (r.upper_rad_per_s - r.lower_rad_per_s));
  j["center_deg_per_h"] = dph(0.5 * (r.upper_rad_per_s + r.lower_rad_per_s));
  j["half_width_source"] = r.source;
  j["k_estimate"] = r.k_estimate;
  j["gyro_time_s"] = r.gyro_time_s;
  if (r.method == DeadbandMethod::kTurntable) {
    j["zero_output_duration_s"] = r.raw.found ? r.raw.end_s - r.raw.start_s : 0.0;
    j["eq10_half_width_deg_per_h"] = dph(r.eq10_half_width_rad_per_s);
    j["table_rate_deg_per_s"] = o.table_rate_deg_per_s;
    j["span_deg"] = o.span_deg;
    j["tilt_deg"] = o.tilt_deg;
  } else {
    j["from_deg_per_h"] = dph(o.from_rad_per_s);
    j["to_deg_per_h"] = dph(o.to_rad_per_s);
    j["sweep_rate_deg_per_h_per_s"] = dph(o.sweep_rate_rad_per_s2);
    j["true_rate_deg_per_h"] = dph(o.true_rate_rad_per_s);
  }
  j["crosstalk_source"] = std::string(enum_to_name(c.crosstalk.source));
  j["engine"] = o.sample_engine ? "sample" : "phase";
  nlohmann::ordered_json fit;
  fit["ok"] = r.fit_ok;
  fit["scale"] = r.fit.params.scale;
  fit["scale_sd"] = r.fit.scale_sd;
  fit["bias_deg_per_h"] = dph(r.fit.params.bias_rad_per_s);
  fit["bias_sd_deg_per_h"] = dph(r.fit.bias_sd_rad_per_s);
  fit["lower_deg_per_h"] = dph(r.fit_lower_rad_per_s);
  fit["upper_deg_per_h"] = dph(r.fit_upper_rad_per_s);
  fit["half_width_sd_deg_per_h"] = dph(r.fit_half_width_sd_rad_per_s);
  fit["residual_rms_deg_per_h"] = dph(r.fit.residual_rms_rad_per_s);
  fit["iterations"] = r.fit.iterations;
  fit["model"] = r.fit_model;
  fit["locked_ramp_spread_rad"] = r.locked_spread_rad;
  fit["exit_time_sd_s"] = r.exit_time_sd_s;
  // The ARW the record's noise shows: sigma_phi = sqrt(2 D tau) per transit time, N = sigma_phi sqrt(tau) / K_s.
  fit["arw_estimate_deg_per_sqrt_h"] =
      std::sqrt(2.0 * r.diffusion_rad2_per_s * d.tau_s) * std::sqrt(d.tau_s) / d.sagnac_scale_s * kDegPerRad * 60.0;
  fit["initial_ramp_rad"] = r.fit.window.initial_ramp_rad;
  fit["window_start_s"] = r.record.size() ? r.record.time_s[r.fit.window.first] - 0.5 * r.record.block_s : 0.0;
  fit["window_end_s"] =
      r.record.size() && r.fit.window.last > 0 ? r.record.time_s[r.fit.window.last - 1] + 0.5 * r.record.block_s : 0.0;
  j["fit"] = fit;
  nlohmann::ordered_json raw;
  raw["found"] = r.raw.found;
  raw["lower_deg_per_h"] = dph(r.raw.lower_rad_per_s);
  raw["upper_deg_per_h"] = dph(r.raw.upper_rad_per_s);
  raw["half_width_deg_per_h"] = dph(0.5 * (r.raw.upper_rad_per_s - r.raw.lower_rad_per_s));
  raw["start_s"] = r.raw.start_s;
  raw["end_s"] = r.raw.end_s;
  raw["plateau_deg_per_h"] = dph(r.raw.plateau_rad_per_s);
  raw["k_plateau"] = r.k_plateau;
  raw["sweep_rate_deg_per_h_per_s"] = dph(r.raw.sweep_rate_rad_per_s2);
  raw["block_noise_deg_per_h"] = dph(r.raw.noise_rad_per_s);
  raw["window_blocks"] = r.raw.window_blocks;
  j["zero_output"] = raw;
  if (r.theory_lower_rad_per_s) {
    j["theory_lower_deg_per_h"] = dph(*r.theory_lower_rad_per_s);
    j["theory_upper_deg_per_h"] = dph(*r.theory_upper_rad_per_s);
  } else {
    j["theory_lower_deg_per_h"] = nullptr;
    j["theory_upper_deg_per_h"] = nullptr;
  }
  j["lsb_rate_deg_per_h"] = d.lsb_rate_deg_per_h;
  j["seed"] = c.noise.seed;
  if (points) {
    nlohmann::ordered_json p;
    p["block_s"] = r.record.block_s;
    std::vector<double> in(r.record.size());
    std::vector<double> out(r.record.size());
    for (std::size_t i = 0; i < r.record.size(); ++i) {
      in[i] = dph(r.record.input_rad_per_s[i]);
      out[i] = dph(r.record.output_rad_per_s[i]);
    }
    p["time_s"] = r.record.time_s;
    p["input_deg_per_h"] = in;
    p["output_deg_per_h"] = out;
    p["resets"] = r.record.resets;
    j["points"] = p;
  }
  return j;
}

// The adaptive search's dwells: the input level of each against the gyro time at its start.
Chart adaptive_dwell_chart(const AdaptiveSearchResult& a) {
  Chart c =
      make_chart("dwells", "Dwell levels of the adaptive edge search", "gyro time at the dwell's start (s)",
                 "input rate (deg/h)");
  std::vector<double> level;
  double t = 0.0;
  for (const Dwell& d : a.dwells) {
    c.x.push_back(t);
    level.push_back(dph(d.input_rad_per_s));
    t += d.duration_s;
  }
  c.add("dwell input rate", level, "points");
  c.caption = "Each dwell holds the input at one level and tells locked from not; the brackets close on the edges.";
  return c;
}

// --strategy adaptive: the dwell search of procedures/adaptive_edge_search.hpp, beside the gyro time the linear
// sweep needs for the same +-2 % with the model-free reading (its exit lags the edge by the plateau (tau/k) S, so
// S <= 2 % h k / tau: 250 T for the default +-2.5 h span).
int run_adaptive_cli(const GyroConfig& config, const DeadbandOptions& opt, bool json, const ReportOptions& report) {
  const AdaptiveSearchResult a = run_adaptive_search(config, opt);
  const double half = 0.5 * (a.upper_rad_per_s - a.lower_rad_per_s);
  const double span = std::abs(opt.to_rad_per_s - opt.from_rad_per_s);
  const double linear_time = span / (0.02 * half / a.time_constant_s);
  nlohmann::ordered_json j;
  j["method"] = "injected";
  j["strategy"] = "adaptive";
  j["lower_deg_per_h"] = dph(a.lower_rad_per_s);
  j["upper_deg_per_h"] = dph(a.upper_rad_per_s);
  j["half_width_deg_per_h"] = dph(half);
  j["center_deg_per_h"] = dph(0.5 * (a.upper_rad_per_s + a.lower_rad_per_s));
  j["half_width_source"] = "adaptive";
  j["engine"] = opt.sample_engine ? "sample" : "phase";
  j["k_estimate"] = derive(config).tau_s / a.time_constant_s;
  j["gyro_time_s"] = a.gyro_time_s;
  j["linear_sweep_gyro_time_s"] = linear_time;
  j["time_constant_s"] = a.time_constant_s;
  j["lower_bracket_deg_per_h"] = {dph(a.lower_bracket_rad_per_s[0]), dph(a.lower_bracket_rad_per_s[1])};
  j["upper_bracket_deg_per_h"] = {dph(a.upper_bracket_rad_per_s[0]), dph(a.upper_bracket_rad_per_s[1])};
  nlohmann::ordered_json dwells = nlohmann::ordered_json::array();
  for (const Dwell& d : a.dwells) {
    dwells.push_back({{"input_deg_per_h", dph(d.input_rad_per_s)}, {"duration_s", d.duration_s}, {"reset", d.reset},
                      {"reset_after_s", d.reset_after_s}, {"purpose", d.purpose}});
  }
  j["dwells"] = dwells;
  write_command_report(report, "deadband",
                       "foglab deadband: " + config.name + ", injected method, adaptive edge search",
                       config_to_json(config), j, {adaptive_dwell_chart(a)});
  if (json) {
    print_json(j);
    return 0;
  }
  std::cout << fmt::format(
      "foglab deadband: {} by the injected method, adaptive edge search\n"
      "  dead band                 [{:+.5f}, {:+.5f}] deg/h, half width {:.5f} deg/h (brackets +-2 %)\n"
      "  time constant tau/k       {:.4g} s (k = {:.4g})\n"
      "  gyro time                 {:.6g} s in {} dwells; a linear sweep reading +-2 % needs {:.6g} s\n",
      config.name, j["lower_deg_per_h"].get<double>(), j["upper_deg_per_h"].get<double>(), dph(half),
      a.time_constant_s, j["k_estimate"].get<double>(), a.gyro_time_s, a.dwells.size(), linear_time);
  return 0;
}

int run_deadband_cli(const DeadbandCliOptions& o) {
  const GyroConfig config = load_gyro(o.common);
  check_report_option(o.report);
  const DerivedQuantities d = derive(config);
  DeadbandOptions opt;
  opt.method = o.method == "turntable" ? DeadbandMethod::kTurntable : DeadbandMethod::kInjected;
  if (!o.from.empty() || !o.to.empty()) {
    if (o.from.empty() || o.to.empty()) throw InputError("--from and --to go together");
    opt.from_rad_per_s = parse_rate_arg(o.from, "--from", d);
    opt.to_rad_per_s = parse_rate_arg(o.to, "--to", d);
    if (opt.from_rad_per_s == opt.to_rad_per_s) throw InputError("--from and --to: must differ");
  }
  if (!o.sweep_rate.empty()) {
    opt.sweep_rate_rad_per_s2 = parse_rate_arg(o.sweep_rate, "--sweep-rate", d);
    if (!(opt.sweep_rate_rad_per_s2 > 0.0)) throw InputError("--sweep-rate: must be positive ((deg/h)/s)");
  }
  opt.true_rate_rad_per_s = parse_rate_arg(o.true_rate, "--true-rate", d);
  // The input during the sweep is true + earth + injected: at both ends inside the loop's unambiguous range.
  const double offset = opt.true_rate_rad_per_s + deg_per_h_to_rad_per_s(d.earth_rate_input_deg_per_h);
  check_unambiguous_rate(offset, "--true-rate", o.true_rate, config);
  if (!o.from.empty()) {
    check_unambiguous_rate(offset + opt.from_rad_per_s, "--from", o.from, config);
    check_unambiguous_rate(offset + opt.to_rad_per_s, "--to", o.to, config);
  }
  opt.table_rate_deg_per_s = o.table_rate_deg_per_s;
  opt.span_deg = o.span_deg;
  opt.tilt_deg = o.tilt_deg;
  if (!o.block.empty()) opt.block_s = parse_duration_s(o.block, "--block");
  opt.trace_path = o.out;
  opt.sample_engine = o.engine == "sample";
  opt = with_defaults(config, opt);
  if (o.strategy == "adaptive") {
    if (opt.method != DeadbandMethod::kInjected) throw InputError("--strategy adaptive: needs --method injected");
    return run_adaptive_cli(config, opt, o.common.json, o.report);
  }
  // The sweep's gyro time, as the procedure will run it: bounded here, naming the option that set it.
  const char* sweep_option = opt.method == DeadbandMethod::kInjected ? "--sweep-rate" : "--table-rate";
  const double sweep_s = opt.method == DeadbandMethod::kInjected
                             ? std::abs(opt.to_rad_per_s - opt.from_rad_per_s) / opt.sweep_rate_rad_per_s2
                             : opt.span_deg / opt.table_rate_deg_per_s;
  if (!(sweep_s <= 1e7)) {
    throw InputError(fmt::format("{}: the sweep would last {:.6g} s of gyro time; at most 1e7 s", sweep_option,
                                 sweep_s));
  }
  if (!o.block.empty()) {
    // A block holds whole output samples (at least one), and the record at least 16 blocks for the fit.
    const double period = d.output_period_s;
    if (!(opt.block_s >= period) || !(opt.block_s <= sweep_s / 16.0)) {
      throw InputError(fmt::format("--block: must lie in [{:.6g}, {:.6g}] s (one output sample to 1/16 of the "
                                   "{:.6g} s sweep)",
                                   period, sweep_s / 16.0, sweep_s));
    }
  }
  check_run_time("deadband", sweep_option, sweep_s / d.tau_s,
                 opt.sample_engine ? EngineKind::kSample : EngineKind::kPhase, config, o.allow_long, o.common.quiet);
  const std::unique_ptr<Progress> progress = make_command_progress("deadband", 0.0, "gyro s", o.common, o.report);
  if (progress) opt.progress = [&progress](double done_s, double total_s) { progress->update(done_s, total_s); };
  const DeadbandResult r = run_deadband(config, opt);
  if (progress) progress->finish();
  if (r.source != "fit") {
    // The best estimate is then only the model-free reading, which noise and the sweep's lag shift: say so.
    std::cerr << fmt::format("foglab deadband: warning: the swept-model fit failed; the band reported is the {} "
                             "reading (a slower sweep or a wider --from/--to may let the fit converge)\n",
                             r.source);
  }
  const nlohmann::ordered_json j = to_json(config, r, opt, o.points);
  write_command_report(o.report, "deadband",
                       fmt::format("foglab deadband: {}, {} method", config.name, j["method"].get<std::string>()),
                       config_to_json(config), j, sweep_charts(config, r));
  if (o.common.json) {
    print_json(j);
    return 0;
  }
  std::cout << fmt::format("foglab deadband: {} by the {} method, {:.6g} s of gyro time\n", config.name,
                           j["method"].get<std::string>(), r.gyro_time_s);
  if (r.method == DeadbandMethod::kInjected) {
    std::cout << fmt::format("  injected sweep {:.6g} -> {:.6g} deg/h at {:.4g} (deg/h)/s, true rate {:.6g} deg/h\n",
                             dph(opt.from_rad_per_s), dph(opt.to_rad_per_s), dph(opt.sweep_rate_rad_per_s2),
                             dph(opt.true_rate_rad_per_s));
  } else {
    std::cout << fmt::format("  turntable {:.4g} deg/s over {:.4g} deg through east, tilt {:.4g} deg\n",
                             opt.table_rate_deg_per_s, opt.span_deg, opt.tilt_deg);
  }
  std::cout << fmt::format("  dead band ({})           [{:+.5f}, {:+.5f}] deg/h, half width {:.5f} deg/h\n", r.source,
                           j["lower_deg_per_h"].get<double>(), j["upper_deg_per_h"].get<double>(),
                           j["half_width_deg_per_h"].get<double>());
  if (r.fit_ok) {
    std::cout << fmt::format("  fit: scale {:.5g} +- {:.2g}, bias {:+.5f} +- {:.2g} deg/h, residual {:.3g} deg/h\n",
                             r.fit.params.scale, r.fit.scale_sd, dph(r.fit.params.bias_rad_per_s),
                             dph(r.fit.bias_sd_rad_per_s), dph(r.fit.residual_rms_rad_per_s));
  }
  if (r.raw.found) {
    std::cout << fmt::format("  zero-output reading       [{:+.5f}, {:+.5f}] deg/h over {:.1f} s; plateau {:+.5f} deg/h "
                             "(k from plateau {:.4g})\n",
                             dph(r.raw.lower_rad_per_s), dph(r.raw.upper_rad_per_s), r.raw.end_s - r.raw.start_s,
                             dph(r.raw.plateau_rad_per_s), r.k_plateau);
  } else {
    std::cout << "  zero-output reading       none: the output followed the input throughout\n";
  }
  if (r.method == DeadbandMethod::kTurntable) {
    std::cout << fmt::format("  eq. 10 reading            +-{:.5f} deg/h\n", dph(r.eq10_half_width_rad_per_s));
  }
  if (r.theory_lower_rad_per_s) {
    std::cout << fmt::format("  closed form (configured)  [{:+.5f}, {:+.5f}] deg/h\n", dph(*r.theory_lower_rad_per_s),
                             dph(*r.theory_upper_rad_per_s));
  }
  std::cout << fmt::format("  k estimate {:.5g}\n", r.k_estimate);
  if (!o.out.empty()) std::cout << "  trace written to " << o.out << "\n";
  return 0;
}

}  // namespace

Command register_deadband(CLI::App& root) {
  auto o = std::make_shared<DeadbandCliOptions>();
  CLI::App* app = root.add_subcommand("deadband", "measure the dead band: simulated-rate self-test or turntable");
  add_gyro_options(*app, o->common);
  add_report_options(*app, o->report);
  app->add_option("--method", o->method, "injected | turntable")->check(CLI::IsMember({"injected", "turntable"}));
  app->add_option("--from", o->from, "injected rate at the start of the sweep (deg/h unless suffixed)");
  app->add_option("--to", o->to, "injected rate at the end of the sweep");
  app->add_option("--sweep-rate", o->sweep_rate, "sweep rate, (deg/h)/s");
  app->add_option("--true-rate", o->true_rate, "true applied rotation during the self-test (deg/h unless suffixed)");
  // A rate table turns at most ~100 deg/s while still resolving the earth rate's sine; the span is at most a turn;
  // a tilt beyond +-90 deg turns the axis over. --span 0: from the expected band (with_defaults).
  app->add_option("--table-rate", o->table_rate_deg_per_s, "turntable rate, deg/s")
      ->check(number_in({.min = 0.0, .max = 100.0, .min_open = true, .unit = "deg/s"}));
  app->add_option("--span", o->span_deg, "turntable sweep through east, deg (0: from the expected band)")
      ->check(number_in({.min = 0.0, .max = 360.0, .unit = "deg"}));
  app->add_option("--tilt", o->tilt_deg, "tilt of the input axis, deg")
      ->check(number_in({.min = -90.0, .max = 90.0, .unit = "deg"}));
  app->add_option("--block", o->block, "analysis block length (s unless suffixed)");
  app->add_option("--out", o->out, "write the output trace (.csv or .npy)")->check(trace_file_name());
  app->add_flag("!--no-points", o->points, "leave the per-block data out of the JSON");
  app->add_option("--engine", o->engine, "phase | sample")->check(CLI::IsMember({"phase", "sample"}));
  app->add_option("--strategy", o->strategy, "linear (a sweep) | adaptive (dwell levels bracketing each edge)")
      ->check(CLI::IsMember({"linear", "adaptive"}));
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_deadband_cli(*o); }};
}

}  // namespace foglab::cli
