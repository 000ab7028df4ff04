// The feedback DAC that drives the Y-waveguide (PHYSICS.md section 7). Its integer code c (2^N codes = 2 pi; signed,
// with headroom for ramp plus modulation) becomes the voltage
//   V_target = c V_lsb g,   V_lsb = V_2pi / 2^N = 2 Vpi / 2^N,   g = (1 + gain_error)(1 + trim)
// set_code(c) latches a new code at an edge; then one step() per ADC sample gives
//   v_i = v_{i-1} + a (V_target - v_{i-1}),  a = 1 - exp(-dt / tau_dac)  (a = 1: ideal, V_target from the edge)
//   plus, in the first sample after a code change, a glitch of area G w / dt with w = ((c XOR c_prev) mod 2^B)/(2^B - 1)
//   the significance-weighted share of toggled bits (B bits): a full major carry gives G, an LSB toggle G / (2^B - 1).
// trim is written by the gain loop. Initial state: c = 0, v = 0.
#pragma once

#include <cmath>
#include <cstdint>

#include "foglab/core/error.hpp"

namespace foglab {

struct FeedbackDac final {
  struct Params {
    int ramp_bits = 15;            // N: 2^N codes = 2 pi
    int bits = 17;                 // B: the register width the glitch model sees
    double v_pi_v = 3.5;
    double gain_error = 0.0;
    double sample_period_s = 1e-7;
    double settling_time_constant_s = 0.0;  // 0: ideal
    double glitch_v_s = 0.0;                // G
  };

  explicit FeedbackDac(Params p) : params(p) {
    if (p.ramp_bits < 2 || p.ramp_bits > 24 || p.bits < p.ramp_bits || p.bits > 30) {
      throw InputError("feedback DAC: bits out of range");
    }
    if (!(p.v_pi_v > 0.0)) throw InputError("sample.v_pi_v must be positive");
    if (!(p.gain_error > -1.0)) throw InputError("sample.dac_gain_error must exceed -1");
    if (!(p.sample_period_s > 0.0) || !(p.settling_time_constant_s >= 0.0)) {
      throw InputError("feedback DAC: times must be positive");
    }
    v_lsb = 2.0 * p.v_pi_v / static_cast<double>(std::int64_t{1} << p.ramp_bits);
    a = p.settling_time_constant_s > 0.0 ? 1.0 - std::exp(-p.sample_period_s / p.settling_time_constant_s) : 1.0;
    mask = (std::int64_t{1} << p.bits) - 1;
    glitch_per_weight_v = p.glitch_v_s / p.sample_period_s / static_cast<double>(mask);
    set_trim(0.0);
  }

  void reset() {
    code = 0;
    v = 0.0;
    target = 0.0;
    glitch = 0.0;
  }
  bool smooth() const { return a != 1.0 || params.glitch_v_s != 0.0; }

  void set_trim(double t) {
    trim = t;
    volts_per_code = v_lsb * (1.0 + params.gain_error) * (1.0 + t);
  }

  void set_code(std::int64_t c) {
    if (params.glitch_v_s != 0.0) glitch = glitch_per_weight_v * static_cast<double>((c ^ code) & mask);
    code = c;
    target = static_cast<double>(c) * volts_per_code;
  }

  double step() {
    v += a * (target - v);
    const double out = v + glitch;
    glitch = 0.0;
    return out;
  }

  Params params;
  double v_lsb = 0.0;
  double a = 1.0;
  std::int64_t mask = 0;
  double glitch_per_weight_v = 0.0;
  double trim = 0.0;
  double volts_per_code = 0.0;
  std::int64_t code = 0;
  double v = 0.0;
  double target = 0.0;
  double glitch = 0.0;
};

}  // namespace foglab
