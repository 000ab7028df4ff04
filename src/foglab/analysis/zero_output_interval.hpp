// The zero-output interval of a swept gyro, model-free (IEEE 528: the input range over which the output does not
// change). Inside the dead band a swept gyro does not output zero but a plateau P = (tau/k) dOmega/dt (PHYSICS.md
// section 5), so the criterion is flatness, not |output| ~ 0: the interval is the longest run of consecutive blocks
// whose outputs all lie within z combined standard errors of the run's own level,
//   |y_l - P| <= z sqrt(se_l^2 + se_P^2 + floor^2),
// found by trying each block's output as the level and refining the best run's level to its mean. The floor is the
// spread of the output outside any lock divided by 1e6 (a noise-free record has se = 0).
// The edges are the applied-rate extremes of the run's blocks: entering and leaving lock take ~tau/k, so the run
// sits slightly inside the static band; the swept-model fit (swept_lock_fit.hpp) finds the static edges.
#pragma once

#include <optional>
#include <span>

#include "foglab/analysis/block_average.hpp"

namespace foglab {

struct ZeroOutputInterval {
  double lower_rad_per_s = 0.0;  // applied rate (the blocks' unit: rad/s in the library)
  double upper_rad_per_s = 0.0;
  double plateau_rad_per_s = 0.0;  // output level inside
  double plateau_se_rad_per_s = 0.0;
  double sweep_rate_rad_per_s2 = 0.0;  // d(applied)/dt over the run, from a least-squares line
  std::size_t first_block = 0;
  std::size_t blocks = 0;
};

// nullopt when no run of at least 3 blocks is flat.
std::optional<ZeroOutputInterval> zero_output_interval(std::span<const Block> blocks, double z = 4.0);

}  // namespace foglab
