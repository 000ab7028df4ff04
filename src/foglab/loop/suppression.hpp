// The phase-engine kernels of dead-band suppression (PHYSICS.md section 9; [suppression] in config/gyro_config.hpp).
// Each acts on the ramp register R or on the DAC level the crosstalk sees, never on the rate register s, so the
// output (the sum of s) carries no suppression signal of its own. Random draws come from xoshiro256++ stream 4 of
// the config's seed (core/rng.hpp).
//
// Phase jumps (PhaseJumper), every J = round(T_j / tau) transit times: after the ramp step the register is
// reloaded with R0 = lo + u LSB + frac(R), u uniform on the 2^N DAC codes, frac(R) = R mod LSB the register's bits
// below the DAC, lo = 0 (wrap) or -pi (centered, bipolar). The jump R0 - R is a whole number of DAC codes, uniform
// modulo 2 pi whatever R was, so every interval starts from a uniform R0 on the window [lo, lo + 2 pi); keeping
// the fraction keeps the sub-LSB sigma-delta of the ramp running across the jump, so the sum of s and the sum of
// the DAC steps the loop sees differ by one fraction over the run, not by a random fraction per jump. The next
// slot's demodulated error is blanked (d = 0: the integrator holds), since the interferometer sees the jump as a
// DAC step. Between jumps the slow-time loop
// tau dR/dt = -(phi_s + k R) relaxes R toward R* = -phi_s / k, moving it by (R* - R0)(1 - exp(-x)), x = k J
// (J in tau), so the mean feedback step is
//   <s> = -(phi_s + e_mean) (1 - exp(-x)) / x,   e_mean = k E[R0] = the mean of e over the window,
// inside the former dead band (PHYSICS.md section 9); its per-interval spread (2 pi / sqrt 12)(1 - exp(-x)) / J
// averages as 1 / sqrt(intervals). The discrete loop departs from it by O(k / K) and O(1 / J).
//
// Zero-mean random 2 pi representation (ZeroMean2Pi): one extra DAC bit; with x = R mod 2 pi in [0, 2 pi) the DAC
// outputs x, or x - 2 pi with probability P = x / 2 pi, drawn every transit time (48-bit uniform u < x). A 2 pi
// step of the DAC is invisible to the interferometer, so only e sees it: E[e] = (1 - P) e(x) + P e(x - 2 pi), which
// is 0 for every x for the linear e = k R, so there is no lock and no scale-factor error, at the cost of a white
// error of k 2 pi sqrt(P (1 - P)) per transit time. e is evaluated over (-2 pi, 2 pi) (a bipolar code table).
//
// Dither (DitherSource): a phase D_n per transit time added to the ramp register after the step,
// R_{n+1} = reset(R_n + s_{n+1} + D_n), and D_{n-1} taken out of the next demodulated error (the FPGA knows the
// step it added; the interferometer sees it with the DAC step), so the loop sees no rate from it while R moves:
//   random    D_n uniform integer in [-A, A] (register units): R random-walks and crosses the ramp range in about
//             (2 pi)^2 / (A^2 / 3) transit times; e seen by the loop averages toward its mean over the range;
//   periodic  D_n = A sin(2 pi f n tau): R oscillates with amplitude A / (2 pi f tau); e averages only partly and
//             rates at which the ramp's mean travel locks to the dither period leave dynamic lock zones.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

#include "foglab/core/constants.hpp"
#include "foglab/core/rng.hpp"
#include "foglab/core/phase_units.hpp"

namespace foglab {

// The phase engine's kernels, one per [suppression] method it runs (random-walk modulation is the sample engine's).
enum class SuppressionKind { kNone, kJumps, kZeroMean, kDither };

inline constexpr std::uint64_t kSuppressionStreamId = 4;

struct PhaseJumper final {
  struct Params {
    std::int64_t interval_steps = 93;  // J >= 2
    std::int64_t window_lo_units = 0;  // lo, a whole number of DAC codes
    int dac_bits = 15;                 // N
    std::uint64_t seed = 1;
  };
  explicit PhaseJumper(Params p)
      : params(p), rng(p.seed, kSuppressionStreamId), countdown(p.interval_steps), shift(kPhaseBits - p.dac_bits) {}

  // Counts one transit time; true when it ends an interval (then reload() must follow).
  bool due() noexcept {
    if (--countdown != 0) return false;
    countdown = params.interval_steps;
    return true;
  }
  // The new ramp register R0 = lo + u LSB + frac(R).
  std::int64_t reload(std::int64_t ramp_units) noexcept {
    const auto u = static_cast<std::int64_t>(rng() >> (64 - params.dac_bits));
    return params.window_lo_units + (u << shift) + (ramp_units & ((std::int64_t{1} << shift) - 1));
  }

  Params params;
  Xoshiro256pp rng;
  std::int64_t countdown;
  int shift;
};

struct ZeroMean2Pi final {
  struct Params {
    int dac_bits = 15;
    std::uint64_t seed = 1;
  };
  explicit ZeroMean2Pi(Params p)
      : rng(p.seed, kSuppressionStreamId), shift(kPhaseBits - p.dac_bits), codes(std::int64_t{1} << p.dac_bits) {}

  // The DAC code of R's representation: floor(x / LSB), less 2^N with probability x / 2 pi.
  std::int64_t code(std::int64_t ramp_units) noexcept {
    const std::int64_t x = ramp_units & (kTwoPiUnits - 1);  // R mod 2 pi (two's complement)
    const auto u = static_cast<std::int64_t>(rng() >> 16);
    return (x >> shift) - (u < x ? codes : 0);
  }

  Xoshiro256pp rng;
  int shift;
  std::int64_t codes;
};

struct DitherSource final {
  struct Params {
    bool periodic = false;
    double amplitude_rad = 0.5;   // A
    double frequency_hz = 100.0;  // f (periodic)
    double tau_s = 1e-5;
    std::uint64_t seed = 1;
  };
  explicit DitherSource(Params p)
      : params(p), rng(p.seed, kSuppressionStreamId), amplitude_units(phase_to_units(p.amplitude_rad)) {}

  // D_n for n = first, first + 1, ..., in register units.
  void fill(std::int64_t first, std::span<std::int64_t> out) {
    if (params.periodic) {
      const double w = kTwoPi * params.frequency_hz * params.tau_s;
      const double a = static_cast<double>(amplitude_units);
      for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = std::llrint(a * std::sin(w * static_cast<double>(first + static_cast<std::int64_t>(i))));
      }
      return;
    }
    const auto span = static_cast<unsigned __int128>(2 * amplitude_units + 1);
    for (std::int64_t& d : out) {
      d = static_cast<std::int64_t>((span * rng()) >> 64) - amplitude_units;
    }
  }

  Params params;
  Xoshiro256pp rng;
  std::int64_t amplitude_units;
};

}  // namespace foglab
