// The phase-domain crosstalk models of PHYSICS.md section 4: e(R), the demodulated error that crosstalk adds, as a
// function of the absolute ramp phase R (rad) that the DAC outputs.
//   none:   e = 0
//   linear: e = k R                      (R the absolute phase, within the reset architecture's range)
//   sine:   e = A sin(R + theta)
//   table:  e sampled over one ramp period [0, 2 pi), linearly interpolated, periodic in R
// The circuit model has no closed e(R); it emerges in the sample engine and is measured by `characterize`.
#pragma once

#include "foglab/config/gyro_config.hpp"

namespace foglab {

// e(R) in rad for the phase-domain models; 0 for none and circuit.
double crosstalk_error_rad(const CrosstalkParams& params, const CrosstalkTableData& table, double ramp_phase_rad);

// True when the model gives a level-dependent e(R) in the phase domain.
bool has_phase_crosstalk(const CrosstalkParams& params);

}  // namespace foglab
