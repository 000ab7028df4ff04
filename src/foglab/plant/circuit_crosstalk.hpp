// Circuit crosstalk of a DAC voltage into the ADC input (PHYSICS.md sections 4 and 7), one sample per step():
//   u_ADC += gamma (h * V)_i + beta (h * V^2)_i,   h first order: y_i = y_{i-1} + a (x_i - y_{i-1}),
//   a = 1 - exp(-dt / tau_c)  (tau_c = 0: a = 1, direct coupling). V is the feedback DAC voltage or the summed drive.
// Sign: square modulation turns beta V^2 into the linear e = k R with k = -beta Vpi^2 / (2 pi U0) (four-state
// modulation reverses the slope: e = -k R; plant/circuit_equivalent.hpp). Both signs make a dead band: beta < 0
// (k > 0) locks the ramp at R* = -phi_s / k in every architecture; beta > 0 (k < 0) locks only on a wrap or centered
// ramp, the ramp chattering across the wrap (wrap: for 0 < phi_s < 2 pi |k|), and never on a bipolar one
// (loop/lock_theory.hpp). gamma V gives a constant bias when only the ramp wraps, a rectangular e(R) of height
// gamma V_2pi / (2 U0) over pi/2 zones when ramp and modulation wrap together. Initial state: filters at 0.
#pragma once

#include <cmath>

#include "foglab/core/error.hpp"

namespace foglab {

struct CircuitCrosstalk final {
  struct Params {
    double beta_per_v = 0.0;
    double gamma = 0.0;
    double sample_period_s = 1e-7;
    double coupling_time_constant_s = 0.0;
  };

  explicit CircuitCrosstalk(Params p) : params(p) {
    if (!std::isfinite(p.beta_per_v) || !std::isfinite(p.gamma)) throw InputError("crosstalk: non-finite coupling");
    if (!(p.sample_period_s > 0.0) || !(p.coupling_time_constant_s >= 0.0)) {
      throw InputError("crosstalk.coupling_time_constant_s must be >= 0");
    }
    a = p.coupling_time_constant_s > 0.0 ? 1.0 - std::exp(-p.sample_period_s / p.coupling_time_constant_s) : 1.0;
  }

  void reset() {
    linear = 0.0;
    square = 0.0;
  }
  bool active() const { return params.beta_per_v != 0.0 || params.gamma != 0.0; }

  double step(double v) {
    linear += a * (v - linear);
    square += a * (v * v - square);
    return params.gamma * linear + params.beta_per_v * square;
  }

  Params params;
  double a = 1.0;
  double linear = 0.0;
  double square = 0.0;
};

}  // namespace foglab
