// The result writers (io/result_json.hpp, io/result_text.hpp) on a result of every supported field type: keys in
// visiting order, SI values scaled to their keys' units, enums by name, empty optionals null, nested results as
// objects, and the summary lines in the field's digits.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "foglab/core/constants.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/io/result_text.hpp"

namespace foglab {
namespace {

enum class Colour { kRed, kBlue };
inline constexpr std::array kColourNames{std::pair{std::string_view("red"), Colour::kRed},
                                         std::pair{std::string_view("blue"), Colour::kBlue}};
constexpr EnumNames<Colour> enum_names(Colour) { return kColourNames; }

struct Inner {
  double rate_rad_per_s = 0.0;
  template <class V>
  void visit(V& v) const {
    v("rate_deg_per_h", rate_rad_per_s, {.doc = "inner rate", .scale = kDegPerHPerRadPerS, .unit = "deg/h",
                                         .summary = true, .digits = 4});
  }
};

struct Outer {
  double lower_rad_per_s = deg_per_h_to_rad_per_s(-0.0589);
  std::int64_t resets = 42;
  bool locked = true;
  Colour colour = Colour::kBlue;
  std::string name = "paper";
  std::optional<double> missing;
  std::optional<double> present = 2.5;
  std::vector<double> trace_rad_per_s{deg_per_h_to_rad_per_s(1.0), deg_per_h_to_rad_per_s(-2.0)};
  std::array<double, 2> bracket{1.0, 2.0};
  Inner inner{deg_per_h_to_rad_per_s(0.123456)};
  std::vector<Inner> many{Inner{0.0}, Inner{deg_per_h_to_rad_per_s(3.0)}};
  template <class V>
  void visit(V& v) const {
    v("lower_deg_per_h", lower_rad_per_s,
      {.doc = "lower edge", .scale = kDegPerHPerRadPerS, .unit = "deg/h", .summary = true, .digits = 3});
    v("resets", resets, {.doc = "resets", .summary = true});
    v("locked", locked, {.doc = "locked", .summary = true});
    v("colour", colour, {.doc = "colour", .summary = true});
    v("name", name, {});
    v("missing", missing, {.doc = "missing", .summary = true});
    v("present", present, {});
    v("trace_deg_per_h", trace_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("bracket", bracket, {});
    v("inner", inner, {.summary = true});
    v("many", many, {});
  }
};

TEST(ResultJson, WritesEveryFieldTypeInOrderAndInItsKeysUnit) {
  const nlohmann::ordered_json j = to_json(Outer{});
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"lower_deg_per_h", "resets", "locked", "colour", "name", "missing",
                                            "present", "trace_deg_per_h", "bracket", "inner", "many"}));
  EXPECT_NEAR(j["lower_deg_per_h"].get<double>(), -0.0589, 1e-15);
  EXPECT_EQ(j["resets"].get<std::int64_t>(), 42);
  EXPECT_TRUE(j["locked"].get<bool>());
  EXPECT_EQ(j["colour"], "blue");
  EXPECT_EQ(j["name"], "paper");
  EXPECT_TRUE(j["missing"].is_null());
  EXPECT_EQ(j["present"].get<double>(), 2.5);
  ASSERT_EQ(j["trace_deg_per_h"].size(), 2u);
  EXPECT_NEAR(j["trace_deg_per_h"][1].get<double>(), -2.0, 1e-14);
  EXPECT_EQ(j["bracket"][1].get<double>(), 2.0);
  EXPECT_NEAR(j["inner"]["rate_deg_per_h"].get<double>(), 0.123456, 1e-14);
  ASSERT_EQ(j["many"].size(), 2u);
  EXPECT_NEAR(j["many"][1]["rate_deg_per_h"].get<double>(), 3.0, 1e-14);
}

TEST(ResultText, PrintsTheSummaryFieldsToTheirDigits) {
  const std::string text = summary_text(Outer{});
  EXPECT_NE(text.find("lower edge"), std::string::npos);
  EXPECT_NE(text.find("-0.0589 deg/h"), std::string::npos) << text;
  EXPECT_NE(text.find("42"), std::string::npos);
  EXPECT_NE(text.find("yes"), std::string::npos);
  EXPECT_NE(text.find("blue"), std::string::npos);
  EXPECT_NE(text.find("none"), std::string::npos);
  EXPECT_NE(text.find("inner rate"), std::string::npos);
  EXPECT_NE(text.find("0.1235 deg/h"), std::string::npos) << text;
  EXPECT_EQ(text.find("paper"), std::string::npos) << "a field not marked summary";
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 6);  // five fields and the inner one
}

}  // namespace
}  // namespace foglab
