#include "foglab/plant/adc.hpp"

#include <gtest/gtest.h>

namespace foglab {
namespace {

TEST(Adc, RejectsBadParameters) {
  EXPECT_THROW(Adc({1, 2.0}), InputError);
  EXPECT_THROW(Adc({14, 0.0}), InputError);
}

TEST(Adc, MidTreadQuantisationAndClipping) {
  // code = clamp(floor(u / LSB + 1/2), 0, 2^b - 1); LSB = FS / 2^b.
  Adc adc({4, 1.6});  // LSB = 0.1 V
  EXPECT_EQ(adc.step(0.0), 0);
  EXPECT_EQ(adc.step(0.049), 0);
  EXPECT_EQ(adc.step(0.051), 1);
  EXPECT_EQ(adc.step(0.8), 8);
  EXPECT_EQ(adc.step(0.849), 8);
  EXPECT_EQ(adc.step(1.449), 14);
  EXPECT_EQ(adc.clipped, 0);
  EXPECT_EQ(adc.step(1.551), 15);
  EXPECT_EQ(adc.step(-0.06), 0);
  EXPECT_EQ(adc.step(7.0), 15);
  EXPECT_EQ(adc.clipped, 3);
  Adc copy = adc;
  EXPECT_EQ(copy.step(0.33), adc.step(0.33));
}

}  // namespace
}  // namespace foglab
