#include "foglab/plant/crosstalk_code_table.hpp"

#include "foglab/core/constants.hpp"
#include "foglab/core/phase_units.hpp"
#include "foglab/plant/crosstalk.hpp"

namespace foglab {

CrosstalkCodeTable::CrosstalkCodeTable(const GyroConfig& config, bool extend_for_injector) {
  const int n = config.loop.ramp_bits;
  std::int64_t count = std::int64_t{1} << n;
  switch (config.loop.ramp_reset) {
    case RampReset::kWrap: offset = 0; break;
    case RampReset::kCentered: offset = std::int64_t{1} << (n - 1); break;
    case RampReset::kBipolar:
      offset = std::int64_t{1} << n;
      count *= 2;
      break;
  }
  if (extend_for_injector) {
    count += std::int64_t{1} << n;
    if (config.injector.dac_range == InjectorDacRange::kOffsetBinary) offset += std::int64_t{1} << (n - 1);
  }
  active = has_phase_crosstalk(config.crosstalk);
  if (!active) return;
  units.resize(static_cast<std::size_t>(count));
  const double lsb_rad = kTwoPi / static_cast<double>(std::int64_t{1} << n);
  for (std::int64_t i = 0; i < count; ++i) {
    const double phase = static_cast<double>(i - offset) * lsb_rad;
    units[static_cast<std::size_t>(i)] = phase_to_units(crosstalk_error_rad(config.crosstalk, config.table_data, phase));
  }
}

}  // namespace foglab
