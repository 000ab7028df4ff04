// `foglab board` end to end: the JSON fields of issue 6, the matrix recovered, exit codes and one-line errors.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/run_cli.hpp"
#include "../support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using foglab::test::CliRun;

class BoardCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = foglab::test::make_temp_dir("foglab_board_cli_");
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliRun run(const std::string& args) { return foglab::test::run_cli(args, dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  // A fast board: the example's geometry with k scaled up 100 times (tau / k of about a second).
  std::string fast_board() {
    const char* axes[] = {"2200", "1800", "1400"};
    const char* names[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      write(std::string(names[i]) + ".toml",
            std::string("[optics]\ncoil_length_m = ") + axes[i] +
                "\ncoil_diameter_m = 0.12\nwavelength_nm = 1550\n[crosstalk]\nmodel = \"none\"\n");
    }
    return write("BOARD.toml",
                 "axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\n"
                 "matrix_k = [[1.6e-5, 5e-6, -3e-6], [4e-6, 2e-5, 2e-6], [6e-6, -4e-6, 1.2e-5]]\n");
  }
  void expect_bad_input(const std::string& args, const std::string& fragment) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  }
  static std::string example() { return std::string(FOGLAB_SOURCE_DIR) + "/examples/board/BOARD.toml"; }
  fs::path dir_;
};

TEST_F(BoardCli, OpenLoopJsonRecoversTheExamplesMatrix) {
  const CliRun r = run("board " + example() + " --procedure open-loop --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // exactly one JSON object, nothing else
  ASSERT_TRUE(j.is_object());
  const auto& conf = j["k_matrix_configured"];
  const auto& est = j["k_matrix_estimate"];
  ASSERT_EQ(conf.size(), 3u);
  ASSERT_EQ(est.size(), 3u);
  EXPECT_DOUBLE_EQ(conf[0][1].get<double>(), 5e-8);
  EXPECT_DOUBLE_EQ(conf[2][1].get<double>(), -4e-8);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(est[i].size(), 3u);
    for (int k = 0; k < 3; ++k) {
      // The criterion, 10% of each term; noise-free the open loop is exact but for register rounding.
      const double c = conf[i][k].get<double>();
      EXPECT_NEAR(est[i][k].get<double>(), c, 0.1 * std::abs(c)) << i << k;
    }
  }
  EXPECT_EQ(j["method"], "open-loop");
  ASSERT_EQ(j["axes"].size(), 3u);
  // Axis 0 is the paper's gyro: +-0.0581 deg/h from its self term alone.
  EXPECT_NEAR(j["axes"][0]["dead_band_theory_deg_per_h"][1].get<double>(), 0.0581, 1e-4);
  EXPECT_TRUE(j["axes"][0]["dead_band_measured_deg_per_h"].is_null());
  EXPECT_GT(j["gyro_time_s"].get<double>(), 0.0);
}

