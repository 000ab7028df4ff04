// `foglab suppression GYRO.toml [--methods none,phase-jumps,...] [--jump-interval T] [--dither-amplitude A]
//                                [--dither-frequency F] [--engine phase|sample] [--settle T --dwell T]`
// Compares dead-band suppression methods on one gyro with the injected self-test (procedures/
// suppression_evaluation.hpp): residual band and its ratio to the unsuppressed one, added noise, scale-factor error
// and settling time, each measured; closed forms beside as *_theory where they exist. A command of its own rather
// than a field of `deadband`: the comparison needs the unsuppressed run as its reference and runs every method on
// the same levels and seed, which one `deadband` call (one configuration, one sweep) cannot.
// The method parameters come from [suppression] unless overridden here; "periodic-dither" is random-dither with
// dither = "periodic". A method the chosen engine does not run is listed with the reason, not measured.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/run_time_estimate.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/suppression_comparison.hpp"

namespace foglab::cli {
namespace {

struct SuppressionCliOptions {
  CommonOptions common;
  std::string methods;
  std::string jump_interval;
  double dither_amplitude_rad = 0.0;
  double dither_frequency_hz = 0.0;
  bool dither_amplitude_given = false;
  bool dither_frequency_given = false;
  bool methods_given = false;
  std::string engine = "phase";
  std::string settle;
  std::string dwell;
  std::string noise_duration = "100";
  bool allow_long = false;
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// The comparison as a table: one row per method.
std::string comparison_text(const SuppressionComparison& r) {
  const double dph = kDegPerHPerRadPerS;
  std::string out = fmt::format(
      "foglab suppression: {} ({} engine), former band centre {:+.5f} deg/h, half width {:.5f} deg/h, tau/k {:.4g} s\n",
      r.gyro, enum_to_name(r.engine), dph * r.design.centre_rad_per_s, dph * r.design.half_width_rad_per_s,
      r.design.time_constant_s);
  out += fmt::format("  {:<22} {:>14} {:>8} {:>12} {:>12} {:>12} {:>11}\n", "method", "residual deg/h", "ratio",
                     "ARW dg/rt-h", "SF max ppm", "settle s", "gyro s");
  for (const MethodComparison& m : r.methods) {
    if (!m.measured) {
      out += fmt::format("  {:<22} not measured: {}\n", m.method, m.reason);
      continue;
    }
    out += fmt::format("  {:<22} {:>14.6f} {:>8} {:>12.3g} {:>12.4g} {:>12.4g} {:>11.5g}\n", m.method,
                       dph * m.cost.residual_half_width_rad_per_s,
                       m.band_ratio ? fmt::format("{:.3g}", *m.band_ratio) : std::string("inf"),
                       m.cost.arw_rad_per_sqrt_s * suppression_detail::kDegPerSqrtHPerRadPerSqrtS,
                       m.scale_factor_error_max_ppm, m.cost.settling_time_s, m.cost.gyro_time_s);
  }
  return out;
}

int run_suppression_cli(const SuppressionCliOptions& o) {
  GyroConfig base = load_gyro(o.common);
  if (!o.jump_interval.empty()) {
    // The jumps fall on transit-time boundaries, round(T_j / tau) >= 2 of them apart (the engine's rule); at most
    // the config key's 1e4 s (phase jumps rarer than that suppress nothing over any run).
    const double tau = derive(base).tau_s;
    const double t = parse_duration_s(o.jump_interval, "--jump-interval");
    if (!(std::round(t / tau) >= 2.0 && t <= 1e4)) {
      throw InputError(fmt::format("--jump-interval: must lie in [{:.6g}, 1e4] s (at least two transit times)",
                                   2.0 * tau));
    }
    base.suppression.jump_interval_s = t;
  }
  if (o.dither_amplitude_given) {
    if (!(o.dither_amplitude_rad > 0.0 && o.dither_amplitude_rad <= 3.0)) {
      throw InputError("--dither-amplitude: must lie in (0, 3] rad");
    }
    base.suppression.dither_amplitude_rad = o.dither_amplitude_rad;
  }
  if (o.dither_frequency_given) {
    if (!(o.dither_frequency_hz > 0.0 && o.dither_frequency_hz <= 1e7)) {
      throw InputError("--dither-frequency: must lie in (0, 1e7] Hz");
    }
    base.suppression.dither_frequency_hz = o.dither_frequency_hz;
  }
  SuppressionCompareOptions opt;
  SuppressionEvalOptions& eval = opt.eval;
  eval.engine = o.engine == "sample" ? EngineKind::kSample : EngineKind::kPhase;
  // Each level's settle and dwell, and the noise run: positive and at most 1e7 s of gyro time (as deadband's sweep).
  auto duration = [](const std::string& text, const char* name, double min_s, const char* range) {
    const double t = parse_duration_s(text, name);
    if (!(t >= min_s && t > 0.0) || !(t <= 1e7)) throw InputError(std::string(name) + ": must lie in " + range);
    return t;
  };
  if (!o.settle.empty()) eval.settle_s = duration(o.settle, "--settle", 0.0, "(0, 1e7] s");
  if (!o.dwell.empty()) eval.dwell_s = duration(o.dwell, "--dwell", 0.0, "(0, 1e7] s");
  // ADEV at 1 s needs a few seconds of noise run.
  eval.noise_duration_s = duration(o.noise_duration, "--noise-duration", 4.0, "[4, 1e7] s");
  opt.methods = split(o.methods);
  if (o.methods_given && (opt.methods.empty() || o.methods.front() == ',' || o.methods.back() == ',' ||
                          o.methods.find(",,") != std::string::npos)) {
    throw InputError("--methods: an empty method name in \"" + o.methods + "\"");
  }
  check_run_time("suppression", "--settle, --dwell, --noise-duration",
                 suppression_gyro_time_s(base, opt) / derive(base).tau_s, eval.engine, base, o.allow_long,
                 o.common.quiet);
  const SuppressionComparison r = run_suppression(base, opt);
  if (o.common.json) {
    print_json(to_json(r));
  } else {
    std::cout << comparison_text(r);
  }
  return 0;
}

}  // namespace

Command register_suppression(CLI::App& root) {
  auto o = std::make_shared<SuppressionCliOptions>();
  CLI::App* app = root.add_subcommand("suppression", "compare dead-band suppression methods by the injected self-test");
  add_gyro_options(*app, o->common);
  app->add_option("--methods", o->methods,
                  "comma-separated: none, random-walk-modulation, phase-jumps, zero-mean-2pi, random-dither, "
                  "periodic-dither (default: all the engine runs)")
      ->each([o](const std::string&) { o->methods_given = true; });
  app->add_option("--jump-interval", o->jump_interval, "phase jumps: T_j (s unless suffixed; default [suppression])");
  app->add_option("--dither-amplitude", o->dither_amplitude_rad, "dither: A, rad per transit time")
      ->each([o](const std::string&) { o->dither_amplitude_given = true; });
  app->add_option("--dither-frequency", o->dither_frequency_hz, "periodic dither: f, Hz")
      ->each([o](const std::string&) { o->dither_frequency_given = true; });
  app->add_option("--engine", o->engine, "phase | sample")->check(CLI::IsMember({"phase", "sample"}));
  app->add_option("--settle", o->settle, "settling time per level (default 5 tau/k)");
  app->add_option("--dwell", o->dwell, "averaging time per level (default 5 tau/k)");
  app->add_option("--noise-duration", o->noise_duration,
                  "output record at the largest in-band level for ADEV(1 s) (default 100 s)");
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_suppression_cli(*o); }};
}

}  // namespace foglab::cli
