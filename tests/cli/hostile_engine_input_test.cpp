// Hostile inputs to the engines and the sweep analysis, end to end (issue 11, findings 1-3): each once crashed,
// overflowed or hung. Now an input beyond the loop's physics is refused with one line and exit 2 before any long
// run, and a log the sweep model cannot follow ends in bounded time with a result (exit 0) or a refusal (exit 2).
//
// The physics of the bounds (loop/drive_block.hpp, config/derived.hpp):
//  - white phase noise sigma_w = N K_s / sqrt(tau) per transit time above pi/8 leaves the interferometer's
//    unambiguous (-pi, pi) too often: the paper's gyro (K_s = 3.570 s, tau = 10.77 us) allows N <= 0.118
//    deg/sqrt(h), so N = 8 (sigma_w = 2.5 rad) is refused;
//  - the whole Sagnac phase (true + earth + injected rate) must stay within pi - max|e| - 8 sigma_w: about
//    +-50.4 deg/s on the paper's gyro, so an injected sweep of +-1e6 deg/h (+-278 deg/s) is refused.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using foglab::test::CliRun;
using foglab::test::slurp_file;

class HostileEngineInput : public foglab::test::CliFixture {
 protected:
  HostileEngineInput() : CliFixture("hostile_engine") {}
  // The paper's gyro with `edit` applied: pairs of (text to find, replacement).
  std::string gyro(const std::string& name, std::initializer_list<std::pair<std::string, std::string>> edits) {
    std::string text = slurp_file(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
    for (const auto& [from, to] : edits) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    }
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  // Runs the CLI and returns the run with its wall time in seconds.
  CliRun timed(const std::string& args, double* seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    CliRun r = foglab::test::run_cli(args, dir_);
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  static int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
};

// sigma_w of the paper's gyro at N deg/sqrt(h): N / 3437.75 * K_s / sqrt(tau).
double paper_sigma_w(double arw) { return arw / 3437.746771 * 3.5701 / std::sqrt(10.7725e-6); }

TEST_F(HostileEngineInput, NoiseBeyondTheUnambiguousRangeIsRefusedNamingTheKey) {
  EXPECT_GT(paper_sigma_w(8.0), 3.14159 / 8.0);
  const std::string g = gyro("noisy.toml", {{"arw_deg_per_sqrt_h = 0.0", "arw_deg_per_sqrt_h = 8"}});
  for (const std::string& cmd : {"simulate " + g + " --duration 1 --rate 0.2", "deadband " + g, "info " + g}) {
    double s = 0.0;
    const CliRun r = timed(cmd, &s);
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("noise.arw_deg_per_sqrt_h"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("noisy.toml:"), std::string::npos) << r.err;
    EXPECT_LT(s, 5.0);
  }
}

// Just inside the bound (sigma_w = pi/8.5) the loop runs on every architecture, its rate register never overflows
// (the sanitizer build checks), and white noise leaves the mean unbiased: over 2 s at 100 Hz the output mean is the
// input within 5 standard errors of the ARW, N / sqrt(T) (the rate read well outside the band).
TEST_F(HostileEngineInput, NoiseAtTheBoundRunsOnEveryArchitecture) {
  const double arw = 3.14159265 / 8.5 / paper_sigma_w(1.0);
  for (const std::string& arch : {std::string("bipolar"), std::string("centered"), std::string("wrap")}) {
    const std::string g = gyro(arch + ".toml", {{"arw_deg_per_sqrt_h = 0.0", "arw_deg_per_sqrt_h = " + std::to_string(arw)},
                                                {"ramp_reset = \"bipolar\"", "ramp_reset = \"" + arch + "\""}});
    const CliRun r = foglab::test::run_cli("simulate " + g + " --duration 2 --rate 100 --json", dir_);
    ASSERT_EQ(r.status, 0) << arch << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const double se = arw * 60.0 / std::sqrt(2.0);  // deg/h: N [deg/sqrt(h)] * 60 / sqrt(T [s])
    EXPECT_NEAR(j["mean_rate_deg_per_h"].get<double>(), 100.0, 5.0 * se) << arch;
  }
}

TEST_F(HostileEngineInput, InjectedSweepBeyondTheRangeIsRefusedBeforeRunning) {
  const std::string g = std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml";
  for (const char* range : {"--from -1e6 --to 1e6", "--from 1e308 --to -1e308", "--from 0 --to 60deg/s"}) {
    double s = 0.0;
    const CliRun r = timed("deadband " + g + " --method injected " + std::string(range), &s);
    EXPECT_EQ(r.status, 2) << range << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_TRUE(r.err.find("--from") != std::string::npos || r.err.find("--to") != std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unambiguous range"), std::string::npos) << r.err;
    EXPECT_LT(s, 5.0) << range;
  }
}

// The documented extreme of the adder's mismatch (0.5: the injector's LSB 1.5 of the loop's) once ended in exit 1 on a
// non-finite sd. The injector's 2 pi wraps then kick the loop by pi, so the fit may well fail: what must hold is an
// answer with finite numbers, the fit's failure said in the JSON.
TEST_F(HostileEngineInput, AdderMismatchAtItsBoundGivesFiniteNumbers) {
  const std::string g = gyro("mismatch.toml", {{"\nk = 1.6e-7", "\nk = 1e-4"},
                                               {"output_rate_hz = 100.0", "output_rate_hz = 1000.0"},
                                               {"axis_elevation_deg = 0.0", "axis_elevation_deg = 0.0\n\n[injector]\n"
                                                                            "adder_mismatch = 0.5"}});
  const CliRun r = foglab::test::run_cli("deadband " + g + " --from -110 --to 110 --sweep-rate 11 --json", dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(std::isfinite(j["half_width_deg_per_h"].get<double>()));
  EXPECT_TRUE(j["fit"]["ok"].is_boolean());
}

// A fast gyro (k = 1e-4: tau/k = 0.11 s, band +-36.3 deg/h) and its sweep log as `deadband --out` writes it.
class HostileLog : public HostileEngineInput {
 protected:
  void SetUp() override {
    HostileEngineInput::SetUp();
    gyro_ = gyro("fast.toml", {{"\nk = 1.6e-7", "\nk = 1e-4"}, {"output_rate_hz = 100.0", "output_rate_hz = 1000.0"}});
  }
  // Writes a CSV log with the columns time_s, rate_deg_per_h, applied_deg_per_h of `rows` samples at 1 kHz.
  std::string write_log(const std::string& name, int rows, const std::function<double(double)>& applied,
                        const std::function<double(double, int)>& rate) {
    const std::string p = (dir_ / name).string();
    std::ofstream out(p);
    out << "time_s,rate_deg_per_h,applied_deg_per_h\n";
    out.precision(17);
    for (int i = 0; i < rows; ++i) {
      const double t = 1e-3 * i;
      out << t << ',' << rate(t, i) << ',' << applied(t) << '\n';
    }
    return p;
  }
  std::string gyro_;
};

// A sweep log without its `resets` column, analysed with --gyro: the procedures' reading needs the resets, so the
// log-only fit answers (it once bound a reference to a missing column).
TEST_F(HostileLog, SweepWithoutResetsColumnAnalyses) {
  const std::string sweep = (dir_ / "sweep.csv").string();
  ASSERT_EQ(foglab::test::run_cli("deadband " + gyro_ + " --from -110 --to 110 --sweep-rate 11 --out " + sweep, dir_).status, 0);
  std::ifstream in(sweep);
  std::ofstream out(dir_ / "no_resets.csv");
  std::string line;
  std::getline(in, line);
  const std::string header = line;
  // Keep the columns before `resets` (the last one).
  const auto cut = header.rfind(',');
  ASSERT_EQ(header.substr(cut + 1), "resets");
  out << header.substr(0, cut) << '\n';
  while (std::getline(in, line)) out << line.substr(0, line.rfind(',')) << '\n';
  out.close();
  double s = 0.0;
  const CliRun r = timed("analyze " + (dir_ / "no_resets.csv").string() + " --gyro " + gyro_ + " --json", &s);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // The band is +-36.3 deg/h; the log-only fit reads it within 10 %.
  ASSERT_TRUE(j["half_width_deg_per_h"].is_number()) << r.out.substr(0, 400);
  EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), 36.3, 3.6);
  EXPECT_LT(s, 60.0);
}

// Logs that are no sweep through a band: each once ran for minutes or hung (a constant applied rate: 184 s then exit
// 1; pure noise: hung in the model's integration; one sample with a flipped exponent: hung). A log whose applied rate
// does not vary is no sweep and is refused (exit 2, naming the file); the others end within seconds with an answer
// (exit 0, finite numbers) or a refusal (exit 2), never exit 1.
TEST_F(HostileLog, NonSweepsEndInBoundedTime) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::string constant = write_log("constant.csv", 20000, [](double) { return 50.0; },
                                         [&](double, int) { return 50.0 + 0.01 * noise(rng); });
  const std::string static_noise = write_log("static_noise.csv", 20000, [](double) { return 0.0; },
                                             [&](double, int) { return noise(rng); });
  for (const std::string& log : {constant, static_noise}) {
    double s = 0.0;
    const CliRun r = timed("analyze " + log + " --json", &s);
    EXPECT_EQ(r.status, 2) << log << ": " << r.err;
    EXPECT_NE(r.err.find("applied rate is constant"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(log), std::string::npos) << r.err;
    EXPECT_LT(s, 5.0);
  }
  const std::string swept_noise = write_log("swept_noise.csv", 20000, [](double t) { return -110.0 + 11.0 * t; },
                                            [&](double, int) { return noise(rng); });
  const std::string flipped = write_log("flipped.csv", 60000, [](double t) { return -110.0 + 11.0 * t; },
                                        [](double t, int i) {
                                          const double a = -110.0 + 11.0 * t;
                                          const double v = std::abs(a) < 36.3 ? 0.0 : a;
                                          return i == 31234 ? v * 1e12 : v;  // one sample with a flipped exponent
                                        });
  for (const std::string& log : {swept_noise, flipped}) {
    for (const std::string& extra : {std::string(), " --gyro " + gyro_}) {
      double s = 0.0;
      const CliRun r = timed("analyze " + log + extra + " --json", &s);
      EXPECT_TRUE(r.status == 0 || r.status == 2) << log << extra << ": " << r.status << " " << r.err;
      EXPECT_LT(s, 30.0) << log << extra;
      if (r.status == 0) {
        EXPECT_TRUE(nlohmann::json::accept(r.out)) << log;
        EXPECT_EQ(r.out.find("nan"), std::string::npos);
      }
    }
  }
}

}  // namespace
