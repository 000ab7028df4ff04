// Issue 11, the command line: every option is checked where it enters, before a log is analysed or a run starts.
// A bad value gives exit 2, nothing on stdout, one line on stderr naming the option, and it does so fast (the late
// checks these replace ran 6 s to hours of simulation first, or hung, or exited 1).
#include <chrono>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace {

namespace test = foglab::test;

// Far below the 6-7 s of simulation the late checks ran first, with room for a loaded 2-core machine.
constexpr double kFastS = 3.0;

class HostileOptions : public ::testing::Test {
 protected:
  test::CliRun run(const std::string& args) { return test::run_cli(args, dir_.path()); }

  // Exit 2, stdout empty, one line on stderr containing `option`, within kFastS.
  void expect_refused(const std::string& args, const std::string& option) {
    const auto start = std::chrono::steady_clock::now();
    const test::CliRun r = run(args);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << "\n" << r.err;
    EXPECT_LT(took, kFastS) << args;
  }

  // Each {arguments, option} pair refused as expect_refused says.
  void expect_all_refused(std::initializer_list<std::pair<std::string, std::string>> cases) {
    for (const auto& [args, option] : cases) expect_refused(args, option);
  }

  // A swept log of `rows` rows: time_s, rate_deg_per_h, applied_deg_per_h.
  std::string sweep_log(int rows) {
    const std::string path = (dir_ / "sweep.csv").string();
    std::ofstream out(path);
    out << "time_s,rate_deg_per_h,applied_deg_per_h\n";
    for (int i = 0; i < rows; ++i) out << 0.01 * i << "," << 0.001 * i << "," << 0.001 * i << "\n";
    return path;
  }

