// The phase-domain form of circuit crosstalk (PHYSICS.md section 4), where one exists: what `info` and `simulate`
// take as the closed-form band of a circuit gyro. With V = (Vpi / pi) R + V_m the DAC voltage (ramp plus
// modulation, dac_wrap = "ramp": the modulation is added after the ramp wraps), the demodulated error
// d = r_n (X_n - X_{n-1}) / (2 U0), r_n = -sgn(Delta V_m,n), picks out of u_ADC += beta V^2 + gamma V:
//   beta V^2:  2 beta V_R Delta V_m  ->  e = k R,  k = -f beta Vpi^2 / (2 pi U0)      (square modulation)
//              (four-state: the rate signal (S2 + S3) - (S1 + S4) reverses the sign, k = +beta Vpi^2 / (2 pi U0))
//   gamma V:   gamma Delta V_m       ->  a constant e = b = -f gamma Vpi / (4 U0) (|Delta V_m| = Vpi / 2): a bias
//              of the reading, no lock, shifting the band by -b
// f is the coupling filter's gain on the square wave of half period M samples, averaged over the samples the
// demodulator keeps (i = skip .. M-1 of a slot): in the periodic state y_i = a - (a + Y) q^(i+1), q = exp(-dt/tau_c),
// Y = a (1 - q^M) / (1 + q^M), so f = 1 - 2 / (1 + q^M) mean(q^(i+1)); f = 1 for direct coupling (tau_c = 0).
// No phase-domain form (nullopt): random-walk modulation (it decorrelates the level-dependent error), four-state with
// a coupling filter, or gamma with dac_wrap = "total" (ramp and modulation wrap together: the rectangular e(R) of
// height gamma V_2pi / (2 U0) over pi/2 zones that `characterize` measures).
#pragma once

#include <optional>
#include <string>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

struct CircuitEquivalent {
  double k = 0.0;         // rad/rad: e = k R + bias
  double bias_rad = 0.0;  // the constant error gamma V gives
  double filter_gain = 1.0;
};

// The equivalent of a circuit-crosstalk gyro (crosstalk.model = "circuit"); nullopt for any other model, or where
// the header says no phase-domain form exists.
std::optional<CircuitEquivalent> circuit_equivalent(const GyroConfig& config);

// One line saying what the circuit terms give (for `info`), "" for other models.
std::string circuit_equivalent_note(const GyroConfig& config);

}  // namespace foglab
