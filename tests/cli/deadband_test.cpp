// `foglab deadband` end to end: SPEC fields for both methods and both strategies, bad arguments.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
namespace test = foglab::test;

std::string slurp(const fs::path& p) { return test::slurp_file(p); }

class DeadbandCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("foglab_deadband_");
    // The paper's gyro with k = 1e-4: tau/k = 0.11 s, a band of +-36.3 deg/h.
    std::string text = slurp(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
    text.replace(text.find("\nk = 1.6e-7"), 11, "\nk = 1e-4");
    text.replace(text.find("output_rate_hz = 100.0"), 22, "output_rate_hz = 4000.0");
    gyro_ = (dir_ / "fast.toml").string();
    std::ofstream(gyro_) << text;
  }
  void TearDown() override { fs::remove_all(dir_); }
  int run(const std::string& args, std::string* out) {
    const std::string o = (dir_ / "out").string();
    const int raw = std::system((std::string(FOGLAB_CLI) + " " + args + " >" + o + " 2>/dev/null </dev/null").c_str());
    *out = slurp(o);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  fs::path dir_;
  std::string gyro_;
};

TEST_F(DeadbandCli, SpecFieldsOfEachMethodAndStrategy) {
  std::string out;
  ASSERT_EQ(run("deadband " + gyro_ + " --method injected --sweep-rate 30 --json --no-points", &out), 0);
  auto j = nlohmann::json::parse(out);
  for (const char* f : {"method", "lower_deg_per_h", "upper_deg_per_h", "half_width_deg_per_h", "center_deg_per_h",
                        "k_estimate", "gyro_time_s"}) {
    EXPECT_TRUE(j.contains(f)) << f;
  }
  EXPECT_EQ(j["method"], "injected");
  EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), 36.306, 0.36);
  // The earth gives a turntable +-11.5 deg/h here, less than this band: the turntable cannot measure it, and says so
  // (once it answered with the earth rate as the half width).
  EXPECT_EQ(run("deadband " + gyro_ + " --method turntable --table-rate 10 --span 180 --json --no-points", &out), 2);
  EXPECT_TRUE(out.empty()) << out;
  ASSERT_EQ(run("deadband " + gyro_ + " --strategy adaptive --json", &out), 0);
  j = nlohmann::json::parse(out);
  EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), 36.306, 0.73);
  EXPECT_LT(10.0 * j["gyro_time_s"].get<double>(), j["linear_sweep_gyro_time_s"].get<double>());
}

TEST_F(DeadbandCli, WritesTheTraceAtomically) {
  std::string out;
  const std::string csv = (dir_ / "sweep.csv").string();
  ASSERT_EQ(run("deadband " + gyro_ + " --sweep-rate 60 --out " + csv, &out), 0);
  const std::string text = slurp(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "time_s,rate_deg_per_h,applied_deg_per_h,injected_deg_per_h,ramp_phase_rad,resets");
}

TEST_F(DeadbandCli, AnalyzeWithTheGyroGivesBackTheSimulatedBand) {
  // A self-test trace analysed as a log: analyze runs the procedures' own windowed fit (on the log's stand-in gyro;
  // --gyro adds k = tau/T) and returns the closed-form band +-36.306 deg/h (tolerance as in tests/procedures: 2 k / K
  // of the half width plus a block), and deadband's own zero-output reading of the same record.
  std::string out;
  const std::string csv = (dir_ / "sweep.csv").string();
  ASSERT_EQ(run("deadband " + gyro_ + " --sweep-rate 28 --out " + csv + " --json --no-points", &out), 0);
  const auto db = nlohmann::json::parse(out);
  ASSERT_EQ(run("analyze " + csv + " --gyro " + gyro_ + " --json", &out), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["method"], "fit");
  EXPECT_EQ(j["zero_output_interval"]["lower_deg_per_h"].get<double>(), db["zero_output"]["lower_deg_per_h"].get<double>());
  EXPECT_EQ(j["zero_output_interval"]["upper_deg_per_h"].get<double>(), db["zero_output"]["upper_deg_per_h"].get<double>());
  const double tol = 2.0 * 1e-4 / 0.25 * 36.306 + 28.0 * 6.5 / 3000.0;
  EXPECT_NEAR(j["lower_deg_per_h"].get<double>(), -36.306, tol);
  EXPECT_NEAR(j["upper_deg_per_h"].get<double>(), 36.306, tol);
  EXPECT_NEAR(j["k_estimate"].get<double>(), 1e-4, 1e-6);
}

