// The ramp accumulator: a wrapping integer register R (2 pi = 2^48 units) that adds the feedback step s each transit
// time and resets by 2 pi according to the architecture (PHYSICS.md section 3):
//   wrap      R in [0, 2 pi)                    R <- (R + s) mod 2 pi
//   centered  R in [-pi, pi)                    R <- ((R + s + pi) mod 2 pi) - pi
//   bipolar   R in (-2 pi, 2 pi)                R <- R + s, then R -= 2 pi if R >= 2 pi, R += 2 pi if R <= -2 pi
// step() returns the reset made by this step: +1 (R dropped by 2 pi), -1 (R rose by 2 pi) or 0; |s| < 2 pi.
// The DAC takes the top bits: code = floor(R / LSB) with LSB = 2 pi / 2^N, so the code spans [0, 2^N) (wrap),
// [-2^(N-1), 2^(N-1)) (centered) or [-2^N, 2^N) (bipolar, N + 1 DAC bits). code_offset() maps it to [0, code_count()).
//
// Ramp periods (period()): what the gyro's reset counter reports. On wrap and centered ramps R can chatter across
// the wrap point (the 0/1-LSB dither of a sub-LSB rate, noise, or the locked state of a negative k), each crossing a
// 2 pi jump of the register; a counter of register carries would read that chatter as thousands of resets. So a jump
// counts as a period only when the ramp has been in the half of its range away from the wrap point since the last
// counted one: a one-bit hysteresis, "armed" when R lies in [pi/2, 3 pi/2) (wrap) or [-pi/2, pi/2) (centered),
// which an FPGA gets from the top two bits of the code. Armed starts false (R = 0 is the wrap point of a wrap ramp;
// a centered ramp arms on its first step). A sweep of the range passes the far half once: one count per ramp period,
// at the wrap, with its sign, in either direction, and the first wrap after the ramp reverses (a lock entered and
// left the other way, as in a sweep through a wrap ramp's one-sided band) counts too. Net wraps with a one-wrap
// Schmitt trigger would drop that one; the hysteresis drops only returns across the wrap without a visit to the far
// half. Over a one-way sweep the signed count P is the unwrapped travel U / 2 pi to a period at each end (from the
// start: one period, centered 1.5, as it starts half a period from its wrap). Noise large enough to carry the ramp
// into the far half and back across the wrap repeatedly can gain or lose counts (a known limit: a loop's chatter is
// far below that pi/2 margin). A bipolar reset lands at 0, far from
// +-2 pi: no chatter is possible and every bipolar reset counts. The chatter is the difference between jumps and
// periods.
#pragma once

#include <cstdint>
#include <type_traits>
#include <variant>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/phase_units.hpp"

namespace foglab {

template <RampReset A>
struct RampAccumulator final {
  struct Params {
    int dac_bits = 15;  // N
  };

  explicit RampAccumulator(Params p) : params(p), shift(kPhaseBits - p.dac_bits) {
    if (p.dac_bits < 2 || p.dac_bits > 24) throw InputError("ramp_bits must lie in [2, 24]");
  }

  void reset() {
    ramp = 0;
    armed = false;
  }

  // Adds the step s (register units) and applies the architecture's reset.
  std::int64_t step(std::int64_t s) noexcept {
    std::int64_t r = ramp + s;
    std::int64_t jump = 0;
    if constexpr (A == RampReset::kWrap) {
      jump = r >> kPhaseBits;  // -1, 0 or +1 for |s| < 2 pi
      r &= kTwoPiUnits - 1;
    } else if constexpr (A == RampReset::kCentered) {
      const std::int64_t shifted = r + kPiUnits;
      jump = shifted >> kPhaseBits;
      r = (shifted & (kTwoPiUnits - 1)) - kPiUnits;
    } else {
      // r in (-2 pi, 2 pi) <=> r + 2 pi - 1 in [0, 4 pi - 2] (one unsigned compare). A branch, not a select: at the
      // small rates of a dead-band sweep a reset is rare, and the branch keeps the compare off the loop's chain.
      if (static_cast<std::uint64_t>(r + (kTwoPiUnits - 1)) > static_cast<std::uint64_t>(2 * kTwoPiUnits - 2)) [[unlikely]] {
        jump = r > 0 ? 1 : -1;
        r -= jump * kTwoPiUnits;
      }
    }
    ramp = r;
    return jump;
  }

  // The period this step completed: its jump when armed (+-1), else 0; then re-arms in the far half. Call once per
  // step with step()'s return value.
  std::int64_t period(std::int64_t jump) noexcept {
    if constexpr (A == RampReset::kBipolar) {
      return jump;
    } else {
      constexpr std::int64_t kFarStart = A == RampReset::kWrap ? kPiUnits / 2 : -kPiUnits / 2;
      const bool far = static_cast<std::uint64_t>(ramp - kFarStart) < static_cast<std::uint64_t>(kPiUnits);
      const std::int64_t counted = armed ? jump : 0;
      armed = (armed && jump == 0) || far;
      return counted;
    }
  }

  std::int64_t code() const noexcept { return ramp >> shift; }  // arithmetic shift: floor
  std::int64_t code_offset() const {
    if constexpr (A == RampReset::kWrap) return 0;
    else if constexpr (A == RampReset::kCentered) return std::int64_t{1} << (params.dac_bits - 1);
    else return std::int64_t{1} << params.dac_bits;
  }
  std::int64_t code_count() const {
    return A == RampReset::kBipolar ? (std::int64_t{2} << params.dac_bits) : (std::int64_t{1} << params.dac_bits);
  }
  double phase_rad() const { return units_to_phase(ramp); }

  Params params;
  int shift;
  std::int64_t ramp = 0;  // R, register units
  bool armed = false;     // the period counter's hysteresis (wrap and centered)
};

// A kernel T<A> for each of the three architectures, chosen once per run (make_by_architecture) and visited once
// per block: the one declaration of that variant.
template <template <RampReset> class T>
using ByArchitecture = std::variant<T<RampReset::kWrap>, T<RampReset::kCentered>, T<RampReset::kBipolar>>;

// make(std::integral_constant<RampReset, A>) -> T<A> for the architecture a.
template <template <RampReset> class T, class F>
ByArchitecture<T> make_by_architecture(RampReset a, F&& make) {
  switch (a) {
    case RampReset::kWrap: return make(std::integral_constant<RampReset, RampReset::kWrap>{});
    case RampReset::kCentered: return make(std::integral_constant<RampReset, RampReset::kCentered>{});
    case RampReset::kBipolar: break;
  }
  return make(std::integral_constant<RampReset, RampReset::kBipolar>{});
}

using AnyRampAccumulator = ByArchitecture<RampAccumulator>;

inline AnyRampAccumulator make_ramp_accumulator(RampReset a, int dac_bits) {
  return make_by_architecture<RampAccumulator>(a, [dac_bits](auto arch) { return RampAccumulator<arch()>({dac_bits}); });
}

// The lowest and highest ramp phase the architecture allows, rad.
inline double ramp_range_min_rad(RampReset a) { return a == RampReset::kWrap ? 0.0 : (a == RampReset::kCentered ? -kPi : -kTwoPi); }
inline double ramp_range_max_rad(RampReset a) { return a == RampReset::kWrap ? kTwoPi : (a == RampReset::kCentered ? kPi : kTwoPi); }
// Its width, rad: 2 pi (wrap, centered) or 4 pi (bipolar).
inline double ramp_range_rad(RampReset a) { return ramp_range_max_rad(a) - ramp_range_min_rad(a); }

}  // namespace foglab
