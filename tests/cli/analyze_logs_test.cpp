// `foglab analyze` on the logs a DAQ writes (issue 14 section 1), generated here from the simulator's traces: the
// paper's gyro with k = 1e-5 (tau/k = 1.08 s, band +-3.63 deg/h), swept by `deadband --out`.
//  - the zero-output interval is deadband's own on the same record (the same blocks, the same reading);
//  - headerless columns, units in the header (time_s,applied_deg_per_h,output_deg_per_h; t [s], rate [dph],
//    applied [deg/s]; time [ms]) and a column of injected rate words in LSB (with --gyro for the LSB's size) hold the
//    same numbers, so they give the same reading to rounding (1e-9 relative: the text carries 17 digits);
//  - LSB without --gyro, or a unit no one knows, is one line naming the column and exit 2;
//  - a turntable run's log with the table angle instead of the applied rate gives the same band as the trace's
//    applied column (the angle's earth rate equals the engine's to 1e-10 deg/h; its resets, inferred, may move the
//    fit's window by a block: within a tenth of the sd), with --latitude or --gyro.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "support/cli_fixture.hpp"

namespace foglab {
namespace {

namespace fs = std::filesystem;

class AnalyzeLogsCli : public test::CliFixture {
 protected:
  AnalyzeLogsCli() : CliFixture("analyze_logs") {}
  void SetUp() override {
    CliFixture::SetUp();
    std::string text = test::slurp(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
    text.replace(text.find("\nk = 1.6e-7"), 11, "\nk = 1e-5");
    gyro_ = (dir_ / "k1e-5.toml").string();
    std::ofstream(gyro_) << text;
  }
  // The trace's rows (after its header) as numbers.
  std::vector<std::vector<double>> rows_of(const std::string& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
      rows.push_back(row);
    }
    return rows;
  }
  // Writes header + the chosen columns of rows, each times its factor, joined by sep.
  std::string write_log(const std::string& name, const std::string& header, const std::vector<std::size_t>& cols,
                        const std::vector<double>& factors, const std::string& sep) {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path);
    if (!header.empty()) out << header << "\n";
    char buf[64];
    for (const auto& row : rows_) {
      for (std::size_t i = 0; i < cols.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.17g", row[cols[i]] * factors[i]);
        out << (i ? sep : "") << buf;
      }
      out << "\n";
    }
    return path;
  }
  nlohmann::json analyze(const std::string& args) {
    std::string out;
    EXPECT_EQ(run("analyze " + args + " --json", &out), 0) << args;
    return nlohmann::json::parse(out);
  }
  std::string gyro_;
  std::vector<std::vector<double>> rows_;
};

constexpr const char* kSweep = " --from -11 --to 11 --sweep-rate 0.36";

TEST_F(AnalyzeLogsCli, ZeroOutputIsDeadbandsOwn) {
  const std::string csv = (dir_ / "sweep.csv").string();
  std::string out;
  ASSERT_EQ(run("deadband " + gyro_ + kSweep + " --out " + csv + " --json --no-points", &out), 0);
  const auto db = nlohmann::json::parse(out);
  const auto j = analyze(csv);
  EXPECT_DOUBLE_EQ(j["zero_output_interval"]["lower_deg_per_h"].get<double>(),
                   db["zero_output"]["lower_deg_per_h"].get<double>());
  EXPECT_DOUBLE_EQ(j["zero_output_interval"]["upper_deg_per_h"].get<double>(),
                   db["zero_output"]["upper_deg_per_h"].get<double>());
  EXPECT_DOUBLE_EQ(j["zero_output_interval"]["plateau_deg_per_h"].get<double>(),
                   db["zero_output"]["plateau_deg_per_h"].get<double>());
}

TEST_F(AnalyzeLogsCli, DaqFormatsGiveTheSameReading) {
  const std::string csv = (dir_ / "sweep.csv").string();
  std::string out;
  ASSERT_EQ(run("deadband " + gyro_ + kSweep + " --out " + csv, &out), 0);
  rows_ = rows_of(csv);  // time_s, rate, applied, injected, ramp_phase, resets
  const double lsb = derive(load_gyro_config(gyro_)).lsb_rate_deg_per_h;
  const auto ref = analyze(write_log("ref.csv", "time_s,rate_deg_per_h,applied_deg_per_h", {0, 1, 2}, {1, 1, 1}, ","));
  ASSERT_EQ(ref["method"], "fit");
  EXPECT_EQ(ref["resets"], "inferred from the output's jumps");
  const double h = ref["half_width_deg_per_h"].get<double>();
  EXPECT_NEAR(h, 3.6306, 4.0 * ref["half_width_sd_deg_per_h"].get<double>() + 0.002 * 3.6306);
  const std::vector<std::string> logs{
      write_log("headerless.txt", "", {0, 2, 1}, {1, 1, 1}, " "),
      write_log("units.csv", "time_s,applied_deg_per_h,output_deg_per_h", {0, 2, 1}, {1, 1, 1}, ","),
      write_log("brackets.csv", "t [s], rate [dph], applied [deg/s]", {0, 1, 2}, {1, 1, 1.0 / 3600.0}, ", "),
      write_log("ms.csv", "time [ms],rate_deg_per_h,applied (dph)", {0, 1, 2}, {1e3, 1, 1}, ",")};
  for (const std::string& log : logs) {
    const auto j = analyze(log);
    EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), h, 1e-9 * h) << log;
    EXPECT_NEAR(j["center_deg_per_h"].get<double>(), ref["center_deg_per_h"].get<double>(), 1e-9 * h) << log;
    EXPECT_NEAR(j["time_constant_s"].get<double>(), ref["time_constant_s"].get<double>(), 1e-6) << log;
  }
  // The injected rate as DAC words of one LSB each: the gyro config gives the LSB, and k = tau / T besides.
  const std::string words = write_log("lsb.csv", "time_s,rate_deg_per_h,injected_lsb", {0, 1, 3}, {1, 1, 1.0 / lsb}, ",");
  const auto j = analyze(words + " --gyro " + gyro_);
  EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), h, 1e-9 * h);
  EXPECT_NEAR(j["k_estimate"].get<double>(), 1e-5, 4.0 * j["k_sd"].get<double>() + 1e-8);
  const test::CliRun bad = test::run_cli("analyze " + words + " --json", dir_);
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("column 'injected_lsb' is in LSB: needs --gyro"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  const test::CliRun unit =
      test::run_cli("analyze " + write_log("odd.csv", "t [fortnight],rate,applied", {0, 1, 2}, {1, 1, 1}, ","), dir_);
  EXPECT_EQ(unit.status, 2);
  EXPECT_NE(unit.err.find("column 't [fortnight]': unknown unit 'fortnight'"), std::string::npos) << unit.err;
  EXPECT_EQ(std::count(unit.err.begin(), unit.err.end(), '\n'), 1) << unit.err;
}

