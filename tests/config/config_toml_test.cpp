// config_to_toml: the text reads back to the same configuration, field for field and bit for bit.
#include "foglab/config/config_toml.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "foglab/config/load_config.hpp"

namespace foglab {
namespace {

// Every example and test gyro: written, read back, written again gives the same text (so every field, doubles by
// their shortest round-trip form, survives).
TEST(ConfigToml, RoundTripsTheExamples) {
  for (const char* file : {"examples/chen2020.toml", "examples/chen2020_drive.toml",
                           "examples/chen2020_phase_jumps.toml", "examples/board/x.toml"}) {
    const GyroConfig a = load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/" + file);
    const std::string text = config_to_toml(a);
    const GyroConfig b = parse_gyro_config(text, "roundtrip.toml");
    EXPECT_EQ(config_to_toml(b), text) << file;
    EXPECT_EQ(b.crosstalk.k, a.crosstalk.k) << file;
    EXPECT_EQ(b.name, a.name) << file;
  }
}

TEST(ConfigToml, FloatsReadBackBitForBit) {
  for (const double x : {2200.0, 0.1, 1.6e-7, -3.0, 1e300, 1e-300,
                         0.30000000000000004}) {
    const std::string s = toml_float(x);
    EXPECT_NE(s.find_first_of(".eE"), std::string::npos) << s;
    EXPECT_EQ(std::stod(s), x) << s;
  }
}

TEST(ConfigToml, QuotesAndEscapes) {
  EXPECT_EQ(toml_quoted("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000A\"");
  GyroConfig c = load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
  c.name = "odd \"name\"\t\\";
  EXPECT_EQ(parse_gyro_config(config_to_toml(c), "x.toml").name, c.name);
}

}  // namespace
}  // namespace foglab
