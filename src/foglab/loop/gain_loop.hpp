// The second (gain, 2 pi / Vpi) loop (PHYSICS.md section 7). A trim register t, relative DAC gain in units of 2^-48:
// the DAC's effective gain is (1 + dac_gain_error)(1 + t 2^-48), so a residual error eps of its 2 pi shows as
// eps 2^48 register units of phase per 2 pi wrap.
//   reset slots (square, random-walk): the DAC step of slot n holds J_n wraps of 2 pi (a ramp reset, a modulation
//     or total-code wrap), seen as 2 pi eps J_n and split by the pair demodulator over d_n and d_{n+1}; so at the end
//     of each slot with w = J_n + J_{n-1} != 0
//       t <- t - floor(K_r w d_n)                                  K_r = gain_loop_gain_per_reset
//     No signal without wraps (zero rate, inside the dead band).
//   continuous (four-state): the gain signal G = -pi eps each tau, so eps 2^48 = -2 G (register units);
//       t <- t + floor(2 K_c G),   K_c = tau / T_g                   T_g = gain_loop_time_constant_s
// Gains are held as round(K 2^32), products in 128 bits. Initial state: t = 0. trim() reflects the updates so far.
#pragma once

#include <cmath>
#include <cstdint>

#include "foglab/core/error.hpp"
#include "foglab/core/phase_units.hpp"

namespace foglab {

struct GainLoop final {
  struct Params {
    double gain_per_reset = 0.05;  // K_r
    double gain_per_tau = 1e-4;    // K_c
  };

  explicit GainLoop(Params p) : params(p) {
    if (!(p.gain_per_reset > 0.0 && p.gain_per_reset <= 1.0)) {
      throw InputError("sample.gain_loop_gain_per_reset must lie in (0, 1]");
    }
    if (!(p.gain_per_tau > 0.0 && p.gain_per_tau <= 1.0)) {
      throw InputError("sample.gain_loop_time_constant_s must be at least one transit time");
    }
    reset_q = std::llrint(p.gain_per_reset * 0x1.0p32);
    tau_q = std::llrint(p.gain_per_tau * 0x1.0p32);
  }

  void reset() { trim_units = 0; }

  // Reset-slot update at the end of slot n: its error d_n and w = J_n + J_{n-1}.
  void step_reset_slot(std::int64_t error_units, int w) {
    trim_units -= static_cast<std::int64_t>((static_cast<int128>(w * error_units) * reset_q) >> 32);
  }
  // Continuous update from the four-state gain signal G (register units).
  void step_continuous(std::int64_t gain_units) {
    trim_units += static_cast<std::int64_t>((static_cast<int128>(2 * gain_units) * tau_q) >> 32);
  }

  double trim() const { return static_cast<double>(trim_units) * 0x1.0p-48; }

  Params params;
  std::int64_t reset_q = 0;
  std::int64_t tau_q = 0;
  std::int64_t trim_units = 0;
};

}  // namespace foglab
