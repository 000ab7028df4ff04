// The phase step the interferometer sees from an ideal N-bit DAC between two transit times:
//   Delta_n = LSB * wrap(code_n - code_{n-1}),  wrap into [-2^(N-1), 2^(N-1)) codes,
// since a 2 pi reset of an ideal DAC is invisible to the interferometer (the sample engine models the non-ideal one).
// Returned in register units (2 pi = 2^48).
#pragma once

#include <cstdint>

#include "foglab/core/phase_units.hpp"

namespace foglab {

struct DacStep final {
  struct Params {
    int dac_bits = 15;
  };
  explicit DacStep(Params p)
      : params(p), half(std::int64_t{1} << (p.dac_bits - 1)), mask((std::int64_t{1} << p.dac_bits) - 1),
        lsb_units(std::int64_t{1} << (kPhaseBits - p.dac_bits)) {}

  void reset(std::int64_t code) noexcept { previous_code = code; }

  std::int64_t step(std::int64_t code) noexcept {
    const std::int64_t delta = ((code - previous_code + half) & mask) - half;
    previous_code = code;
    return delta * lsb_units;
  }

  Params params;
  std::int64_t half;
  std::int64_t mask;
  std::int64_t lsb_units;
  std::int64_t previous_code = 0;
};

}  // namespace foglab
