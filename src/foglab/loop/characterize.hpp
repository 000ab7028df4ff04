// Open-loop characterisation of the crosstalk (SPEC.md `characterize`): the ramp frozen at P levels over the
// architecture's whole range, R_i = lo + (i + 1/2)(hi - lo) / P (quantised to the DAC code), the demodulated error
// e(R_i) at zero rate, and the dead band the lock rule (loop/lock_theory.hpp) predicts from it:
//   the loop locks iff -phi_s lies in [min e, max e]  =>  phi_s in [-max e, -min e],  Omega = phi_s / K_s.
// The phase engine evaluates its configured model per DAC code (no circuit model); the sample engine runs the chain
// open loop for `taus` slots per level after a settling time, so e(R) emerges from the board.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/loop/engine_kind.hpp"
#include "foglab/loop/lock_theory.hpp"

namespace foglab {

struct CharacterizeOptions {
  int points = 64;
  std::int64_t taus_per_point = 200;  // sample engine: averaged slots per level
};

struct Characterization {
  std::vector<double> ramp_phase_rad;
  std::vector<double> error_rad;
  std::vector<double> gain_signal_rad;  // sample engine, four-state: -pi eps per level
  PhaseInterval predicted_phase;        // [-max e, -min e], rad
  PhaseInterval predicted_rate_rad_per_s;
  // The run and the gyro, as the JSON echoes them.
  EngineKind engine = EngineKind::kPhase;
  RampReset ramp_reset = RampReset::kWrap;
  CrosstalkModel crosstalk_model = CrosstalkModel::kNone;
  CrosstalkSource crosstalk_source = CrosstalkSource::kFeedback;
  std::int64_t taus_per_point = 0;
  double earth_rate_input_rad_per_s = 0.0;

  template <class V>
  void visit(V& v) const {
    const auto rate = [](std::string_view doc) { return deg_per_h(doc, true); };
    const double lower = predicted_rate_rad_per_s.lower_rad;
    const double upper = predicted_rate_rad_per_s.upper_rad;
    v("engine", engine, {.doc = "engine", .summary = true});
    v("ramp_reset", ramp_reset, {.doc = "ramp reset", .summary = true});
    v("crosstalk_model", crosstalk_model, {});
    v("crosstalk_source", crosstalk_source, {});
    v("points", static_cast<std::int64_t>(ramp_phase_rad.size()), {.doc = "levels", .summary = true});
    if (engine == EngineKind::kSample) v("taus_per_point", taus_per_point, {});
    v("ramp_phase_rad", ramp_phase_rad, {});
    v("error_rad", error_rad, {});
    v("predicted_lower_deg_per_h", lower, rate("predicted dead band lower edge"));
    v("predicted_upper_deg_per_h", upper, rate("predicted dead band upper edge"));
    v("predicted_lower_applied_deg_per_h", lower - earth_rate_input_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("predicted_upper_applied_deg_per_h", upper - earth_rate_input_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("peak_to_peak_error_rad", predicted_phase.upper_rad - predicted_phase.lower_rad,
      {.doc = "peak-to-peak e", .unit = "rad", .summary = true});
  }
};

Characterization characterize(const GyroConfig& config, EngineKind engine, const CharacterizeOptions& options);

// The lock rule applied to a sampled e(R): [-max e, -min e].
PhaseInterval lock_interval_from_samples(const std::vector<double>& error_rad);

}  // namespace foglab