  static std::string gyro() { return std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml"; }
  static std::string board() { return std::string(FOGLAB_SOURCE_DIR) + "/examples/board/BOARD.toml"; }

  test::TempDir dir_{"foglab_hostile_options"};
};

TEST_F(HostileOptions, AnalyzeLatitudeIsOnTheEarth) {
  const std::string log = sweep_log(100);
  for (const char* lat : {"1e308", "-91", "nan", "inf", "90.5"}) {
    expect_refused("analyze " + log + " --latitude " + lat, "--latitude");
  }
}

TEST_F(HostileOptions, AnalyzeBlockIsAPositiveCountThatLeavesThreeBlocks) {
  const std::string log = sweep_log(100);
  for (const char* b : {"-1", "0", "1.5", "0x10", "18446744073709551615"}) {
    expect_refused("analyze " + log + " --block " + b, "--block");
  }
  expect_refused("analyze " + log + " --block 34", "--block");  // 100 samples: 2 blocks
  EXPECT_EQ(run("analyze " + log + " --block 33 --json").status, 0);
}

TEST_F(HostileOptions, RateHzIsASampleRateNotAnyDouble) {
  const std::string log = sweep_log(100);
  for (const char* f : {"1e308", "1e-308", "0", "-5"}) {
    expect_refused("analyze " + log + " --time-col none --rate-hz " + f, "--rate-hz");
    expect_refused("allan " + log + " --time-col none --rate-hz " + f, "--rate-hz");
  }
  // The ends of the range are analysed, not refused or failed internally.
  for (const char* f : {"1e8", "1e-6"}) {
    const test::CliRun r = run("analyze " + log + " --time-col none --json --rate-hz " + std::string(f));
    EXPECT_EQ(r.status, 0) << f << "\n" << r.err;
    const test::CliRun a = run("allan " + log + " --time-col none --json --rate-hz " + std::string(f));
    EXPECT_EQ(a.status, 0) << f << "\n" << a.err;
  }
}

TEST_F(HostileOptions, AllanConfidenceStopsShortOfOne) {
  const std::string log = sweep_log(100);
  for (const char* p : {"0.9999999999999999", "1", "0", "-0.5", "nan"}) {
    expect_refused("allan " + log + " --confidence " + p, "--confidence");
  }
  const test::CliRun r = run("allan " + log + " --confidence 0.999999 --json");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(HostileOptions, BoardAxesAreZeroOneTwoAndDiffer) {
  expect_all_refused({
      {"board " + board() + " --target -1 --injector 0", "--target"},
      {"board " + board() + " --target 3 --injector 0", "--target"},
      {"board " + board() + " --target 0 --injector 7", "--injector"},
      {"board " + board() + " --target 1 --injector 1", "--target"},
      {"board " + board() + " --from 1e308 --to 0", "--from"},  // before the open-loop part of "both" runs
  });
}

TEST_F(HostileOptions, EmptyOutIsAnErrorLikeEmptyReport) {
  expect_all_refused({
      {"simulate " + gyro() + " --duration 1 --out ''", "--out"},
      {"deadband " + gyro() + " --out ''", "--out"},
      {"inject " + gyro() + " --rate 1 --taus 10 --out ''", "--out"},
      {"simulate " + gyro() + " --duration 1 --report ''", "--report"},
      {"simulate " + gyro() + " --duration 1 --out trace.txt", "--out"},
  });
}

TEST_F(HostileOptions, SeedBeyondInt64IsRefusedNotClamped) {
  for (const char* s : {"9223372036854775808", "-1", "1e3", "0x10"}) {
    expect_refused("simulate " + gyro() + " --duration 0.01 --seed " + s, "--seed");
  }
  expect_refused("board " + board() + " --seed 4611686018427387905", "--seed");  // 2^62 + 1
  const test::CliRun r = run("simulate " + gyro() + " --duration 0.01 --json --seed 9223372036854775807");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["seed"].get<std::int64_t>(), 9223372036854775807);
}

TEST_F(HostileOptions, InjectFormatFollowsTheExtension) {
  const std::string npy = (dir_ / "steps.npy").string();
  ASSERT_EQ(run("inject " + gyro() + " --rate 0.25lsb --taus 64 --out " + npy).status, 0);
  const std::string bytes = test::slurp_file(npy);
  ASSERT_GE(bytes.size(), 6u);
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_NE(bytes.find("'step_lsb', '<i8'"), std::string::npos);
  // 64 rows of three int64 after the header.
  EXPECT_EQ((bytes.size() % 64), 0u);
  EXPECT_NE(bytes.find("(                  64,)"), std::string::npos);

  const std::string hex = (dir_ / "steps.hex").string();
  ASSERT_EQ(run("inject " + gyro() + " --rate 0.25lsb --taus 8 --out " + hex).status, 0);
  EXPECT_EQ(test::slurp_file(hex).find("tau"), std::string::npos);  // codes, no csv header

  expect_refused("inject " + gyro() + " --rate 1 --taus 10 --format csv --out " + npy, "--format");
  expect_refused("inject " + gyro() + " --rate 1 --taus 10 --format npy", "--format");
  expect_refused("inject " + gyro() + " --rate 1 --taus 100000001", "--taus");
}

TEST_F(HostileOptions, DeadbandBlockIsOneOutputSampleToASixteenthOfTheSweep) {
  for (const char* b : {"1e308", "1e-9"}) expect_refused("deadband " + gyro() + " --block " + b, "--block");
}

TEST_F(HostileOptions, DeadbandRatesAreBoundedBeforeTheSweep) {
  expect_all_refused({
      {"deadband " + gyro() + " --from 1e308 --to 0", "--from"},
      {"deadband " + gyro() + " --from 0 --to 1e300", "--to"},
      {"deadband " + gyro() + " --from nan --to 0", "--from"},
      {"deadband " + gyro() + " --true-rate 1e300", "--true-rate"},
      {"deadband " + gyro() + " --sweep-rate 1e-300", "--sweep-rate"},
      {"deadband " + gyro() + " --method turntable --table-rate 1e-300", "--table-rate"},
      {"deadband " + gyro() + " --method turntable --tilt 1e308", "--tilt"},
  });
}

TEST_F(HostileOptions, SuppressionChecksEveryOptionBeforeTheFirstMethodRuns) {
  expect_refused("suppression " + gyro() + " --methods none,bogus", "--methods");
  expect_refused("suppression " + gyro() + " --methods bogus", "--methods");
  // The option is at fault, not the config file's [suppression] key.
  expect_refused("suppression " + gyro() + " --methods phase-jumps --jump-interval 1e-9", "--jump-interval");
  const test::CliRun r = run("suppression " + gyro() + " --methods phase-jumps --jump-interval 1e-9");
  EXPECT_EQ(r.err.find("jump_interval_s"), std::string::npos) << r.err;
}

TEST_F(HostileOptions, CountsAreDecimalNotOctalOrHex) {
  expect_all_refused({
      {"characterize " + gyro() + " --points 0x10", "--points"},
      {"characterize " + gyro() + " --taus 99999999999999999999", "--taus"},
      {"board " + board() + " --procedure open-loop --levels 0x10", "--levels"},
  });
}

TEST_F(HostileOptions, LongRunsNeedConsent) {
  // 1e7 s of the paper's gyro is 9.3e11 transit times: hours on any machine.
  expect_refused("simulate " + gyro() + " --duration 1e7", "--duration");
  const test::CliRun r = run("simulate " + gyro() + " --duration 1e7");
  EXPECT_NE(r.err.find("--allow-long"), std::string::npos) << r.err;
  expect_refused("simulate " + gyro() + " --duration 1e8 --allow-long", "--duration");  // the hard cap stays
  expect_refused("characterize " + gyro() + " --points 1000000 --taus 100000000", "--taus");
  // Five methods, nine levels of 2 x 1e5 s each: 9e6 s of gyro time.
  expect_refused("suppression " + gyro() + " --settle 1e5 --dwell 1e5", "--settle");
  // 0.29 deg/h of default sweep at 1e-7 (deg/h)/s: 2.9e6 s of gyro time, under the 1e7 s cap but hours to run.
  expect_refused("deadband " + gyro() + " --sweep-rate 1e-7", "--sweep-rate");
}

}  // namespace
