// `suppression`: dead-band suppression methods compared on one gyro by the injected self-test
// (procedures/suppression_evaluation.hpp): residual band and its ratio to the unsuppressed one, added noise,
// scale-factor error and settling time, each measured; closed forms beside as *_theory where they exist. Every method
// runs on the same levels and seed, with "none" first as the reference every ratio needs. "periodic-dither" is
// random-dither with dither = "periodic". A method the engine does not run (loop/engine_kind.hpp) is listed with the
// reason, not measured.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/procedures/suppression_evaluation.hpp"

namespace foglab {

struct SuppressionCompareOptions {
  std::vector<std::string> methods;  // empty: every method the engine runs
  SuppressionEvalOptions eval;
};

// The comparison's options as text, as the CLI's options and the Python keywords give them ("" / empty: not given).
struct SuppressionArguments {
  std::string methods;  // comma-separated
  bool methods_given = false;
  std::string jump_interval;  // s unless suffixed
  std::optional<double> dither_amplitude_rad;
  std::optional<double> dither_frequency_hz;
  std::string engine = "phase";
  std::string settle;  // per level, s unless suffixed
  std::string dwell;
  std::string noise_duration = "100";
};

// The options, with the method parameters given overriding `base`'s [suppression]; InputError naming the option
// (--jump-interval, --dither-amplitude, ...) for a value out of its range.
SuppressionCompareOptions suppression_options_from(const SuppressionArguments& arguments, GyroConfig& base);

struct MethodComparison {
  std::string method;
  bool measured = false;
  std::string reason;  // when not measured
  SuppressionParams params;
  SuppressionCost cost;
  std::optional<double> band_ratio;  // the unsuppressed residual over this one's (none when this one is 0)
  double added_arw_rad_per_sqrt_s = 0.0;
  double scale_factor_error_max_ppm = 0.0;

  template <class V>
  void visit(V& v) const;
};

struct SuppressionComparison {
  std::string gyro;
  EngineKind engine = EngineKind::kPhase;
  SuppressionDesign design;
  std::int64_t seed = 0;
  std::vector<MethodComparison> methods;
  double gyro_time_s = 0.0;

  template <class V>
  void visit(V& v) const {
    v("gyro", gyro, {});
    v("engine", engine, {});
    v("band_centre_deg_per_h", design.centre_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("band_half_width_design_deg_per_h", design.half_width_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("time_constant_s", design.time_constant_s, {});
    v("seed", seed, {});
    v("methods", methods, {});
    v("gyro_time_s", gyro_time_s, {});
  }
};

// The methods to run: the requested names (InputError naming --methods for an unknown one), or every method the
// engine runs, with "none" first.
std::vector<std::string> suppression_methods(const SuppressionCompareOptions& options);

// The gyro time the comparison takes (for a run-time estimate before it starts).
double suppression_gyro_time_s(const GyroConfig& base, const SuppressionCompareOptions& options);

SuppressionComparison run_suppression(const GyroConfig& base, const SuppressionCompareOptions& options);

namespace suppression_detail {

// deg/h x sqrt(s) -> deg/sqrt(h): ARW = ADEV(1 s) sqrt(1 s), and sqrt(1 s) = sqrt(h) / 60.
inline constexpr double kDegPerSqrtHPerRadPerSqrtS = kDegPerHPerRadPerS / 60.0;

inline std::optional<double> finite(double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; }

struct ParamsView {
  const SuppressionParams& s;
  template <class V>
  void visit(V& v) const {
    if (s.method == SuppressionMethod::kPhaseJumps) v("jump_interval_s", s.jump_interval_s, {});
    if (s.method == SuppressionMethod::kRandomDither) {
      v("dither", s.dither, {});
      v("dither_amplitude_rad", s.dither_amplitude_rad, {});
      if (s.dither == DitherKind::kPeriodic) v("dither_frequency_hz", s.dither_frequency_hz, {});
    }
    if (s.method == SuppressionMethod::kRandomWalkModulation) v("modulation", Modulation::kRandomWalk, {});
  }
};

struct LevelView {
  LevelReading r;
  bool scale_factor;  // outside the band: the scale-factor error instead of the gain
  template <class V>
  void visit(V& v) const {
    v("fraction_of_band", r.fraction, {});
    v("input_deg_per_h", r.input_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("output_deg_per_h", r.output_rad_per_s, {.scale = kDegPerHPerRadPerS});
    if (scale_factor) v("scale_factor_error_ppm", (r.gain - 1.0) * 1e6, {});
    else v("gain", r.gain, {});
  }
};

inline std::vector<LevelView> levels(const std::vector<LevelReading>& readings, bool scale_factor) {
  std::vector<LevelView> out;
  for (const LevelReading& r : readings) out.push_back({r, scale_factor});
  return out;
}

}  // namespace suppression_detail

template <class V>
void MethodComparison::visit(V& v) const {
  namespace d = suppression_detail;
  v("method", method, {});
  v("measured", measured, {});
  if (!measured) {
    v("reason", reason, {});
    return;
  }
  const double arw = d::kDegPerSqrtHPerRadPerSqrtS;
  // The method's parameters; null for a method that has none (as the JSON has always written it).
  std::optional<d::ParamsView> parameters;
  if (params.method == SuppressionMethod::kPhaseJumps || params.method == SuppressionMethod::kRandomDither ||
      params.method == SuppressionMethod::kRandomWalkModulation) {
    parameters.emplace(d::ParamsView{params});
  }
  v("parameters", parameters, {});
  v("residual_half_width_deg_per_h", cost.residual_half_width_rad_per_s, {.scale = kDegPerHPerRadPerS});
  v("band_ratio", band_ratio, {});
  v("centre_output_deg_per_h", cost.centre_output_rad_per_s, {.scale = kDegPerHPerRadPerS});
  v("adev_1s_deg_per_h", cost.adev_1s_rad_per_s, {.scale = kDegPerHPerRadPerS});
  v("arw_deg_per_sqrt_h", cost.arw_rad_per_sqrt_s, {.scale = arw});
  v("added_arw_deg_per_sqrt_h", added_arw_rad_per_sqrt_s, {.scale = arw});
  v("arw_theory_deg_per_sqrt_h", d::finite(cost.arw_theory_rad_per_sqrt_s), {.scale = arw});
  v("scale_factor_error_max_ppm", scale_factor_error_max_ppm, {});
  v("settling_time_s", cost.settling_time_s, {});
  v("in_band_gain_theory", d::finite(cost.gain_theory), {});
  v("in_band", d::levels(cost.inner, false), {});
  v("outside_band", d::levels(cost.outer, true), {});
  v("gyro_time_s", cost.gyro_time_s, {});
}

}  // namespace foglab
