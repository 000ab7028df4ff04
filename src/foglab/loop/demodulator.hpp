// The FPGA demodulators (PHYSICS.md section 7). The engine sums the ADC codes of each segment after dropping the
// first N_skip samples behind its edge: S = sum of n_avg codes, X = S / n_avg. Errors come out in register units
// (2 pi = 2^48), through a fixed-point scale q = round(LSB_ADC / (c U0 n_avg) 2^48 / (2 pi) 2^16), product in 128 bits.
//
// PairDemodulator (square, random-walk), at the end of slot n with reference r_n:
//   d_n = r_n (X_n - X_o) / (2 U0),   X_o = the latest slot with reference -r_n (for square modulation X_{n-1})
// the DC-free difference: U0 and every level common to both slots cancel; 0 until a slot of each sign was seen.
// For square modulation d_n = (sin phi_n + sin phi_{n-1}) / 2: it reflects slots n and n-1.
//
// FourStateDemodulator, at the end of each tau, over the last four half-slots S_j (one of each state j):
//   rate d = ((S2 + S3) - (S1 + S4)) / (4 U0) = sin d,   gain G = ((S1 + S3) - (S2 + S4)) / (4 U0) = -pi eps
// orthogonal (the rate signal is even in eps, the gain signal even in d); 0 until all four states were seen.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "foglab/core/error.hpp"
#include "foglab/core/phase_units.hpp"

namespace foglab {

struct DemodulatorParams {
  double adc_lsb_v = 1.0;
  double bias_level_v = 1.0;  // U0
  int averaged_samples = 1;   // n_avg per segment
};

// q for an error of (sum difference) LSB_ADC / (divisor U0 n_avg), register units with 16 fractional bits.
inline std::int64_t demodulator_scale_q16(const DemodulatorParams& p, double divisor) {
  if (!(p.adc_lsb_v > 0.0) || !(p.bias_level_v > 0.0) || p.averaged_samples < 1) {
    throw InputError("demodulator: LSB, U0 and averaged samples must be positive");
  }
  return std::llrint(p.adc_lsb_v / (divisor * p.bias_level_v * p.averaged_samples) * kUnitsPerRad * 0x1.0p16);
}

struct PairDemodulator final {
  using Params = DemodulatorParams;

  explicit PairDemodulator(Params p) : params(p), scale_q16(demodulator_scale_q16(p, 2.0)) {}

  void reset() { seen = {false, false}; }

  // The error of the slot whose code sum is `sum` and reference is `r` (+-1).
  std::int64_t step(std::int64_t sum, int r) {
    const std::size_t self = r > 0 ? 1 : 0;
    const std::size_t other = 1 - self;
    std::int64_t d = 0;
    if (seen[other]) {
      d = static_cast<std::int64_t>((static_cast<int128>(r * (sum - last[other])) * scale_q16) >> 16);
    }
    last[self] = sum;
    seen[self] = true;
    return d;
  }

  Params params;
  std::int64_t scale_q16;
  std::array<std::int64_t, 2> last{};  // latest S with r = -1, +1
  std::array<bool, 2> seen{};
};

struct FourStateDemodulator final {
  using Params = DemodulatorParams;
  static constexpr std::array<int, 4> kRateRef{-1, 1, 1, -1};
  static constexpr std::array<int, 4> kGainRef{1, -1, 1, -1};

  struct Output {
    std::int64_t rate_units = 0;  // d
    std::int64_t gain_units = 0;  // G
  };

  explicit FourStateDemodulator(Params p) : params(p), scale_q16(demodulator_scale_q16(p, 4.0)) {}

  void reset() { seen_mask = 0; }

  // Takes the two half-slot sums of one tau (states j0 and j0 + 1) and returns the signals over the last four.
  Output step(std::int64_t sum0, std::int64_t sum1, int j0) {
    last[static_cast<std::size_t>(j0)] = sum0;
    last[static_cast<std::size_t>(j0 + 1)] = sum1;
    seen_mask |= 3u << j0;
    Output out;
    if (seen_mask != 15u) return out;
    std::int64_t rate = 0;
    std::int64_t gain = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      rate += kRateRef[j] * last[j];
      gain += kGainRef[j] * last[j];
    }
    out.rate_units = static_cast<std::int64_t>((static_cast<int128>(rate) * scale_q16) >> 16);
    out.gain_units = static_cast<std::int64_t>((static_cast<int128>(gain) * scale_q16) >> 16);
    return out;
  }

  Params params;
  std::int64_t scale_q16;
  std::array<std::int64_t, 4> last{};
  unsigned seen_mask = 0;
};

}  // namespace foglab
