// The adaptive edge search of the self-test (`foglab deadband --method injected --strategy adaptive`): instead of a
// slow sweep, the injector holds a sequence of constant levels (dwells), each sized from the loop's time constant
// T = tau / k, and each edge is bracketed to +-2 % of the half width.
//
// The physics it uses (linear model, PHYSICS.md section 5): locked at a level `in`, the ramp sits at R*(in). Stepped
// to a level m past the edge, it runs from there to the reset boundary R*(edge) in
//   t_r = T ln((m - in) / (m - edge)),   so   edge = m - (m - in) exp(-t_r / T)
// (input rates, measured from the band's centre outwards). A dwell at m that shows no reset within D = 2.5 T leaves
// m inside, up to (m - in) e^-2.5; one that resets gives an estimate of the edge, and the next level is placed 2 %
// beyond it or 2 % inside it until the bracket is 4 % of the half width wide. After a reset the level goes back to
// `in` for 2.5 T so the ramp is locked again before the next dwell. T itself is measured first: a step from the
// centre to a level inside makes the output jump and decay as exp(-t / T).
// The search sees only what the gyro's firmware sees: the output rate and the reset count of each output sample.
#pragma once

#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace foglab {

struct Dwell {
  double input_rad_per_s = 0.0;  // the level (true + injected)
  double duration_s = 0.0;
  bool reset = false;
  double reset_after_s = 0.0;
  const char* purpose = "";
};

struct AdaptiveSearchResult {
  double lower_rad_per_s = 0.0;
  double upper_rad_per_s = 0.0;
  double lower_bracket_rad_per_s[2] = {0.0, 0.0};
  double upper_bracket_rad_per_s[2] = {0.0, 0.0};
  double time_constant_s = 0.0;  // T = tau / k, measured
  double gyro_time_s = 0.0;
  std::vector<Dwell> dwells;
};

AdaptiveSearchResult run_adaptive_search(const GyroConfig& config, const DeadbandOptions& options);

}  // namespace foglab
