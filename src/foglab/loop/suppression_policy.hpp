// Suppression as a policy of the phase engine's step (the kernels of loop/suppression.hpp, chosen at compile time).
// Each policy places its kernel at the same points of one loop step (loop/phase_loop.hpp):
//   xt_code(c, R)   the DAC code e is evaluated at: c; zero-mean-2pi: c or c - 2^N (ZeroMean2Pi)
//   error(d)        the demodulated error the integrator takes: d; jumps: 0 in the slot after a jump (blanked);
//                   dither: d - D_{n-1} (the step it added, known to the FPGA)
//   move(n)         m_n, added to R outside s: dither D_n; 0 otherwise
//   after_step(R)   the ramp register after the step: jumps reload it every J steps (PhaseJumper); R otherwise
// and sums the phase it moves R by outside s (SuppressionState::moved_units, for the unwrapped ramp). A policy is
// a copy of the state taken at the start of a block (so the loop keeps it in registers) and stored back at its end.
#pragma once

#include <cstdint>
#include <vector>

#include "foglab/core/phase_units.hpp"
#include "foglab/loop/suppression.hpp"

namespace foglab {

// What the suppression carries from block to block; only the method's own part is used.
struct SuppressionState {
  SuppressionKind kind = SuppressionKind::kNone;
  PhaseJumper jumper;
  bool blank_next = false;
  ZeroMean2Pi zero_mean;
  DitherSource dither;
  std::int64_t dither_previous_units = 0;  // D_{n-1}
  std::vector<std::int64_t> dither_units;  // D_n over the current block
  int128 moved_units = 0;                  // the phase added to R outside s since the start
};

template <SuppressionKind K>
struct Suppression;

template <>
struct Suppression<SuppressionKind::kNone> final {
  explicit Suppression(const SuppressionState&) noexcept {}
  static std::int64_t xt_code(std::int64_t code, std::int64_t) noexcept { return code; }
  static std::int64_t error(std::int64_t d) noexcept { return d; }
  static std::int64_t move(std::int64_t) noexcept { return 0; }
  static std::int64_t after_step(std::int64_t ramp) noexcept { return ramp; }
  static void store(SuppressionState&) noexcept {}
};

template <>
struct Suppression<SuppressionKind::kJumps> final {
  explicit Suppression(const SuppressionState& s) noexcept : jumper(s.jumper), blank(s.blank_next) {}
  static std::int64_t xt_code(std::int64_t code, std::int64_t) noexcept { return code; }
  std::int64_t error(std::int64_t d) noexcept {
    const std::int64_t out = blank ? 0 : d;
    blank = false;
    return out;
  }
  static std::int64_t move(std::int64_t) noexcept { return 0; }
  std::int64_t after_step(std::int64_t ramp) noexcept {
    if (!jumper.due()) return ramp;
    const std::int64_t r0 = jumper.reload(ramp);
    moved += r0 - ramp;  // each |move| < 4 pi: a block's sum fits in 64 bits
    blank = true;
    return r0;
  }
  void store(SuppressionState& s) const noexcept {
    s.jumper = jumper;
    s.blank_next = blank;
    s.moved_units += moved;
  }

  PhaseJumper jumper;
  bool blank;
  std::int64_t moved = 0;
};

template <>
struct Suppression<SuppressionKind::kZeroMean> final {
  explicit Suppression(const SuppressionState& s) noexcept : zero_mean(s.zero_mean) {}
  std::int64_t xt_code(std::int64_t, std::int64_t ramp) noexcept { return zero_mean.code(ramp); }
  static std::int64_t error(std::int64_t d) noexcept { return d; }
  static std::int64_t move(std::int64_t) noexcept { return 0; }
  static std::int64_t after_step(std::int64_t ramp) noexcept { return ramp; }
  void store(SuppressionState& s) const noexcept { s.zero_mean = zero_mean; }

  ZeroMean2Pi zero_mean;
};

template <>
struct Suppression<SuppressionKind::kDither> final {
  explicit Suppression(const SuppressionState& s) noexcept
      : dither(s.dither_units.data()), previous(s.dither_previous_units) {}
  static std::int64_t xt_code(std::int64_t code, std::int64_t) noexcept { return code; }
  std::int64_t error(std::int64_t d) const noexcept { return d - previous; }
  std::int64_t move(std::int64_t n) noexcept {
    previous = dither[n];
    moved += previous;  // |D| < pi
    return previous;
  }
  static std::int64_t after_step(std::int64_t ramp) noexcept { return ramp; }
  void store(SuppressionState& s) const noexcept {
    s.dither_previous_units = previous;
    s.moved_units += moved;
  }

  const std::int64_t* dither;
  std::int64_t previous;
  std::int64_t moved = 0;
};

}  // namespace foglab