TEST_F(BoardCli, PapersProcedureReportsTheTargetsBandAndTheShiftRange) {
  // Self half-width 2 pi 1.6e-5 / K_s = 5.81 deg/h; sweep +-14.5 deg/h in 200 s.
  const CliRun r = run("board " + fast_board() +
                       " --procedure both --target 0 --injector 1 --from -14.5 --to 14.5 --sweep-rate 0.145 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["inter_axis"].size(), 1u);
  const auto& x = j["inter_axis"][0];
  EXPECT_EQ(x["target"], 0);
  EXPECT_EQ(x["injector"], 1);
  // The band is the self term's to within pi k_01 / K_s = 0.91 deg/h (procedures/board_procedure.hpp), plus 1%.
  EXPECT_NEAR(x["half_width_deg_per_h"].get<double>(), 5.81, 0.91 + 0.06);
  EXPECT_NEAR(x["shift_range_theory_deg_per_h"][0].get<double>(), -1.82, 0.01);
  // Each edge within its closed-form range, to the fit's 1% of the half-width.
  for (const char* edge : {"lower", "upper"}) {
    const double e = x[std::string(edge) + "_deg_per_h"].get<double>();
    const auto& range = x[std::string(edge) + "_edge_theory_range_deg_per_h"];
    EXPECT_GE(e, range[0].get<double>() - 0.06) << edge;
    EXPECT_LE(e, range[1].get<double>() + 0.06) << edge;
  }
  const auto& band = j["axes"][0]["dead_band_measured_deg_per_h"];
  ASSERT_TRUE(band.is_array());
  EXPECT_LT(band[0].get<double>(), 0.0);
  EXPECT_GT(band[1].get<double>(), 0.0);
  EXPECT_EQ(j["axes"][0]["dead_band_measured_by_injector"], 1);
  EXPECT_EQ(j["method"], "open-loop");
  EXPECT_GT(j["gyro_time_s"].get<double>(), 200.0);
}

TEST_F(BoardCli, OpenLoopMeasuresAPairTablesCurve) {
  fast_board();
  // A triangle: 1e-6 at 0, -1e-6 at pi, periodic, interpolated linearly; axis 0's error from axis 1's DAC.
  write("xy.csv", "ramp_phase_rad,error_rad\n0,1e-6\n3.141592653589793,-1e-6\n");
  const std::string board = write("T.toml",
                                  "axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\n"
                                  "matrix_k = [[1.6e-5, 0, 0], [0, 2e-5, 0], [0, 0, 1.2e-5]]\n"
                                  "[[crosstalk.pair]]\naxis = 0\ndac = 1\ntable = \"xy.csv\"\n");
  const CliRun r = run("board " + board + " --procedure open-loop --levels 17 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["pair_tables"].size(), 1u);
  EXPECT_EQ(j["pair_tables"][0]["dac"], 1);
  const auto& levels = j["open_loop"]["level_rad"][1];
  const auto& errors = j["open_loop"]["error_rad"][1][0];  // DAC 1 frozen, axis 0's error
  ASSERT_EQ(levels.size(), 17u);
  for (std::size_t l = 0; l < levels.size(); ++l) {
    double x = std::fmod(levels[l].get<double>(), 2.0 * M_PI);
    if (x < 0.0) x += 2.0 * M_PI;
    const double expected = x < M_PI ? 1e-6 - 2e-6 * x / M_PI : -1e-6 + 2e-6 * (x - M_PI) / M_PI;
    EXPECT_NEAR(errors[l].get<double>(), expected, 1e-12) << l;  // noise-free: register rounding only
  }
}

TEST_F(BoardCli, TextOutputPrintsBothMatrices) {
  const CliRun r = run("board " + example() + " --procedure open-loop");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("k configured"), std::string::npos);
  EXPECT_NE(r.out.find("k estimated, open loop"), std::string::npos);
}

TEST_F(BoardCli, BadInputIsExitTwoWithOneLine) {
  expect_bad_input("board " + (dir_ / "missing.toml").string() + " --json", "cannot open the board file");
  const std::string board = fast_board();
  write("bad.toml", "axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1, 2], [3, 4]]\n");
  expect_bad_input("board " + (dir_ / "bad.toml").string() + " --json", "bad.toml:3: crosstalk.matrix_k");
  expect_bad_input("board " + board + " --target 0 --json", "--target and --injector go together");
  expect_bad_input("board " + board + " --target 1 --injector 1 --json", "two different axes");
  expect_bad_input("board " + board + " --target 3 --injector 1 --json", "--target: must be a whole number in [0, 2]");
  expect_bad_input("board " + board + " --procedure sideways --json", "--procedure");
  expect_bad_input("board " + board + " --procedure open-loop --levels 1 --json", "--levels");
  expect_bad_input("board " + board + " --procedure open-loop --level-time -1 --json", "--level-time");
  expect_bad_input("board " + board + " --target 0 --injector 1 --sweep-rate 0 --json", "--sweep-rate");
  expect_bad_input("board " + board + " --procedure open-loop --target 0 --injector 1 --json",
                   "only with the paper's procedure");
}

}  // namespace
