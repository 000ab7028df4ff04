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
#include "foglab/procedures/suppression_evaluation.hpp"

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

double dph(double rad_per_s) { return rad_per_s_to_deg_per_h(rad_per_s); }
// deg/h x sqrt(s) -> deg/sqrt(h): ARW = ADEV(1 s) sqrt(1 s), and sqrt(1 s) = sqrt(h) / 60.
double dpsh(double rad_per_sqrt_s) { return dph(rad_per_sqrt_s) / 60.0; }

nlohmann::ordered_json number_or_null(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nullptr; }

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// The config of one named method; false with a reason when the engine does not run it.
bool method_config(const std::string& name, GyroConfig& c, EngineKind engine, std::string& why) {
  if (name == "periodic-dither") {
    c.suppression.method = SuppressionMethod::kRandomDither;
    c.suppression.dither = DitherKind::kPeriodic;
  } else {
    bool found = false;
    for (const auto& [n, m] : kSuppressionMethodNames) {
      if (n == name) {
        c.suppression.method = m;
        found = true;
      }
    }
    if (!found) {
      throw InputError("--methods: unknown method \"" + name +
                       "\" (none, random-walk-modulation, phase-jumps, zero-mean-2pi, random-dither, periodic-dither)");
    }
    if (c.suppression.method == SuppressionMethod::kRandomDither) c.suppression.dither = DitherKind::kRandom;
  }
  const SuppressionMethod m = c.suppression.method;
  if (engine == EngineKind::kPhase && m == SuppressionMethod::kRandomWalkModulation) {
    why = "the sample engine's modulation: run with --engine sample";
    return false;
  }
  if (engine == EngineKind::kSample && m != SuppressionMethod::kNone && m != SuppressionMethod::kRandomWalkModulation) {
    why = "runs on the phase engine only (--engine phase)";
    return false;
  }
  return true;
}

nlohmann::ordered_json params_json(const GyroConfig& c) {
  nlohmann::ordered_json p;
  const SuppressionParams& s = c.suppression;
  if (s.method == SuppressionMethod::kPhaseJumps) p["jump_interval_s"] = s.jump_interval_s;
  if (s.method == SuppressionMethod::kRandomDither) {
    p["dither"] = std::string(enum_to_name(s.dither));
    p["dither_amplitude_rad"] = s.dither_amplitude_rad;
    if (s.dither == DitherKind::kPeriodic) p["dither_frequency_hz"] = s.dither_frequency_hz;
  }
  if (s.method == SuppressionMethod::kRandomWalkModulation) p["modulation"] = "random-walk";
  return p;
}

