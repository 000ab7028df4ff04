// One phase-domain loop's registers and its step (PHYSICS.md section 3), shared by the phase and board engines.
// The registers: the ramp register R (RampAccumulator, architecture A), the DAC code register c_{n-1} the
// interferometer's step is taken against (DacStep) and the rate register s (RateIntegrator). One step at n:
//   code()                c_n = floor(R_n / LSB)
//   dac_step(c)           Delta_n = LSB wrap(c - c_{n-1}): the DAC step the interferometer sees; c becomes c_{n-1}
//                         (the engine adds the input and the crosstalk to it: d_n = Delta_n + phi_s + e + ...)
//   update(d_n, m_n)      s_{n+1} = s_n - K d_n;  R_{n+1} = reset(R_n + s_{n+1} + m_n)
// m_n is a move of R outside s (the suppression's dither, 0 otherwise). The two halves are separate because the
// board engine demodulates every axis due at an instant before it updates any of them. Initial state: R = s = 0,
// c_{-1} = 0. Every step is integer arithmetic, noexcept and allocation-free.
#pragma once

#include <cstdint>

#include "foglab/config/gyro_config.hpp"
#include "foglab/loop/dac_step.hpp"
#include "foglab/loop/output_period.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/loop/rate_integrator.hpp"

namespace foglab {

template <RampReset A>
struct PhaseLoop final {
  PhaseLoop(int dac_bits, double gain) : ramp({dac_bits}), dac({dac_bits}), integrator({gain}) {
    dac.reset(ramp.code());
  }

  std::int64_t code() const noexcept { return ramp.code(); }
  std::int64_t dac_step(std::int64_t code) noexcept { return dac.step(code); }
  LoopUpdate update(std::int64_t error_units, std::int64_t move_units = 0) noexcept {
    const std::int64_t s = integrator.step(error_units);
    const std::int64_t jump = ramp.step(s + move_units);
    return {s, jump, ramp.period(jump)};
  }

  RampAccumulator<A> ramp;
  DacStep dac;
  RateIntegrator integrator;
};

using AnyPhaseLoop = ByArchitecture<PhaseLoop>;

inline AnyPhaseLoop make_phase_loop(const GyroConfig& c) {
  return make_by_architecture<PhaseLoop>(
      c.loop.ramp_reset, [&c](auto arch) { return PhaseLoop<arch()>(c.loop.ramp_bits, c.loop.gain); });
}

}  // namespace foglab
