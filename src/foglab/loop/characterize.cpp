#include "foglab/loop/characterize.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/plant/crosstalk_code_table.hpp"

namespace foglab {

PhaseInterval lock_interval_from_samples(const std::vector<double>& e) {
  FOGLAB_CHECK(!e.empty(), "no samples of e(R)");
  const auto [mn, mx] = std::minmax_element(e.begin(), e.end());
  return {-*mx, -*mn};
}

Characterization characterize(const GyroConfig& config, EngineKind engine, const CharacterizeOptions& o) {
  if (o.points < 2 || o.points > 1'000'000) throw InputError("--points: must lie in [2, 1e6]");
  if (o.taus_per_point < 1 || o.taus_per_point > 100'000'000) throw InputError("--taus: must lie in [1, 1e8]");
  const DerivedQuantities d = derive(config);
  const double lo = ramp_range_min_rad(config.loop.ramp_reset);
  const double hi = ramp_range_max_rad(config.loop.ramp_reset);
  Characterization c;
  for (int i = 0; i < o.points; ++i) {
    // The DAC code the frozen ramp shows, and its phase: P codes from the first to the last of the range, so the
    // extremes of e (what the lock rule needs) are among them.
    const double r = lo + i * (hi - d.lsb_phase_rad - lo) / (o.points - 1) + 1e-9 * d.lsb_phase_rad;
    c.ramp_phase_rad.push_back(std::floor(r / d.lsb_phase_rad) * d.lsb_phase_rad);
  }
  if (engine == EngineKind::kPhase) {
    if (config.crosstalk.model == CrosstalkModel::kCircuit) {
      throw InputError(located_message(config.source_file, config.line_of("crosstalk.model"), "crosstalk.model",
                                       "\"circuit\" crosstalk emerges in the sample engine only (--engine sample)"));
    }
    const CrosstalkCodeTable table(config);
    for (double r : c.ramp_phase_rad) {
      const auto code = static_cast<std::int64_t>(std::llround(r / d.lsb_phase_rad));
      c.error_rad.push_back(table.active ? units_to_phase(table.units[static_cast<std::size_t>(code + table.offset)])
                                         : 0.0);
      c.gain_signal_rad.push_back(0.0);
    }
  } else {
    SampleEngine e(config, std::make_shared<ConstantRate>(0.0), {.include_earth_rate = false, .injected_rate = nullptr});
    const double slowest_s = std::max({config.sample.dac_settling_time_constant_s,
                                       config.crosstalk.coupling_time_constant_s,
                                       config.sample.front_end_highpass_hz > 0.0
                                           ? 1.0 / (kTwoPi * config.sample.front_end_highpass_hz)
                                           : 0.0,
                                       config.sample.front_end_lowpass_hz > 0.0
                                           ? 1.0 / (kTwoPi * config.sample.front_end_lowpass_hz)
                                           : 0.0});
    const auto settle = static_cast<std::int64_t>(4 + std::ceil(12.0 * slowest_s / d.tau_s));
    for (double r : c.ramp_phase_rad) {
      // Half an LSB above the code boundary, so the DAC shows exactly that code.
      const OpenLoopResult m = e.open_loop(r + 0.5 * d.lsb_phase_rad, settle, o.taus_per_point);
      c.error_rad.push_back(m.error_rad);
      c.gain_signal_rad.push_back(m.gain_signal_rad);
    }
  }
  c.predicted_phase = lock_interval_from_samples(c.error_rad);
  c.predicted_rate_rad_per_s = {c.predicted_phase.lower_rad / d.sagnac_scale_s,
                                c.predicted_phase.upper_rad / d.sagnac_scale_s};
  c.engine = engine;
  c.ramp_reset = config.loop.ramp_reset;
  c.crosstalk_model = config.crosstalk.model;
  c.crosstalk_source = config.crosstalk.source;
  c.taus_per_point = o.taus_per_point;
  c.earth_rate_input_rad_per_s = d.earth_rate_input_rad_per_s;
  return c;
}

}  // namespace foglab
