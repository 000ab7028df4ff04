// The self-test with crosstalk from the summed drive (docs/self-test.md, procedures/drive_injector_warning.hpp):
// e = k (R + P), P the injector DAC's phase. The loop averages the injector's sawtooth to its mean <P> and reads the
// band moved by -k <P> / K_s: -pi k / K_s for a unipolar DAC (<P> = pi), 0 for an offset-binary one (<P> = 0).
// The averaging is partial (at the edge the injector wraps once per tau/k, the loop's own time constant): on the
// paper's gyro the shift measured is 0.95 of -pi k / K_s, and the offset-binary centre 0.07 of it (0.19 on this fast
// gyro: the residual of the wraps' kicks is not derived). The criterion here: the unipolar centre within 0.8 to 1.05
// of the prediction, the offset-binary centre within a quarter of it from 0, each on the paper's sweep scaled to a
// fast gyro (+-2.5 half widths over 35.6 tau/k, as the default 2400 s sweep is on the paper's gyro).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

DeadbandResult self_test(InjectorDacRange range) {
  GyroConfig c = test::linear_gyro(1e-4, RampReset::kBipolar, 15);
  c.loop.output_rate_hz = 4000.0;
  c.crosstalk.source = CrosstalkSource::kDrive;
  c.injector.dac_range = range;
  DeadbandOptions o;
  o.method = DeadbandMethod::kInjected;
  o = with_defaults(c, o);
  o.sweep_rate_rad_per_s2 = std::abs(o.to_rad_per_s - o.from_rad_per_s) / (35.6 * derive(c).tau_s / 1e-4);
  return run_deadband(c, o);
}

// The fitted band's centre. The fit's residual test may call the drive-side record badly described (the injector's
// kicks are not in the swept model) and report the zero-output reading instead; its edges still say where the band is.
double fitted_centre(const DeadbandResult& r) { return 0.5 * (r.fit_lower_rad_per_s + r.fit_upper_rad_per_s); }

bool warns_of_the_drive(const DeadbandResult& r) {
  for (const std::string& w : r.warnings) {
    if (w.find("summed drive") != std::string::npos) return true;
  }
  return false;
}

TEST(DriveSideInjector, UnipolarDacMovesTheCentreOffsetBinaryKeepsIt) {
  const GyroConfig c = test::linear_gyro(1e-4, RampReset::kBipolar, 15);
  const double predicted = -kPi * 1e-4 / derive(c).sagnac_scale_s;
  const DeadbandResult u = self_test(InjectorDacRange::kUnipolar);
  EXPECT_GT(fitted_centre(u) / predicted, 0.8);
  EXPECT_LT(fitted_centre(u) / predicted, 1.05);
  EXPECT_TRUE(warns_of_the_drive(u));
  const DeadbandResult b = self_test(InjectorDacRange::kOffsetBinary);
  EXPECT_LT(std::abs(fitted_centre(b)), 0.25 * std::abs(predicted));
  EXPECT_FALSE(warns_of_the_drive(b));
}

}  // namespace
}  // namespace foglab
