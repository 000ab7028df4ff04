// The ADC: a unipolar mid-tread quantiser over [0, FS) (PHYSICS.md section 7):
//   code_i = clamp(floor(u_i / LSB + 1/2), 0, 2^b - 1),   LSB = FS / 2^b
// so code c holds u in [(c - 1/2) LSB, (c + 1/2) LSB); samples outside are clipped and counted. With U0 = FS / 2 the
// bias level sits on a code centre and the interferogram 0..2 U0 fills the range. Output at i reflects input at i.
#pragma once

#include <cstdint>

#include "foglab/core/error.hpp"

namespace foglab {

struct Adc final {
  struct Params {
    int bits = 14;
    double full_scale_v = 2.0;
  };

  explicit Adc(Params p) : params(p) {
    if (p.bits < 2 || p.bits > 30) throw InputError("sample.adc_bits must lie in [2, 30]");
    if (!(p.full_scale_v > 0.0)) throw InputError("sample.adc_full_scale_v must be positive");
    max_code = (std::int32_t{1} << p.bits) - 1;
    lsb_v = p.full_scale_v / static_cast<double>(std::int64_t{1} << p.bits);
    per_lsb = 1.0 / lsb_v;
  }

  void reset() { clipped = 0; }

  std::int32_t step(double u_v) {
    const double x = u_v * per_lsb + 0.5;
    if (x < 0.0) {
      ++clipped;
      return 0;
    }
    if (x >= static_cast<double>(max_code) + 1.0) {
      ++clipped;
      return max_code;
    }
    return static_cast<std::int32_t>(x);  // truncation = floor for x >= 0
  }

  Params params;
  std::int32_t max_code = 0;
  double lsb_v = 0.0;
  double per_lsb = 0.0;
  std::int64_t clipped = 0;
};

}  // namespace foglab
