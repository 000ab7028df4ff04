#include "foglab/plant/circuit_crosstalk.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/plant/drive_adder.hpp"

namespace foglab {
namespace {

TEST(CircuitCrosstalk, RejectsBadParameters) {
  EXPECT_THROW(CircuitCrosstalk({.sample_period_s = 0.0}), InputError);
  EXPECT_THROW(CircuitCrosstalk({.sample_period_s = 1e-8, .coupling_time_constant_s = -1.0}), InputError);
}

TEST(CircuitCrosstalk, DirectCouplingIsGammaVPlusBetaVSquared) {
  CircuitCrosstalk x({.beta_per_v = -1e-3, .gamma = 2e-4, .sample_period_s = 1e-8});
  for (double v : {0.0, 1.5, -3.0}) EXPECT_DOUBLE_EQ(x.step(v), 2e-4 * v - 1e-3 * v * v);
}

TEST(CircuitCrosstalk, CouplingFilterIsFirstOrder) {
  // h * V for a step V from 0: V (1 - exp(-i dt / tau)); h * V^2 likewise with V^2.
  CircuitCrosstalk x({.beta_per_v = 1e-3, .gamma = 1e-2, .sample_period_s = 1e-8, .coupling_time_constant_s = 5e-8});
  for (int i = 1; i < 10; ++i) {
    const double w = 1.0 - std::exp(-i * 1e-8 / 5e-8);
    EXPECT_NEAR(x.step(2.0), (1e-2 * 2.0 + 1e-3 * 4.0) * w, 1e-15);
  }
  CircuitCrosstalk copy = x;
  EXPECT_EQ(copy.step(-1.0), x.step(-1.0));
}

TEST(DriveAdder, SumsFeedbackAndInjectedVoltages) {
  const DriveAdder adder;
  EXPECT_EQ(adder.step(1.25, 0.0), 1.25);
  EXPECT_EQ(adder.step(1.25, -0.5), 0.75);
}

}  // namespace
}  // namespace foglab
