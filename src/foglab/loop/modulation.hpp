// The modulation schemes (PHYSICS.md section 7). step() gives the modulation of one transit time (slot n): the
// modulation phase phi_m of each segment as DAC codes (2^N codes = 2 pi; added to the ramp code) and the references
// the demodulator uses. With Delta_phi_m the bias the interferometer sees, phi_m(t) - phi_m(t - tau):
//   square      one segment per tau: phi_m = +pi/4 (n even), -pi/4 (n odd); Delta_phi_m = +-pi/2,
//               r_n = -sgn(sin Delta_phi_m) = -1 (n even), +1 (n odd)
//   four-state  two segments of tau/2, states j = 0..3 cycling: phi_m = pi/4, 3pi/4, -pi/4, -3pi/4, so
//               Delta_phi_m = pi/2, 3pi/2, -pi/2, -3pi/2, rate reference r = -1, +1, +1, -1 ((S2+S3)-(S1+S4) = 4 d U0),
//               gain reference g = +1, -1, +1, -1 ((S1+S3)-(S2+S4) = -4 pi eps U0): orthogonal
//   random-walk one segment per tau: phi_m,n = (phi_m,n-1 +- pi/2) mod 2 pi, the sign drawn at random each slot
//               (xoshiro stream of [noise] seed); r_n = -1 for +pi/2, +1 for -pi/2; wraps = the code's 2 pi jumps
//               (3 pi/2 -> 0: the code drops by 3/4 of 2 pi, a step of +pi/2 less 2 pi: wraps = -1)
// Initial state: n = 0, phi_m = 0 before the first slot. Needs N >= 3 ramp bits (pi/4 is 2^(N-3) codes).
#pragma once

#include <array>
#include <cstdint>

#include "foglab/core/error.hpp"
#include "foglab/core/rng.hpp"

namespace foglab {

struct ModulationSlot {
  int segments = 1;                       // 1, or 2 for four-state (tau/2 each)
  std::array<std::int64_t, 2> code{};     // phi_m per segment, DAC codes
  std::array<int, 2> rate_ref{};          // r per segment
  std::array<int, 2> state{};             // four-state: j per segment
  int wraps = 0;  // random-walk: 2 pi wraps of phi_m into [0, 2 pi) this slot (-1: the code dropped)
};

// pi/4 in DAC codes, 2^(N-3), for N >= 3 ramp bits.
inline std::int64_t eighth_of_two_pi_codes(int ramp_bits) {
  if (ramp_bits < 3) throw InputError("modulation: ramp_bits must be >= 3");
  return std::int64_t{1} << (ramp_bits - 3);
}

struct SquareModulation final {
  struct Params {
    int ramp_bits = 15;
  };
  explicit SquareModulation(Params p) : params(p), eighth(eighth_of_two_pi_codes(p.ramp_bits)) {}
  void reset() { n = 0; }
  ModulationSlot step() {
    ModulationSlot s;
    const bool even = (n++ & 1) == 0;
    s.code[0] = s.code[1] = even ? eighth : -eighth;
    s.rate_ref[0] = s.rate_ref[1] = even ? -1 : 1;
    return s;
  }

  Params params;
  std::int64_t eighth = 0;
  std::int64_t n = 0;
};

struct FourStateModulation final {
  struct Params {
    int ramp_bits = 15;
  };
  static constexpr std::array<int, 4> kLevelEighths{1, 3, -1, -3};
  static constexpr std::array<int, 4> kRateRef{-1, 1, 1, -1};
  static constexpr std::array<int, 4> kGainRef{1, -1, 1, -1};

  explicit FourStateModulation(Params p) : params(p), eighth(eighth_of_two_pi_codes(p.ramp_bits)) {}
  void reset() { n = 0; }
  ModulationSlot step() {
    ModulationSlot s;
    s.segments = 2;
    const int first = (n++ & 1) == 0 ? 0 : 2;
    for (int k = 0; k < 2; ++k) {
      const auto j = static_cast<std::size_t>(first + k);
      s.state[k] = first + k;
      s.code[k] = kLevelEighths[j] * eighth;
      s.rate_ref[k] = kRateRef[j];
    }
    return s;
  }

  Params params;
  std::int64_t eighth = 0;
  std::int64_t n = 0;
};

struct RandomWalkModulation final {
  struct Params {
    int ramp_bits = 15;
    std::uint64_t seed = 1;
  };
  static constexpr std::uint64_t kStreamId = 3;

  explicit RandomWalkModulation(Params p)
      : params(p), rng(p.seed, kStreamId), quarter(2 * eighth_of_two_pi_codes(p.ramp_bits)) {}
  void reset() {
    rng = Xoshiro256pp(params.seed, kStreamId);
    level = 0;
    bits = 0;
    left = 0;
  }
  ModulationSlot step() {
    if (left == 0) {
      bits = rng();
      left = 64;
    }
    const bool up = (bits & 1) != 0;
    bits >>= 1;
    --left;
    ModulationSlot s;
    s.wraps = (up && level == 3) ? -1 : ((!up && level == 0) ? 1 : 0);
    level = (level + (up ? 1 : 3)) & 3;
    s.code[0] = s.code[1] = level * quarter;
    s.rate_ref[0] = s.rate_ref[1] = up ? -1 : 1;
    return s;
  }

  Params params;
  Xoshiro256pp rng;
  std::int64_t quarter = 0;
  std::int64_t level = 0;  // phi_m = level pi/2
  std::uint64_t bits = 0;
  int left = 0;
};

}  // namespace foglab