nlohmann::ordered_json levels_json(const std::vector<LevelReading>& levels, bool scale_factor) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const LevelReading& r : levels) {
    nlohmann::ordered_json l;
    l["fraction_of_band"] = r.fraction;
    l["input_deg_per_h"] = dph(r.input_rad_per_s);
    l["output_deg_per_h"] = dph(r.output_rad_per_s);
    if (scale_factor) l["scale_factor_error_ppm"] = (r.gain - 1.0) * 1e6;
    else l["gain"] = r.gain;
    a.push_back(l);
  }
  return a;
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
  SuppressionEvalOptions eval;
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
  std::vector<std::string> names = split(o.methods);
  if (o.methods_given && (names.empty() || o.methods.front() == ',' || o.methods.back() == ',' ||
                          o.methods.find(",,") != std::string::npos)) {
    throw InputError("--methods: an empty method name in \"" + o.methods + "\"");
  }
  if (names.empty()) {
    names = eval.engine == EngineKind::kPhase
                ? std::vector<std::string>{"none", "phase-jumps", "zero-mean-2pi", "random-dither", "periodic-dither"}
                : std::vector<std::string>{"none", "random-walk-modulation"};
  }
  if (names.front() != "none") names.insert(names.begin(), "none");  // the reference every ratio needs
  int measured = 0;
  for (const std::string& name : names) {  // every name checked before the first run
    GyroConfig c = base;
    std::string why;
    measured += method_config(name, c, eval.engine, why);
  }

  const SuppressionDesign design = suppression_design(base, eval.engine);
  // Per measured method: the centre and every level settle and dwell (5 T each by default), then the noise record.
  const double levels = 1.0 + static_cast<double>(eval.inner_fractions.size() + eval.outer_fractions.size());
  const double per_level_s = (eval.settle_s > 0.0 ? eval.settle_s : 5.0 * design.time_constant_s) +
                             (eval.dwell_s > 0.0 ? eval.dwell_s : 5.0 * design.time_constant_s);
  const double gyro_s = measured * (levels * per_level_s + eval.noise_duration_s);
  check_run_time("suppression", "--settle, --dwell, --noise-duration", gyro_s / derive(base).tau_s, eval.engine,
                 base, o.allow_long, o.common.quiet);
  nlohmann::ordered_json j;
  j["gyro"] = base.name;
  j["engine"] = o.engine;
  j["band_centre_deg_per_h"] = dph(design.centre_rad_per_s);
  j["band_half_width_design_deg_per_h"] = dph(design.half_width_rad_per_s);
  j["time_constant_s"] = design.time_constant_s;
  j["seed"] = base.noise.seed;
  nlohmann::ordered_json methods = nlohmann::ordered_json::array();
  double reference_band = 0.0;
  double reference_adev = 0.0;
  double gyro_time = 0.0;
  for (const std::string& name : names) {
    GyroConfig c = base;
    std::string why;
    nlohmann::ordered_json m;
    m["method"] = name;
    if (!method_config(name, c, eval.engine, why)) {
      m["measured"] = false;
      m["reason"] = why;
      methods.push_back(m);
      continue;
    }
    const SuppressionCost cost = evaluate_suppression(c, eval);
    gyro_time += cost.gyro_time_s;
    if (name == "none") {
      reference_band = cost.residual_half_width_rad_per_s;
      reference_adev = cost.adev_1s_rad_per_s;
    }
    m["measured"] = true;
    m["parameters"] = params_json(c);
    m["residual_half_width_deg_per_h"] = dph(cost.residual_half_width_rad_per_s);
    m["band_ratio"] = number_or_null(reference_band / cost.residual_half_width_rad_per_s);
    m["centre_output_deg_per_h"] = dph(cost.centre_output_rad_per_s);
    m["adev_1s_deg_per_h"] = dph(cost.adev_1s_rad_per_s);
    m["arw_deg_per_sqrt_h"] = dpsh(cost.arw_rad_per_sqrt_s);
    const double added = cost.adev_1s_rad_per_s * cost.adev_1s_rad_per_s - reference_adev * reference_adev;
    m["added_arw_deg_per_sqrt_h"] = dpsh(std::sqrt(std::max(added, 0.0)));
    m["arw_theory_deg_per_sqrt_h"] = number_or_null(dpsh(cost.arw_theory_rad_per_sqrt_s));
    double worst_ppm = 0.0;
    for (const LevelReading& r : cost.outer) worst_ppm = std::max(worst_ppm, std::abs(r.gain - 1.0) * 1e6);
    m["scale_factor_error_max_ppm"] = worst_ppm;
    m["settling_time_s"] = cost.settling_time_s;
    m["in_band_gain_theory"] = number_or_null(cost.gain_theory);
    m["in_band"] = levels_json(cost.inner, false);
    m["outside_band"] = levels_json(cost.outer, true);
    m["gyro_time_s"] = cost.gyro_time_s;
    methods.push_back(m);
  }
  j["methods"] = methods;
  j["gyro_time_s"] = gyro_time;
  if (o.common.json) {
    print_json(j);
    return 0;
  }
  std::cout << fmt::format(
      "foglab suppression: {} ({} engine), former band centre {:+.5f} deg/h, half width {:.5f} deg/h, tau/k {:.4g} s\n",
      base.name, o.engine, dph(design.centre_rad_per_s), dph(design.half_width_rad_per_s), design.time_constant_s);
  std::cout << fmt::format("  {:<22} {:>14} {:>8} {:>12} {:>12} {:>12} {:>11}\n", "method", "residual deg/h",
                           "ratio", "ARW dg/rt-h", "SF max ppm", "settle s", "gyro s");
  for (const auto& m : methods) {
    if (!m["measured"].get<bool>()) {
      std::cout << fmt::format("  {:<22} not measured: {}\n", m["method"].get<std::string>(),
                               m["reason"].get<std::string>());
      continue;
    }
    const auto& ratio = m["band_ratio"];
    std::cout << fmt::format("  {:<22} {:>14.6f} {:>8} {:>12.3g} {:>12.4g} {:>12.4g} {:>11.5g}\n",
                             m["method"].get<std::string>(), m["residual_half_width_deg_per_h"].get<double>(),
                             ratio.is_null() ? std::string("inf") : fmt::format("{:.3g}", ratio.get<double>()),
                             m["arw_deg_per_sqrt_h"].get<double>(), m["scale_factor_error_max_ppm"].get<double>(),
                             m["settling_time_s"].get<double>(), m["gyro_time_s"].get<double>());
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
