#include "foglab/procedures/drive_injector_warning.hpp"

#include <optional>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/plant/circuit_equivalent.hpp"

namespace foglab {

std::string drive_injector_warning(const GyroConfig& c) {
  if (c.crosstalk.source != CrosstalkSource::kDrive || c.injector.dac_range != InjectorDacRange::kUnipolar) return "";
  if (c.crosstalk.model == CrosstalkModel::kNone) return "";
  std::optional<double> k;
  if (c.crosstalk.model == CrosstalkModel::kLinear) k = c.crosstalk.k;
  if (const auto eq = circuit_equivalent(c)) k = eq->k;
  std::string shift = "about -k pi / K_s";
  if (k) {
    // <P> = pi g, g the injector's gain through the adder.
    const double g = (1.0 + c.injector.gain_error) * (1.0 + c.injector.adder_mismatch);
    shift = fmt::format("about {:+.3g} deg/h (-k pi / K_s)",
                        rad_per_s_to_deg_per_h(-*k * kPi * g / derive(c).sagnac_scale_s));
  }
  return fmt::format("crosstalk comes from the summed drive and the injector DAC is unipolar (code in [0, 2^N), mean "
                     "phase pi): the self-test's band centre moves by {}; an offset-binary injector DAC "
                     "([injector] dac_range = \"offset-binary\") keeps it centred, the turntable is not affected",
                     shift);
}

}  // namespace foglab
