// io/json_check.hpp: a NaN or an infinity anywhere in a result's JSON is refused with its path; finite numbers,
// nulls, strings and integers pass.
#include "foglab/io/json_check.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"

namespace foglab {
namespace {

TEST(JsonCheck, NamesThePathOfTheFirstNonFiniteNumber) {
  nlohmann::ordered_json j;
  j["fit"]["scale"] = 1.0;
  j["fit"]["scale_sd"] = std::numeric_limits<double>::quiet_NaN();
  try {
    check_finite_json(j);
    FAIL() << "NaN passed";
  } catch (const InternalError& e) {
    EXPECT_STREQ(e.what(), "non-finite number in JSON output at $.fit.scale_sd");
  }
  nlohmann::ordered_json a = nlohmann::ordered_json::array({0.5, 1.0, -std::numeric_limits<double>::infinity()});
  EXPECT_THROW(check_finite_json(a, "$.x"), InternalError);
}

TEST(JsonCheck, FiniteValuesPass) {
  nlohmann::ordered_json j = {{"a", 1e308}, {"b", nullptr}, {"c", "nan"}, {"d", std::int64_t{-5}}};
  j["e"] = nlohmann::ordered_json::array({-0.0, 4.9e-324});
  EXPECT_NO_THROW(check_finite_json(j));
}

}  // namespace
}  // namespace foglab
