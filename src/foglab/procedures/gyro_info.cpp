#include "foglab/procedures/gyro_info.hpp"

#include "foglab/loop/lock_theory.hpp"

namespace foglab {

GyroInfo gyro_info(const GyroConfig& config) {
  GyroInfo g;
  g.derived = derive(config);
  g.config.config = config;
  if (const auto band = lock_interval_rate_rad_per_s(config)) {
    g.dead_band_theory_rad_per_s = std::array<double, 2>{band->lower_rad, band->upper_rad};
    const auto phase = lock_interval_phase(config);
    g.dead_band_theory_lsb_per_tau =
        std::array<double, 2>{phase->lower_rad / g.derived.lsb_phase_rad, phase->upper_rad / g.derived.lsb_phase_rad};
  }
  return g;
}

}  // namespace foglab