// k < 0 end to end (loop/lock_theory.hpp): on a wrap ramp the band is [0, 2 pi m / K_s] = [0, 36.306] deg/h here, read
// by deadband's fit with k's sign and no k from a plateau (there is none), and by analyze from the trace alone (the
// sign from the resets' jumps, the ramp read as wrap). Tolerances as tests/procedures/negative_k_deadband_test.cpp:
// the exit (upper) edge 2 m / K of the half width plus a block's sweep, the entry edge four times that; analyze's
// beside 4 of its sds. On a bipolar ramp a k < 0 loop never locks: no band, exit 0, no NaN.
TEST_F(DeadbandCli, NegativeKEndToEnd) {
  std::string text = slurp(gyro_);
  text.replace(text.find("\nk = 1e-4"), 9, "\nk = -1e-4");
  const std::string bipolar = (dir_ / "negative_bipolar.toml").string();
  std::ofstream(bipolar) << text;
  text.replace(text.find("ramp_reset = \"bipolar\""), 22, "ramp_reset = \"wrap\"");
  const std::string wrap = (dir_ / "negative_wrap.toml").string();
  std::ofstream(wrap) << text;
  std::string out;
  const std::string csv = (dir_ / "negative.csv").string();
  ASSERT_EQ(run("deadband " + wrap + " --sweep-rate 28 --out " + csv + " --json --no-points", &out), 0);
  auto j = nlohmann::json::parse(out);
  const double h = 0.5 * 36.306;
  const double duration = 5.0 * h / 28.0;
  const double exit_tol = 2.0 * 1e-4 / 0.25 * h + 28.0 * std::max(2.5e-4, duration / 3000.0);
  EXPECT_EQ(j["half_width_source"], "fit");
  EXPECT_NEAR(j["lower_deg_per_h"].get<double>(), 0.0, 4.0 * exit_tol);
  EXPECT_NEAR(j["upper_deg_per_h"].get<double>(), 36.306, exit_tol);
  EXPECT_LT(j["k_estimate"].get<double>(), 0.0);
  EXPECT_TRUE(j["zero_output"]["k_plateau"].is_null());
  ASSERT_EQ(run("analyze " + csv + " --json", &out), 0);
  j = nlohmann::json::parse(out);
  EXPECT_EQ(j["k_sign"], -1);
  EXPECT_EQ(j["ramp_reset"], "wrap");
  EXPECT_EQ(j["method"], "fit");
  EXPECT_NEAR(j["lower_deg_per_h"].get<double>(), 0.0, 4.0 * j["lower_sd_deg_per_h"].get<double>() + 4.0 * exit_tol);
  EXPECT_NEAR(j["upper_deg_per_h"].get<double>(), 36.306, 4.0 * j["upper_sd_deg_per_h"].get<double>() + exit_tol);
  ASSERT_EQ(run("analyze " + csv + " --gyro " + wrap + " --json", &out), 0);
  j = nlohmann::json::parse(out);
  EXPECT_NEAR(j["k_estimate"].get<double>(), -1e-4, 4.0 * j["k_sd"].get<double>() + 4.0 * exit_tol / (2.0 * h) * 1e-4);
  EXPECT_FALSE(j["zero_output_interval"].contains("k_from_plateau"));
  ASSERT_EQ(run("deadband " + bipolar + " --sweep-rate 28 --json --no-points", &out), 0);
  j = nlohmann::json::parse(out);
  EXPECT_FALSE(j["found"].get<bool>());
  EXPECT_EQ(j["half_width_source"], "none");
}

TEST_F(DeadbandCli, BadArgumentsExitTwo) {
  std::string out;
  EXPECT_EQ(run("deadband " + gyro_ + " --method turntable --strategy adaptive --json", &out), 2);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(run("deadband " + gyro_ + " --from 1", &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --from 1 --to 1", &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --sweep-rate -3", &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --method spin", &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --method turntable --table-rate 0", &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --method turntable --tilt 95", &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --out " + (dir_ / "x.txt").string(), &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --method turntable --strategy firmware", &out), 2);
  EXPECT_EQ(run("deadband " + gyro_ + " --strategy bios", &out), 2);
  // The paper's gyro without noise on the sample engine: its 14-bit ADC's 3.5 deg/h dead zone hides the band.
  EXPECT_EQ(run("deadband " + std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml --strategy firmware", &out), 2);
}

TEST_F(DeadbandCli, FirmwareStrategyReportsBesideTheClosedForm) {
  // The self-test firmware in the loop of the sample engine (its default for this strategy): the k = 1e-4 gyro's
  // band +-36.3 deg/h, read within 2 % of the half width plus the 14-bit ADC's dead zone (3.5 deg/h).
  std::string out;
  ASSERT_EQ(run("deadband " + gyro_ + " --strategy firmware --json", &out), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["strategy"], "firmware");
  EXPECT_EQ(j["engine"], "sample");
  EXPECT_EQ(j["state"], "done");
  const double truth = j["theory_upper_deg_per_h"].get<double>();
  EXPECT_NEAR(truth, 36.306, 0.01);
  EXPECT_NEAR(j["upper_deg_per_h"].get<double>(), truth, 0.02 * truth + 3.53);
  EXPECT_NEAR(j["lower_deg_per_h"].get<double>(), -truth, 0.02 * truth + 3.53);
  for (const char* f : {"lower_uncertainty_deg_per_h", "time_constant_s", "quality_text", "gyro_time_s",
                        "lower_error_percent_of_half_width", "firmware_state_bytes"}) {
    EXPECT_TRUE(j.contains(f)) << f;
  }
  ASSERT_EQ(run("deadband " + gyro_ + " --strategy firmware --engine phase", &out), 0);
  EXPECT_NE(out.find("closed form upper edge"), std::string::npos);
}

}  // namespace
