// The sign of a linear crosstalk's k read from a recorded sweep, for a log analysed without its config
// (procedures/log_analysis.hpp). In the slow-time loop the output is y = Omega_in + b + k R / K_s (PHYSICS.md
// section 5), and a reset moves R by -2 pi sgn(dR/dt) = 2 pi sgn(y): the output jumps by
//   Delta y = sgn(y) 2 pi k / K_s,
// away from zero for k > 0 (then decays back toward it as the ramp relaxes toward R* = -phi_s / k), toward zero for
// k < 0 (then runs away from it: the fixed point repels; a k < 0 loop locks only across a wrap, chattering there with
// zero output and no plateau, loop/lock_theory.hpp). Each block i with a reset and none in the two blocks either side
// (the period longer than five blocks, so the sawtooth's own trend over blocks i - 1 .. i + 1 is smaller than its
// jump) votes sgn((y_{i+1} - y_{i-1}) (y_{i+1} + y_{i-1})), when the jump exceeds 3 sigma of a difference of two
// blocks (sqrt 2 the block noise). k < 0 needs at least 3 votes and three times as many as k > 0; otherwise k > 0,
// the sign every analysis assumed before it could read this.
#pragma once

#include <cstddef>

#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

struct CrosstalkSignReading {
  int sign = 1;  // +1 or -1
  std::size_t votes_positive = 0;
  std::size_t votes_negative = 0;
};

// block_noise_rad_per_s: the record's block-mean noise (zero_output.hpp's; 0 for a noiseless record).
CrosstalkSignReading read_crosstalk_sign(const SweepRecord& record, double block_noise_rad_per_s);

}  // namespace foglab
