// The CLI end to end: SPEC.md fields, exit codes (0 ok, 2 bad input with one line on stderr), pure JSON on stdout.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
namespace test = foglab::test;

using RunResult = test::CliRun;

std::string slurp(const fs::path& p) { return test::slurp_file(p); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("foglab_cli_");
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& args, const std::string& program = FOGLAB_CLI) {
    return test::run_cli(args, dir_, program);
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  static std::string example() { return std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml"; }

  // Bad input: status 2, nothing on stdout, exactly one line on stderr.
  void expect_bad_input(const std::string& args, const std::string& fragment) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << args << "\n" << r.err;
  }

  fs::path dir_;
};

TEST_F(Cli, InfoJsonHasTheSpecFieldsForThePapersGyro) {
  const RunResult r = run("info " + example() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["tau_s"].get<double>(), 10.77e-6, 0.01e-6);
  EXPECT_NEAR(j["eigen_frequency_hz"].get<double>(), 46.41e3, 10.0);
  EXPECT_NEAR(j["sagnac_scale_s"].get<double>(), 3.570, 0.001);
  EXPECT_NEAR(j["lsb_rate_deg_per_h"].get<double>(), 11.08, 0.005);
  EXPECT_NEAR(j["earth_rate_horizontal_deg_per_h"].get<double>(), 11.525, 0.001);
  // Bipolar linear, k = 1.6e-7: |phi_s| < 2 pi k, i.e. +-0.0581 deg/h.
  ASSERT_TRUE(j["dead_band_theory_deg_per_h"].is_array());
  EXPECT_NEAR(j["dead_band_theory_deg_per_h"][0].get<double>(), -0.0581, 0.0001);
  EXPECT_NEAR(j["dead_band_theory_deg_per_h"][1].get<double>(), 0.0581, 0.0001);
}

TEST_F(Cli, InfoWithoutCrosstalkHasNullDeadBand) {
  const std::string cfg = write("g.toml", "[optics]\ncoil_length_m = 1000\ncoil_diameter_m = 0.1\nwavelength_nm = 1310\n");
  const RunResult r = run("info " + cfg + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["dead_band_theory_deg_per_h"].is_null());
  const RunResult text = run("info " + cfg);
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("transit time"), std::string::npos);
}

