#include "foglab/procedures/suppression_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/loop/engine_kind.hpp"

namespace foglab {
namespace {

// The config of one named method; false with the reason when the engine does not run it.
bool method_config(const std::string& name, GyroConfig& c, EngineKind engine, std::string& why) {
  if (name == "periodic-dither") {
    c.suppression.method = SuppressionMethod::kRandomDither;
    c.suppression.dither = DitherKind::kPeriodic;
  } else {
    const std::optional<SuppressionMethod> method = enum_from_name<SuppressionMethod>(name);
    if (!method) {
      throw InputError("--methods: unknown method \"" + name +
                       "\" (none, random-walk-modulation, phase-jumps, zero-mean-2pi, random-dither, periodic-dither)");
    }
    c.suppression.method = *method;
    if (c.suppression.method == SuppressionMethod::kRandomDither) c.suppression.dither = DitherKind::kRandom;
  }
  if (const auto reason = suppression_unsupported(engine, c.suppression.method)) {
    why = std::string(*reason);
    return false;
  }
  return true;
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

SuppressionCompareOptions suppression_options_from(const SuppressionArguments& a, GyroConfig& base) {
  if (!a.jump_interval.empty()) {
    // The jumps fall on transit-time boundaries, round(T_j / tau) >= 2 of them apart (the engine's rule); at most
    // the config key's 1e4 s (phase jumps rarer than that suppress nothing over any run).
    const double tau = derive(base).tau_s;
    const double t = parse_duration_s(a.jump_interval, "--jump-interval");
    if (!(std::round(t / tau) >= 2.0 && t <= 1e4)) {
      throw InputError(fmt::format("--jump-interval: must lie in [{:.6g}, 1e4] s (at least two transit times)",
                                   2.0 * tau));
    }
    base.suppression.jump_interval_s = t;
  }
  if (a.dither_amplitude_rad) {
    if (!(*a.dither_amplitude_rad > 0.0 && *a.dither_amplitude_rad <= 3.0)) {
      throw InputError("--dither-amplitude: must lie in (0, 3] rad");
    }
    base.suppression.dither_amplitude_rad = *a.dither_amplitude_rad;
  }
  if (a.dither_frequency_hz) {
    if (!(*a.dither_frequency_hz > 0.0 && *a.dither_frequency_hz <= 1e7)) {
      throw InputError("--dither-frequency: must lie in (0, 1e7] Hz");
    }
    base.suppression.dither_frequency_hz = *a.dither_frequency_hz;
  }
  SuppressionCompareOptions opt;
  SuppressionEvalOptions& eval = opt.eval;
  eval.engine = parse_enum<EngineKind>(a.engine, "--engine");
  // Each level's settle and dwell, and the noise run: positive and at most 1e7 s of gyro time (as deadband's sweep).
  auto duration = [](const std::string& text, const char* name, double min_s, const char* range) {
    const double t = parse_duration_s(text, name);
    if (!(t >= min_s && t > 0.0) || !(t <= 1e7)) throw InputError(std::string(name) + ": must lie in " + range);
    return t;
  };
  if (!a.settle.empty()) eval.settle_s = duration(a.settle, "--settle", 0.0, "(0, 1e7] s");
  if (!a.dwell.empty()) eval.dwell_s = duration(a.dwell, "--dwell", 0.0, "(0, 1e7] s");
  // ADEV at 1 s needs a few seconds of noise run.
  eval.noise_duration_s = duration(a.noise_duration, "--noise-duration", 4.0, "[4, 1e7] s");
  opt.methods = split_list(a.methods);
  if (a.methods_given && (opt.methods.empty() || a.methods.front() == ',' || a.methods.back() == ',' ||
                          a.methods.find(",,") != std::string::npos)) {
    throw InputError("--methods: an empty method name in \"" + a.methods + "\"");
  }
  return opt;
}

std::vector<std::string> suppression_methods(const SuppressionCompareOptions& o) {
  std::vector<std::string> names = o.methods;
  if (names.empty()) {
    names = o.eval.engine == EngineKind::kPhase
                ? std::vector<std::string>{"none", "phase-jumps", "zero-mean-2pi", "random-dither", "periodic-dither"}
                : std::vector<std::string>{"none", "random-walk-modulation"};
  }
  if (names.front() != "none") names.insert(names.begin(), "none");
  GyroConfig probe;
  std::string why;
  for (const std::string& name : names) method_config(name, probe, o.eval.engine, why);  // unknown names first
  return names;
}

double suppression_gyro_time_s(const GyroConfig& base, const SuppressionCompareOptions& o) {
  int measured = 0;
  for (const std::string& name : suppression_methods(o)) {
    GyroConfig c = base;
    std::string why;
    measured += method_config(name, c, o.eval.engine, why);
  }
  // Per measured method: the centre and every level settle and dwell (5 T each by default), then the noise record.
  const SuppressionDesign design = suppression_design(base, o.eval.engine);
  const SuppressionEvalOptions& e = o.eval;
  const double levels = 1.0 + static_cast<double>(e.inner_fractions.size() + e.outer_fractions.size());
  const double per_level_s = (e.settle_s > 0.0 ? e.settle_s : 5.0 * design.time_constant_s) +
                             (e.dwell_s > 0.0 ? e.dwell_s : 5.0 * design.time_constant_s);
  return measured * (levels * per_level_s + e.noise_duration_s);
}

SuppressionComparison run_suppression(const GyroConfig& base, const SuppressionCompareOptions& o) {
  SuppressionComparison r;
  r.gyro = base.name;
  r.engine = o.eval.engine;
  r.design = suppression_design(base, o.eval.engine);
  r.seed = base.noise.seed;
  double reference_band = 0.0;
  double reference_adev = 0.0;
  for (const std::string& name : suppression_methods(o)) {
    MethodComparison m;
    m.method = name;
    GyroConfig c = base;
    m.measured = method_config(name, c, o.eval.engine, m.reason);
    if (m.measured) {
      m.params = c.suppression;
      m.cost = evaluate_suppression(c, o.eval);
      r.gyro_time_s += m.cost.gyro_time_s;
      if (name == "none") {
        reference_band = m.cost.residual_half_width_rad_per_s;
        reference_adev = m.cost.adev_1s_rad_per_s;
      }
      m.band_ratio = suppression_detail::finite(reference_band / m.cost.residual_half_width_rad_per_s);
      const double a = m.cost.adev_1s_rad_per_s;
      // ADEV(1 s) in rad/s equals the ARW in rad/sqrt(s): sqrt(1 s) = 1.
      m.added_arw_rad_per_sqrt_s = std::sqrt(std::max(a * a - reference_adev * reference_adev, 0.0));
      for (const LevelReading& l : m.cost.outer) {
        m.scale_factor_error_max_ppm = std::max(m.scale_factor_error_max_ppm, std::abs(l.gain - 1.0) * 1e6);
      }
    }
    r.methods.push_back(std::move(m));
  }
  return r;
}

}  // namespace foglab
