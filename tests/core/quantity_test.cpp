#include "foglab/core/quantity.hpp"

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

TEST(Quantity, RatesCarryTheirUnits) {
  const double lsb = 5.37e-5;
  EXPECT_DOUBLE_EQ(parse_rate("0.11", "--rate").to_rad_per_s(lsb), deg_per_h_to_rad_per_s(0.11));
  EXPECT_DOUBLE_EQ(parse_rate("0.11deg/h", "--rate").to_rad_per_s(lsb), deg_per_h_to_rad_per_s(0.11));
  EXPECT_DOUBLE_EQ(parse_rate("3e-5deg/s", "--rate").to_rad_per_s(lsb), 3e-5 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(parse_rate("5e-7rad/s", "--rate").to_rad_per_s(lsb), 5e-7);
  EXPECT_DOUBLE_EQ(parse_rate("0.01lsb", "--rate").to_rad_per_s(lsb), 0.01 * lsb);
  EXPECT_DOUBLE_EQ(parse_rate("-2", "--rate").to_rad_per_s(lsb), deg_per_h_to_rad_per_s(-2.0));
  // 1 deg/h = 4.848e-6 rad/s
  EXPECT_NEAR(deg_per_h_to_rad_per_s(1.0), 4.84813681e-6, 1e-14);
}

TEST(Quantity, DurationsCarryTheirUnits) {
  EXPECT_DOUBLE_EQ(parse_duration_s("600", "--duration"), 600.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("600s", "--duration"), 600.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("10min", "--duration"), 600.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("2h", "--duration"), 7200.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("1.5ms", "--duration"), 1.5e-3);
}

TEST(Quantity, BadTextIsRejectedNamingTheOption) {
  for (const char* bad : {"", "abc", "1deg/min", "nan", "inf", "1e999", "0.1 lsbx", "--3"}) {
    try {
      parse_rate(bad, "--rate");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--rate"), std::string::npos);
    }
  }
  EXPECT_THROW(parse_duration_s("10 days", "--duration"), InputError);
  EXPECT_THROW(parse_duration_s("nan", "--duration"), InputError);
  // Found by fuzz/quantity_fuzz.cpp: finite numbers whose unit overflows them returned an infinity.
  EXPECT_THROW(parse_duration_s("1e308h", "--duration"), InputError);
  EXPECT_THROW(parse_duration_s("-1e307min", "--duration"), InputError);
  EXPECT_THROW(parse_rate_unit("furlong/fortnight", "--units"), InputError);
  EXPECT_EQ(parse_rate_unit("deg/s", "--units"), RateUnit::kDegPerSecond);
}

}  // namespace
}  // namespace foglab
