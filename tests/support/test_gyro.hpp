// Gyro configurations for tests, built in code from the paper's gyro.
#pragma once

#include "foglab/config/gyro_config.hpp"

namespace foglab::test {

// The paper's gyro (SPEC.md defaults) with the given crosstalk; level axis pointing east (no earth rate).
inline GyroConfig paper_gyro() {
  GyroConfig c;
  c.name = "test";
  return c;
}

inline GyroConfig linear_gyro(double k, RampReset reset, int ramp_bits = 18, double gain = 0.25) {
  GyroConfig c = paper_gyro();
  c.loop.ramp_bits = ramp_bits;
  c.loop.ramp_reset = reset;
  c.loop.gain = gain;
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.k = k;
  return c;
}

inline GyroConfig sine_gyro(double amplitude_rad, double phase_rad, RampReset reset, int ramp_bits = 18) {
  GyroConfig c = paper_gyro();
  c.loop.ramp_bits = ramp_bits;
  c.loop.ramp_reset = reset;
  c.crosstalk.model = CrosstalkModel::kSine;
  c.crosstalk.amplitude_rad = amplitude_rad;
  c.crosstalk.phase_rad = phase_rad;
  return c;
}

// A gyro for the sample engine: the paper's at 8 samples per tau, 1 skipped, the gain loop off.
inline GyroConfig sample_gyro(RampReset reset, int ramp_bits = 18, int adc_bits = 14) {
  GyroConfig c = paper_gyro();
  c.loop.ramp_bits = ramp_bits;
  c.loop.ramp_reset = reset;
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 1;
  c.sample.adc_bits = adc_bits;
  c.sample.gain_loop = false;
  return c;
}

}  // namespace foglab::test
