// The adaptive edge search of the self-test (`foglab deadband --method injected --strategy adaptive`): instead of a
// slow sweep, the injector holds a sequence of constant levels (dwells), each sized from the loop's time constant
// T = tau / k, and each edge is bracketed to +-2 % of the half width.
//
// The physics it uses (linear model, PHYSICS.md section 5): locked at a level `in`, the ramp sits at R*(in). Stepped
// to a level m past the edge, it runs from there to the reset boundary R*(edge) in
//   t_r = T ln((m - in) / (m - edge)),   so   edge = m - (m - in) exp(-t_r / T)
// (input rates, measured from the band's centre outwards). A dwell at m that shows no reset within D = 2.5 T leaves
// m inside, up to (m - in) e^-2.5; one that resets gives an estimate of the edge, and the next level is placed 2 %
// beyond it or 2 % inside it until the bracket is 4 % of the half width wide. After a reset the level goes back to
// `in` for 2.5 T so the ramp is locked again before the next dwell. T itself is measured first: a step from the
// centre to a level inside makes the output jump and decay as exp(-t / T).
// The search sees only what the gyro's firmware sees: the output rate and the reset count of each output sample.
// For the report (not in the JSON): the output trace over gyro time, decimated as it runs (min/max envelopes in at
// most kAdaptiveTracePoints buckets, analysis/envelope_decimator.hpp growing: memory bounded whatever the search's length),
// and each edge's bracket after every probe.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "foglab/analysis/envelope_decimator.hpp"
#include "foglab/core/result_field.hpp"

#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace foglab {

struct Dwell {
  double input_rad_per_s = 0.0;  // the level (true + injected)
  double start_s = 0.0;          // gyro time at its start (not in the JSON: the report's staircase)
  double duration_s = 0.0;
  bool reset = false;
  double reset_after_s = 0.0;
  const char* purpose = "";

  template <class V>
  void visit(V& v) const {
    v("input_deg_per_h", input_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("duration_s", duration_s, {});
    v("reset", reset, {});
    v("reset_after_s", reset_after_s, {});
    v("purpose", purpose, {});
  }
};

// One edge's bracket after a probe: the level known inside the band and the one known outside (input rates).
struct EdgeBracket {
  double time_s = 0.0;  // gyro time when the probe (and its read after a reset) ended
  int edge = 1;         // +1 the upper edge, -1 the lower
  double inside_rad_per_s = 0.0;
  double outside_rad_per_s = 0.0;
};

// Buckets of the search's output trace at most.
inline constexpr std::size_t kAdaptiveTracePoints = 4000;

struct AdaptiveSearchResult {
  double lower_rad_per_s = 0.0;
  double upper_rad_per_s = 0.0;
  std::array<double, 2> lower_bracket_rad_per_s{0.0, 0.0};
  std::array<double, 2> upper_bracket_rad_per_s{0.0, 0.0};
  // Each edge lies in its bracket [inner, outer] (a level that held, a level that reset), widened inwards by the
  // probe's resolution (a level 1 % past the edge may hold its dwell) and, under noise, outwards by two edge
  // scatters N / sqrt(2 T) (a level inside may reset early), read at the middle: the sd of a value uniform over it,
  // width / sqrt 12, with the scatter added; half width and centre hypot(lower, upper) / 2. The band is resolved
  // when the half width's sd is at most a third of it, as for the sweep.
  double lower_sd_rad_per_s = 0.0;
  double upper_sd_rad_per_s = 0.0;
  double half_width_sd_rad_per_s = 0.0;
  double center_sd_rad_per_s = 0.0;
  bool resolved = false;
  double time_constant_s = 0.0;  // T = tau / k, measured
  double k_estimate = 0.0;       // tau / T
  double gyro_time_s = 0.0;
  // The gyro time a linear sweep over the same span needs for the same +-2 % with the model-free reading: its exit
  // lags the edge by the plateau (tau/k) S, so S <= 2 % h k / tau.
  double linear_sweep_gyro_time_s = 0.0;
  EngineKind engine = EngineKind::kPhase;
  std::vector<Dwell> dwells;
  // Not in the JSON: what the report draws.
  DecimatedSeries output_trace;       // x: gyro time (s), y: output rate (rad/s)
  std::vector<EdgeBracket> brackets;  // in the order of the probes

  template <class V>
  void visit(V& v) const {
    using deadband_result_detail::rate;
    using deadband_result_detail::with_sd;
    const std::string_view method = "injected";
    const std::string_view strategy = "adaptive";
    v("method", method, {.doc = "method", .summary = true});
    v("strategy", strategy, {.doc = "strategy", .summary = true});
    v("resolved", resolved, {.doc = "band resolved", .summary = true});
    v("lower_deg_per_h", lower_rad_per_s, with_sd(rate("dead band lower edge", true), lower_sd_rad_per_s));
    v("upper_deg_per_h", upper_rad_per_s, with_sd(rate("dead band upper edge", true), upper_sd_rad_per_s));
    v("half_width_deg_per_h", 0.5 * (upper_rad_per_s - lower_rad_per_s),
      with_sd(rate("half width (brackets +-2 %)", true), half_width_sd_rad_per_s));
    v("center_deg_per_h", 0.5 * (upper_rad_per_s + lower_rad_per_s), with_sd(rate("center", true), center_sd_rad_per_s));
    v("lower_sd_deg_per_h", lower_sd_rad_per_s, rate("sd of the lower edge"));
    v("upper_sd_deg_per_h", upper_sd_rad_per_s, rate("sd of the upper edge"));
    v("half_width_sd_deg_per_h", half_width_sd_rad_per_s, rate("sd of the half width"));
    v("center_sd_deg_per_h", center_sd_rad_per_s, rate("sd of the center"));
    v("half_width_source", strategy, {});
    v("engine", engine, {.doc = "engine", .summary = true});
    v("k_estimate", k_estimate, {.doc = "k estimate", .summary = true, .digits = 5});
    v("gyro_time_s", gyro_time_s, {.doc = "gyro time", .unit = "s", .summary = true});
    v("linear_sweep_gyro_time_s", linear_sweep_gyro_time_s,
      {.doc = "a linear sweep's gyro time", .unit = "s", .summary = true});
    v("time_constant_s", time_constant_s, {.doc = "time constant tau/k", .unit = "s", .summary = true, .digits = 4});
    v("lower_bracket_deg_per_h", lower_bracket_rad_per_s, rate("lower edge bracket", false));
    v("upper_bracket_deg_per_h", upper_bracket_rad_per_s, rate("upper edge bracket", false));
    v("dwells", dwells, {});
  }
};

AdaptiveSearchResult run_adaptive_search(const GyroConfig& config, const DeadbandOptions& options);

}  // namespace foglab
