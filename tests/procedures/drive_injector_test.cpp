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
  ASSERT_TRUE(u.fit_ok) << u.fit_failure;
  EXPECT_GT(u.center_rad_per_s() / predicted, 0.8);
  EXPECT_LT(u.center_rad_per_s() / predicted, 1.05);
  EXPECT_TRUE(warns_of_the_drive(u));
  const DeadbandResult b = self_test(InjectorDacRange::kOffsetBinary);
  ASSERT_TRUE(b.fit_ok) << b.fit_failure;
  EXPECT_LT(std::abs(b.center_rad_per_s()), 0.25 * std::abs(predicted));
  EXPECT_FALSE(warns_of_the_drive(b));
}

}  // namespace
}  // namespace foglab
