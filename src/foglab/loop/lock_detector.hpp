// Lock detection from the ramp (PHYSICS.md section 5: locked, the ramp sits at R* = -phi_s / k; unlocked, it sweeps
// its reset span and resets). Over a window the loop counts as locked when the ramp made no 2 pi reset and its
// unwrapped travel stayed below a quarter of the reset span (pi / 2). The quarter span separates a converged ramp
// (which moves by the DAC dither, a few LSB) from a loop outside lock whose ramp crosses the span once per
// reset period T; a window shorter than about T / 4 cannot tell them apart, so callers use the last half of a run.
#pragma once

#include <cmath>
#include <cstdint>

#include "foglab/core/constants.hpp"

namespace foglab {

struct LockDetector final {
  static constexpr double kTravelLimitRad = kPi / 2.0;

  void start(double unwrapped_ramp_rad, std::int64_t total_resets) {
    start_ramp_rad = unwrapped_ramp_rad;
    start_resets = total_resets;
  }
  bool locked(double unwrapped_ramp_rad, std::int64_t total_resets) const {
    return total_resets == start_resets && std::abs(unwrapped_ramp_rad - start_ramp_rad) < kTravelLimitRad;
  }

  double start_ramp_rad = 0.0;
  std::int64_t start_resets = 0;
};

}  // namespace foglab
