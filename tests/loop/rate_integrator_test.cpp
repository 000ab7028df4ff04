// The rate register (loop/rate_integrator.hpp): s_{n+1} = s_n - floor(d_n K_q / 2^32), saturating at [-pi, pi).
#include "foglab/loop/rate_integrator.hpp"

#include <cstdint>

#include <gtest/gtest.h>

namespace foglab {
namespace {

TEST(RateIntegrator, IsTheDifferenceEquation) {
  // s_{n+1} = s_n - floor(K_q d_n / 2^32); K = 1/4 is exact in K_q.
  RateIntegrator r({0.25});
  EXPECT_EQ(r.step(400), -100);
  EXPECT_EQ(r.step(-40), -90);
  EXPECT_EQ(r.step(0), -90);
  RateIntegrator deadbeat({1.0});
  EXPECT_EQ(deadbeat.step(kPiUnits), -kPiUnits);
  EXPECT_THROW(RateIntegrator({0.0}), InputError);
  EXPECT_THROW(RateIntegrator({1.5}), InputError);
}

// A loop pushed beyond the interferometer's range (any error, e.g. a noise tail) holds the register at +-pi, so a
// ramp step never reaches 2 pi and the ramp's single reset keeps it in range.
TEST(RateIntegrator, SaturatesAtPlusMinusPi) {
  RateIntegrator r({1.0});
  const std::int64_t big = std::int64_t{1} << 58;  // 2^10 pi
  for (int i = 0; i < 100; ++i) r.step(-big);
  EXPECT_EQ(r.rate, kPiUnits - 1);
  for (int i = 0; i < 100; ++i) r.step(big);
  EXPECT_EQ(r.rate, -kPiUnits);
  // Back inside, it integrates again from the bound.
  EXPECT_EQ(r.step(-kPiUnits / 2), -kPiUnits / 2);
}

}  // namespace
}  // namespace foglab
