// The first loop's integrator, the rate register (PHYSICS.md section 3):
//   s_{n+1} = s_n - K d_n
// s and d in register units (2 pi = 2^48), K in (0, 1] held as the integer K_q = round(K 2^32), the product
// taken in 128 bits and floored: s_{n+1} = s_n - floor(d_n K_q / 2^32). Output at n + 1 reflects input at n.
// The register saturates at [-pi, pi) (one step of the ramp, as an FPGA's rate register of 2 pi full scale): the
// interferometer cannot tell a step s from s - 2 pi, so a closed loop that works keeps |s| + |phi_s| far below pi
// (the engines refuse inputs beyond that) and the bound only ever binds on a loop already out of range. It keeps
// every ramp step below 2 pi in magnitude, which is what the ramp's single reset and the DAC code tables rely on.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "foglab/core/error.hpp"
#include "foglab/core/phase_units.hpp"

namespace foglab {

struct RateIntegrator final {
  struct Params {
    double gain = 0.25;  // K
  };

  explicit RateIntegrator(Params p) : params(p) {
    if (!(p.gain > 0.0 && p.gain <= 1.0)) throw InputError("loop.gain must lie in (0, 1]");
    gain_q = std::llrint(p.gain * 0x1.0p32);
  }

  void reset() { rate = 0; }

  std::int64_t step(std::int64_t error_units) noexcept {
    // |d| < 2^60 (the engines bound their inputs), so the product's top bits and the difference fit in 64 bits.
    const std::int64_t next = rate - static_cast<std::int64_t>((static_cast<int128>(error_units) * gain_q) >> 32);
    // One unsigned compare and a branch that a working loop never takes: no data dependence on the loop's chain
    // (a select here would lengthen every step's latency).
    if (static_cast<std::uint64_t>(next + kPiUnits) >= static_cast<std::uint64_t>(kTwoPiUnits)) [[unlikely]] {
      rate = next < 0 ? -kPiUnits : kPiUnits - 1;
    } else {
      rate = next;
    }
    return rate;
  }

  Params params;
  std::int64_t gain_q = 0;
  std::int64_t rate = 0;  // s, register units per transit time
};

}  // namespace foglab
