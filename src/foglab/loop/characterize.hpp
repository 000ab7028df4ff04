// Open-loop characterisation of the crosstalk (SPEC.md `characterize`): the ramp frozen at P levels over the
// architecture's whole range, R_i = lo + (i + 1/2)(hi - lo) / P (quantised to the DAC code), the demodulated error
// e(R_i) at zero rate, and the dead band the lock rule (loop/lock_theory.hpp) predicts from it:
//   the loop locks iff -phi_s lies in [min e, max e]  =>  phi_s in [-max e, -min e],  Omega = phi_s / K_s.
// The phase engine evaluates its configured model per DAC code (no circuit model); the sample engine runs the chain
// open loop for `taus` slots per level after a settling time, so e(R) emerges from the board.
#pragma once

#include <cstdint>
#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/loop/lock_theory.hpp"

namespace foglab {

enum class EngineKind { kPhase, kSample };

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
};

Characterization characterize(const GyroConfig& config, EngineKind engine, const CharacterizeOptions& options);

// The lock rule applied to a sampled e(R): [-max e, -min e].
PhaseInterval lock_interval_from_samples(const std::vector<double>& error_rad);

}  // namespace foglab
