// The first (rate) loop's controller: the existing RateIntegrator (s_{n+1} = s_n - K d_n) plus an optional
// proportional path, the PI form
//   step_{n+1} = s_{n+1} - floor(d_n Kp_q / 2^32),   Kp_q = round(Kp 2^32)
// step is what the ramp adds (register units); Kp = 0 gives the pure integrator of the phase engine. Output at n + 1
// reflects input at n.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "foglab/core/error.hpp"
#include "foglab/core/phase_units.hpp"
#include "foglab/loop/rate_integrator.hpp"

namespace foglab {

struct FirstLoop final {
  struct Params {
    double gain = 0.25;               // K
    double proportional_gain = 0.0;   // Kp
  };

  explicit FirstLoop(Params p) : params(p), integrator({p.gain}) {
    if (!(p.proportional_gain >= 0.0 && p.proportional_gain <= 1.0)) {
      throw InputError("sample.proportional_gain must lie in [0, 1]");
    }
    proportional_q = std::llrint(p.proportional_gain * 0x1.0p32);
  }

  void reset() { integrator.reset(); }

  std::int64_t step(std::int64_t error_units) {
    const std::int64_t s = integrator.step(error_units);
    if (proportional_q == 0) return s;
    // Saturated like the integrator's register: a ramp step stays in [-pi, pi).
    const std::int64_t step = s - static_cast<std::int64_t>((static_cast<int128>(error_units) * proportional_q) >> 32);
    if (static_cast<std::uint64_t>(step + kPiUnits) >= static_cast<std::uint64_t>(kTwoPiUnits)) [[unlikely]] {
      return step < 0 ? -kPiUnits : kPiUnits - 1;
    }
    return step;
  }

  Params params;
  RateIntegrator integrator;
  std::int64_t proportional_q = 0;
};

}  // namespace foglab
