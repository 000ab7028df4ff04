// e(R) evaluated at every DAC code of the ramp, in register units: the crosstalk is a function of the
// DAC-quantised ramp phase, so one lookup per transit time serves every phase-domain model.
//   table[code + offset] = round(e(code * LSB) * 2^48 / 2 pi)
// for code over the architecture's range ([0, 2^N), [-2^(N-1), 2^(N-1)) or [-2^N, 2^N)). With crosstalk from the
// summed drive (source = "drive") and an injector on the adder, e is a function of the sum of the two DAC codes,
// the injector's output level in [0, 2^N) (unipolar) or [-2^(N-1), 2^(N-1)) (offset-binary, [injector] dac_range):
// the table then extends over 2^N codes more, up or half down and half up (extend_for_injector).
#pragma once

#include <cstdint>
#include <vector>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

struct CrosstalkCodeTable final {
  explicit CrosstalkCodeTable(const GyroConfig& config, bool extend_for_injector = false);

  std::int64_t offset = 0;             // code + offset indexes units
  std::vector<std::int64_t> units;     // e per code, register units
  bool active = false;                 // false when e = 0 everywhere
};

}  // namespace foglab
