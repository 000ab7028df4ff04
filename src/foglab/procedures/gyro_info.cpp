#include "foglab/procedures/gyro_info.hpp"

#include "foglab/loop/lock_theory.hpp"
#include "foglab/plant/circuit_equivalent.hpp"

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
  const CrosstalkParams& x = config.crosstalk;
  if (x.model == CrosstalkModel::kCircuit) {
    if (const auto eq = circuit_equivalent(config)) {
      g.circuit_equivalent_k = eq->k;
      g.circuit_bias_rad_per_s = eq->bias_rad / g.derived.sagnac_scale_s;  // the reading is (phi_s + b) / K_s
    }
    g.dead_band_theory_note = circuit_equivalent_note(config);
    if (g.circuit_equivalent_k && *g.circuit_equivalent_k < 0.0 && config.loop.ramp_reset == RampReset::kBipolar) {
      g.dead_band_theory_note += "; k < 0 never locks on a bipolar ramp";
    }
  } else if (x.model == CrosstalkModel::kLinear && x.k < 0.0) {
    g.dead_band_theory_note = config.loop.ramp_reset == RampReset::kBipolar
                                  ? "k < 0 never locks on a bipolar ramp (the reset lands where e is continuous)"
                                  : "k < 0: the locked ramp chatters across the wrap";
  }
  return g;
}

}  // namespace foglab
