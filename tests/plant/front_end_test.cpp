#include "foglab/plant/front_end.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

TEST(FrontEnd, RejectsBadParameters) {
  EXPECT_THROW(FrontEnd({.sample_rate_hz = 0.0}), InputError);
  EXPECT_THROW(FrontEnd({.sample_rate_hz = 1e6, .highpass_hz = 6e5}), InputError);
}

TEST(FrontEnd, WithoutFiltersPassesTheInput) {
  FrontEnd f({.sample_rate_hz = 1e6});
  EXPECT_FALSE(f.active());
  EXPECT_EQ(f.step(0.123), 0.123);
}

TEST(FrontEnd, LowPassStepResponse) {
  // From the bias level U0 to x: l_i = x + (U0 - x) (1 - a)^i, a = 1 - exp(-2 pi f dt).
  FrontEnd f({.sample_rate_hz = 1e6, .lowpass_hz = 1e5, .bias_level_v = 1.0});
  const double b = std::exp(-kTwoPi * 1e5 / 1e6);
  for (int i = 1; i < 20; ++i) EXPECT_NEAR(f.step(1.5), 1.5 - 0.5 * std::pow(b, i), 1e-12);
}

TEST(FrontEnd, AcCouplingRemovesDcAroundMidScale) {
  // High-pass: a constant input decays to the mid-scale level; the first sample keeps the whole step.
  FrontEnd f({.sample_rate_hz = 1e6, .highpass_hz = 1e3, .mid_scale_v = 1.0, .bias_level_v = 1.0});
  const double b = std::exp(-kTwoPi * 1e3 / 1e6);
  EXPECT_NEAR(f.step(1.2), 1.0 + 0.2 * b, 1e-12);
  double y = 0.0;
  for (int i = 0; i < 20000; ++i) y = f.step(1.2);
  EXPECT_NEAR(y, 1.0, 1e-9);
  FrontEnd copy = f;
  EXPECT_EQ(copy.step(0.7), f.step(0.7));
}

}  // namespace
}  // namespace foglab
