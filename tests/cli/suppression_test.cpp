// `foglab suppression` end to end: one JSON object with every method's measured costs, the reference ratio, the
// methods an engine does not run listed with their reason, bad arguments exit 2.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

class SuppressionCli : public foglab::test::CliFixture {
 protected:
  SuppressionCli() : CliFixture("suppression") {}
  void SetUp() override {
    CliFixture::SetUp();
    // The paper's gyro with k = 1e-3 and an 18-bit ramp: tau/k = 10.8 ms, a band of +-363 deg/h.
    std::string text = foglab::test::slurp(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
    text.replace(text.find("\nk = 1.6e-7"), 11, "\nk = 1e-3");
    text.replace(text.find("ramp_bits = 15"), 14, "ramp_bits = 18");
    gyro_ = (dir_ / "fast.toml").string();
    std::ofstream(gyro_) << text;
  }
  std::string gyro_;
};

TEST_F(SuppressionCli, ComparesTheMethodsAgainstTheUnsuppressedGyro) {
  std::string out;
  ASSERT_EQ(run("suppression " + gyro_ + " --methods phase-jumps,random-walk-modulation --jump-interval 1ms "
                "--noise-duration 4 --json", &out), 0);
  const auto j = nlohmann::json::parse(out);
  ASSERT_EQ(j["methods"].size(), 3u);  // "none" is added as the reference
  const auto& none = j["methods"][0];
  const auto& jumps = j["methods"][1];
  EXPECT_EQ(none["method"], "none");
  // Locked: the residual is the band's half width (within the e^-5 decay of the level runs).
  EXPECT_NEAR(none["residual_half_width_deg_per_h"].get<double>(), j["band_half_width_design_deg_per_h"].get<double>(),
              0.01 * j["band_half_width_design_deg_per_h"].get<double>());
  EXPECT_EQ(none["band_ratio"].get<double>(), 1.0);
  EXPECT_EQ(jumps["method"], "phase-jumps");
  EXPECT_DOUBLE_EQ(jumps["parameters"]["jump_interval_s"].get<double>(), 1e-3);
  for (const char* f : {"residual_half_width_deg_per_h", "band_ratio", "adev_1s_deg_per_h", "arw_deg_per_sqrt_h",
                        "added_arw_deg_per_sqrt_h", "arw_theory_deg_per_sqrt_h", "scale_factor_error_max_ppm",
                        "settling_time_s", "in_band_gain_theory", "in_band", "outside_band", "gyro_time_s"}) {
    EXPECT_TRUE(jumps.contains(f)) << f;
  }
  // x = k T_j / tau = 0.093: the in-band gain (1 - e^-x) / x = 0.955 shrinks the band to about h x / 2.
  EXPECT_GT(jumps["band_ratio"].get<double>(), 10.0);
  EXPECT_EQ(j["methods"][2]["measured"], false);
  EXPECT_NE(j["methods"][2]["reason"].get<std::string>().find("--engine sample"), std::string::npos);
}

TEST_F(SuppressionCli, BadArgumentsExitTwo) {
  std::string out;
  EXPECT_EQ(run("suppression " + gyro_ + " --methods shaking", &out), 2);
  EXPECT_EQ(run("suppression " + gyro_ + " --noise-duration 1", &out), 2);
  EXPECT_EQ(run("suppression " + gyro_ + " --dither-amplitude 7", &out), 2);
  EXPECT_EQ(run("suppression " + gyro_ + " --jump-interval 1us --methods phase-jumps", &out), 2);
  EXPECT_EQ(run("suppression " + (dir_ / "missing.toml").string(), &out), 2);
}

}  // namespace