TEST_F(AnalyzeLogsCli, TurntableLogByTableAngle) {
  // 1.7 deg/s sweeps the input at Omega_h W = 0.34 (deg/h)/s, a lag of a tenth of the band; 140 deg reach +-3 h.
  const std::string csv = (dir_ / "table.csv").string();
  std::string out;
  ASSERT_EQ(run("deadband " + gyro_ + " --method turntable --table-rate 1.7 --span 140 --out " + csv, &out), 0);
  const std::string head = test::slurp(csv).substr(0, test::slurp(csv).find('\n'));
  ASSERT_EQ(head, "time_s,rate_deg_per_h,applied_deg_per_h,injected_deg_per_h,ramp_phase_rad,resets,table_angle_deg");
  rows_ = rows_of(csv);
  const auto ref = analyze(csv);
  const std::string angles = write_log("angles.csv", "time_s,rate_deg_per_h,table_angle_deg", {0, 1, 6}, {1, 1, 1}, ",");
  for (const std::string& site : {std::string(" --latitude 39.98"), " --gyro " + gyro_}) {
    const auto j = analyze(angles + site);
    // The angle log has no resets column: its resets are inferred, and the fit's window can move by a block, so the
    // same reading within a tenth of its sd.
    const double sd = ref["half_width_sd_deg_per_h"].get<double>();
    EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), ref["half_width_deg_per_h"].get<double>(), 0.1 * sd) << site;
    EXPECT_NEAR(j["center_deg_per_h"].get<double>(), ref["center_deg_per_h"].get<double>(), 0.1 * sd) << site;
  }
  EXPECT_NEAR(ref["half_width_deg_per_h"].get<double>(), 3.6306,
              4.0 * ref["half_width_sd_deg_per_h"].get<double>() + 0.002 * 3.6306);
  const test::CliRun bad = test::run_cli("analyze " + angles, dir_);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("give --latitude DEG or --gyro"), std::string::npos) << bad.err;
}

TEST_F(AnalyzeLogsCli, HelpSaysWhatTheGyroAdds) {
  const test::CliRun r = test::run_cli("analyze --help", dir_);
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("adds k = tau/T and the LSB size"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("for --units lsb"), std::string::npos);
}

}  // namespace
}  // namespace foglab
