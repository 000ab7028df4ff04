// The analog front end between detector and ADC (PHYSICS.md section 7), one sample per step():
//   anti-alias low-pass (first order):  l_i = l_{i-1} + a (x_i - l_{i-1}),  a = 1 - exp(-2 pi f_lp dt)  (a = 1: none)
//   AC coupling (first-order high-pass): h_i = b (h_{i-1} + l_i - l_{i-1}), b = exp(-2 pi f_hp dt)
//   output y_i = V_mid + h_i (AC coupled: the ADC driver biases the input at mid-scale V_mid)  or  y_i = l_i (DC)
// Initial state: the quiescent bias point, l = U0, h = 0. Output at i reflects input at i (no delay without filters).
#pragma once

#include <cmath>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {

struct FrontEnd final {
  struct Params {
    double sample_rate_hz = 1.0;
    double lowpass_hz = 0.0;    // 0: none
    double highpass_hz = 0.0;   // 0: DC coupled
    double mid_scale_v = 1.0;   // V_mid, the AC-coupled output's level
    double bias_level_v = 1.0;  // U0, the quiescent input
  };

  explicit FrontEnd(Params p) : params(p) {
    if (!(p.sample_rate_hz > 0.0)) throw InputError("front end: sample rate must be positive");
    if (!(p.lowpass_hz >= 0.0) || !(p.highpass_hz >= 0.0)) throw InputError("front end: corners must be >= 0");
    if (p.highpass_hz >= 0.5 * p.sample_rate_hz) {
      throw InputError("sample.front_end_highpass_hz must lie below the Nyquist frequency");
    }
    const double dt = 1.0 / p.sample_rate_hz;
    a = p.lowpass_hz > 0.0 ? 1.0 - std::exp(-kTwoPi * p.lowpass_hz * dt) : 1.0;
    b = std::exp(-kTwoPi * p.highpass_hz * dt);
    ac = p.highpass_hz > 0.0;
    reset();
  }

  void reset() {
    low = params.bias_level_v;
    high = 0.0;
  }
  bool active() const { return ac || a != 1.0; }

  double step(double x) {
    const double previous = low;
    low += a * (x - low);
    if (!ac) return low;
    high = b * (high + low - previous);
    return params.mid_scale_v + high;
  }

  Params params;
  double a = 1.0;
  double b = 1.0;
  bool ac = false;
  double low = 0.0;
  double high = 0.0;
};

}  // namespace foglab