TEST_F(Cli, SimulateJsonInsideAndOutsideTheBand) {
  RunResult r = run("simulate " + example() + " --rate 0.03 --duration 300 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (const char* f : {"mean_rate_deg_per_h", "duration_s", "steps", "resets", "locked"}) {
    EXPECT_TRUE(j.contains(f)) << f;
  }
  EXPECT_TRUE(j["locked"].get<bool>());
  EXPECT_EQ(j["resets"].get<int>(), 0);
  EXPECT_NEAR(j["duration_s"].get<double>(), 300.0, 1e-5);
  r = run("simulate " + example() + " --rate 2 --duration 60 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["locked"].get<bool>());
  // Far outside the band (x = 0.029) the exact form is within 0.1% of the input; 60 s hold ~30 resets.
  EXPECT_NEAR(j["mean_rate_deg_per_h"].get<double>(), j["theory_rate_deg_per_h"].get<double>(), 0.01);
  EXPECT_GT(j["resets"].get<int>(), 25);
}

TEST_F(Cli, SimulateWritesCsvAndNpyTraces) {
  const std::string csv = (dir_ / "t.csv").string();
  RunResult r = run("simulate " + example() + " --rate 1deg/s --duration 0.1 --out " + csv + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = slurp(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')), "time_s,rate_deg_per_h,applied_deg_per_h,ramp_phase_rad,resets");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 11);  // header + 10 samples at 100 Hz
  const std::string npy = (dir_ / "t.npy").string();
  r = run("simulate " + example() + " --rate 1deg/s --duration 0.1 --out " + npy);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(npy).substr(1, 5), "NUMPY");
}

TEST_F(Cli, SameSeedSameOutputDifferentSeedDifferent) {
  const std::string cfg = write("n.toml", slurp(example()) + "");
  std::string text = slurp(example());
  text.replace(text.find("arw_deg_per_sqrt_h = 0.0"), 24, "arw_deg_per_sqrt_h = 0.01");
  const std::string noisy = write("noisy.toml", text);
  const RunResult a = run("simulate " + noisy + " --rate 1 --duration 2 --json");
  const RunResult b = run("simulate " + noisy + " --rate 1 --duration 2 --json");
  const RunResult c = run("simulate " + noisy + " --rate 1 --duration 2 --json --seed 9");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(nlohmann::json::parse(a.out)["mean_rate_deg_per_h"], nlohmann::json::parse(c.out)["mean_rate_deg_per_h"]);
}

TEST_F(Cli, BadInputExitsTwoWithOneLine) {
  const std::string bad_key = write("bad.toml", "[optics]\ncoil_length_m = 2200\ncoil_diameter_m = 0.12\n"
                                                "wavelength_nm = 1550\n[loop]\ngain = 2\n");
  expect_bad_input("info " + bad_key + " --json", "bad.toml:6: loop.gain");
  expect_bad_input("info " + (dir_ / "missing.toml").string(), "missing.toml");
  expect_bad_input("simulate " + example() + " --rate fast", "--rate");
  expect_bad_input("simulate " + example() + " --rate 1deg/min --json", "--rate");
  expect_bad_input("simulate " + example() + " --rate 100deg/s", "unambiguous range");
  expect_bad_input("simulate " + example() + " --duration -5", "--duration");
  expect_bad_input("simulate " + example() + " --duration nan", "--duration");
  expect_bad_input("characterize " + example() + " --points 1 --json", "--points");
  expect_bad_input("characterize " + example() + " --engine warp", "--engine");
  expect_bad_input("simulate " + example() + " --engine warp", "--engine");
  expect_bad_input("simulate " + example() + " --out " + (dir_ / "t.txt").string(), "unsupported extension");
  expect_bad_input("simulate " + example() + " --out " + (dir_ / "no/dir/t.csv").string(), "cannot write");
  expect_bad_input("simulate " + example() + " --bogus", "bogus");
  // `foglab` alone: status 2 and one line, after the overview on stdout (usage_messages_test.cpp).
  const RunResult bare = run("");
  EXPECT_EQ(bare.status, 2);
  EXPECT_EQ(std::count(bare.err.begin(), bare.err.end(), '\n'), 1) << bare.err;
  EXPECT_NE(bare.err.find("no command given"), std::string::npos) << bare.err;
  expect_bad_input("frobnicate", "frobnicate");
  expect_bad_input("simulate", "gyro");
}

TEST_F(Cli, SampleEngineSimulateAndCharacterizeHaveTheSpecFields) {
  // The sample engine runs the same config as the phase engine; far outside the band it reads the rate. Detector
  // noise (0.001 deg/sqrt(h): 9 ADC LSB per sample) dithers the ADC, whose dead zone LSB / (2 U0) would otherwise
  // hold the loop anywhere within 3.5 deg/h; the mean over 0.5 s then scatters by 0.085 deg/h.
  std::string text = slurp(example());
  const std::string quiet = "arw_deg_per_sqrt_h = 0.0";
  ASSERT_NE(text.find(quiet), std::string::npos);
  text.replace(text.find(quiet), quiet.size(), "arw_deg_per_sqrt_h = 0.001");
  const std::string noisy = write("noisy.toml", text);
  const RunResult s = run("simulate " + noisy + " --engine sample --rate 30 --duration 0.5 --json");
  ASSERT_EQ(s.status, 0) << s.err;
  const auto j = nlohmann::json::parse(s.out);
  for (const char* key : {"mean_rate_deg_per_h", "duration_s", "steps", "resets", "locked"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["engine"], "sample");
  EXPECT_NEAR(j["mean_rate_deg_per_h"].get<double>(), 30.0, 0.4);
  EXPECT_FALSE(j["locked"].get<bool>());
  for (const char* engine : {"phase", "sample"}) {
    const RunResult c = run("characterize " + example() + " --points 32 --engine " + std::string(engine) + " --json");
    ASSERT_EQ(c.status, 0) << c.err;
    const auto k = nlohmann::json::parse(c.out);
    EXPECT_EQ(k["ramp_phase_rad"].size(), 32u);
    EXPECT_EQ(k["error_rad"].size(), 32u);
    // k = 1.6e-7 bipolar: 2 pi k = +-0.05809 deg/h; the levels include the range's first and last codes, so the
    // extremes of e are sampled (to one LSB of the 2^16 codes, 3e-5 of the band).
    EXPECT_NEAR(k["predicted_upper_deg_per_h"].get<double>(), 0.05809, 0.0002) << engine;
    EXPECT_NEAR(k["predicted_lower_deg_per_h"].get<double>(), -0.05809, 0.0002) << engine;
  }
}

TEST_F(Cli, HelpAndVersionExitZero) {
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("simulate --help").status, 0);
  EXPECT_EQ(run("--version").status, 0);
}

// --report on each command that takes it: a folder that does not exist is bad input, found before the run.
TEST_F(Cli, ReportInAMissingFolderIsBadInput) {
  const std::string bad = " --report " + (dir_ / "no-such-folder" / "r.html").string();
  const std::string log = std::string(FOGLAB_SOURCE_DIR) + "/data/kvh1750_static.jsonl";
  expect_bad_input("deadband " + example() + bad, "--report");
  expect_bad_input("simulate " + example() + " --rate 0.2 --duration 1" + bad, "--report");
  expect_bad_input("characterize " + example() + " --engine phase" + bad, "--report");
  expect_bad_input("allan " + log + " --rate-col wx --units deg/s --rate-hz 250" + bad, "--report");
  expect_bad_input("analyze " + log + " --rate-col wx --applied-col wy --rate-hz 250" + bad, "--report");
  expect_bad_input("characterize " + example() + " --engine phase --report " + dir_.string(), "is a folder");
}

// The page stands alone: every script and style inline, nothing it could fetch (the browser tests load it).
TEST_F(Cli, ReportIsOneSelfContainedPage) {
  const std::string page = (dir_ / "e.html").string();
  const RunResult r = run("characterize " + example() + " --engine phase --points 8 --json --report " + page);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(page);
  EXPECT_NE(html.find("<script type=\"application/json\" id=\"foglab-data\">"), std::string::npos);
  EXPECT_NE(html.find("uPlot"), std::string::npos);
  for (const char* fetch : {"<script src", "<link", "@import", "<iframe", "<img"}) {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
  // The --json object is in the page as it was printed (the numbers' text: nlohmann's shortest round trip).
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NE(html.find("\"predicted_upper_deg_per_h\":" + j["predicted_upper_deg_per_h"].dump()), std::string::npos);
}

// Progress (cli/progress.hpp) shows after 2 s: a 5000 s run of the paper's gyro takes 2.5 to 3.5 s
// (1500 to 2000 gyro s/s here). With stderr not a
// terminal it says nothing unless --progress asks; on a terminal (script(1) gives one) it shows by itself.
TEST_F(Cli, ProgressOnlyOnATerminalOrWhenAsked) {
  const std::string args = "simulate " + example() + " --rate 0.2 --duration 5000";
  const RunResult silent = run(args);
  ASSERT_EQ(silent.status, 0);
  EXPECT_EQ(silent.err, "");
  const RunResult asked = run(args + " --json --progress");
  ASSERT_EQ(asked.status, 0);
  EXPECT_NE(asked.err.find("foglab simulate: 100.0 %, done in"), std::string::npos) << asked.err;
  EXPECT_NE(asked.err.find("gyro s/s"), std::string::npos) << asked.err;
  EXPECT_TRUE(nlohmann::json::accept(asked.out));  // stdout stays pure JSON
  const RunResult tty = run("-c '" + std::string(FOGLAB_CLI) + " " + args + "' /dev/null", "script -qe");
  ASSERT_EQ(tty.status, 0) << tty.err;
  EXPECT_NE(tty.out.find("foglab simulate: 100.0 %, done in"), std::string::npos) << tty.out;
}

// After the sweep, the fit of the swept loop is a phase of the same line (io/progress.hpp): a 6000 s sweep of the
// paper's gyro records for 3 s or more (at most 2000 gyro s/s here), past the 2 s delay, so the fit's first
// report draws "fitting the swept loop, iteration 0" at once however fast the fit is. --json on a terminal
// (script(1)) shows no progress at all.
TEST_F(Cli, ProgressShowsTheFitPhaseAfterTheSweep) {
  const std::string args = "deadband " + example() + " --method injected --sweep-rate 4.8e-5 --no-points";
  const RunResult asked = run(args + " --json --progress");
  ASSERT_EQ(asked.status, 0) << asked.err;
  EXPECT_NE(asked.err.find("gyro s/s"), std::string::npos) << asked.err;
  const std::size_t fit = asked.err.find("foglab deadband: fitting the swept loop, iteration 0, ");
  EXPECT_NE(fit, std::string::npos) << asked.err;
  EXPECT_LT(asked.err.find("gyro s/s"), fit) << asked.err;  // the sweep's line first, then the fit's
  EXPECT_NE(asked.err.find("foglab deadband: 100.0 %, done in", fit), std::string::npos) << asked.err;
  EXPECT_TRUE(nlohmann::json::accept(asked.out));
  const RunResult tty = run("-c '" + std::string(FOGLAB_CLI) + " " + args + " --json' /dev/null", "script -qe");
  ASSERT_EQ(tty.status, 0) << tty.out;
  EXPECT_EQ(tty.out.find("fitting"), std::string::npos) << tty.out;
  EXPECT_EQ(tty.out.find("gyro s/s"), std::string::npos) << tty.out;
  EXPECT_EQ(tty.out.find("done in"), std::string::npos) << tty.out;
}

}  // namespace
