// The injector's path into a phase-domain loop (PHYSICS.md section 8), shared by the phase and board engines (the
// sample engine takes its steps and DAC code and drives the adder in volts). Per transit time n:
//   step_n = the SigmaDeltaInjector's step (DAC LSB), its rate word W set once per block from the injected rate
//            at the block's centre, W = round(2^32 Omega_inj / Omega_LSB)
//   j_n    = (j_{n-1} + step_n) mod 2^N                            the injector DAC's code (InjectorDac)
//   v_n    = j_n - o                                               the DAC's output level: o = 0 (unipolar) or
//            2^(N-1) (offset-binary: mid-scale code = 0 V), [injector] dac_range
//   P_n    = v_n g LSB,  g = (1 + gain_error)(1 + adder_mismatch)  its phase through the adder (register units,
//            g LSB held as the integer round(g LSB))
//   e_n    = wrap_pi(P_n - P_{n-1}) + floor(P_n k_inj,q / 2^32)    what it adds to the demodulated error: the drive
//            step modulo 2 pi (the interferometer cannot see a 2 pi jump), and the injector DAC's own crosstalk
//            k_inj (k_inj,q = round(k_inj 2^32); 0 where the engine does not model it)
// Initial state: j = 0, P = -o g LSB (the DAC at code 0 before the first step), the sigma-delta accumulator at 0.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

#include "foglab/core/phase_units.hpp"
#include "foglab/stimulus/rate_source.hpp"
#include "foglab/stimulus/sigma_delta_injector.hpp"

namespace foglab {

struct InjectorPath final {
  struct Params {
    int dac_bits = 15;         // N
    double gain = 1.0;         // g
    double crosstalk_k = 0.0;  // k_inj
    bool offset_binary = false;  // o = 2^(N-1)
  };
  struct Advance {
    std::int64_t step_lsb = 0;  // step_n
    std::int64_t code = 0;      // j_n
  };
  struct Step {
    std::int64_t step_lsb = 0;     // step_n
    std::int64_t level = 0;        // v_n = j_n - o
    std::int64_t error_units = 0;  // e_n
  };

  explicit InjectorPath(Params p)
      : dac(p.dac_bits),
        lsb_units(std::llrint(p.gain * static_cast<double>(std::int64_t{1} << (kPhaseBits - p.dac_bits)))),
        crosstalk_q(std::llrint(p.crosstalk_k * 0x1.0p32)),
        code_offset(p.offset_binary ? std::int64_t{1} << (p.dac_bits - 1) : 0),
        phase_units(-code_offset * lsb_units) {}

  // Sets W from the injected rate at `centre_s` (rad/s, nominal); returns that rate.
  double set_rate(const RateSource& injected, double centre_s, double lsb_rate_rad_per_s) {
    double omega = 0.0;
    injected.sample(centre_s, 0.0, std::span<double>(&omega, 1));
    modulator.set_rate_word(injector_rate_word(omega / lsb_rate_rad_per_s));
    return omega;
  }

  // step_n and j_n only.
  Advance advance() noexcept {
    const std::int64_t st = modulator.step();
    return {st, static_cast<std::int64_t>(dac.step(st))};
  }

  Step step() noexcept {
    const Advance a = advance();
    const std::int64_t level = a.code - code_offset;
    const std::int64_t phase = level * lsb_units;
    std::int64_t e = ((phase - phase_units + kPiUnits) & (kTwoPiUnits - 1)) - kPiUnits;
    phase_units = phase;
    e += static_cast<std::int64_t>((static_cast<int128>(phase) * crosstalk_q) >> 32);
    return {a.step_lsb, level, e};
  }

  std::int64_t code() const noexcept { return static_cast<std::int64_t>(dac.code()); }
  std::int64_t level() const noexcept { return code() - code_offset; }  // v_n

  SigmaDeltaInjector modulator;
  InjectorDac dac;
  std::int64_t lsb_units;    // g LSB
  std::int64_t crosstalk_q;  // k_inj,q
  std::int64_t code_offset;  // o
  std::int64_t phase_units;  // P_{n-1}
};

}  // namespace foglab
