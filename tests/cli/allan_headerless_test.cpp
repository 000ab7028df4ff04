// `foglab allan daq.txt` on a headerless two-column file (a DAQ's time, rate): column 0 is taken as the time, and
// stderr says so; a column 0 that is not increasing time is one line that says what was assumed; three unnamed
// columns ask for --rate-col and suggest --time-col 0.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "cli_fixture.hpp"

namespace {

using foglab::test::run_cli;

class AllanHeaderless : public foglab::test::CliFixture {
 protected:
  AllanHeaderless() : CliFixture("allan_headerless") {}
  // n rows of t = i / rate_hz and a rate alternating around 0.1 deg/h (`columns` of them after the time).
  std::string write_log(const std::string& name, int n, bool increasing, int rates = 1) {
    std::ofstream out(dir_ / name);
    for (int i = 0; i < n; ++i) {
      const double t = increasing ? i * 0.01 : (i % 7) * 0.01;
      out << t;
      for (int c = 0; c < rates; ++c) out << ' ' << 0.1 + ((i * 7919) % 13 - 6) * 0.01;
      out << '\n';
    }
    return (dir_ / name).string();
  }
};

TEST_F(AllanHeaderless, AMonotonicFirstColumnIsTheTime) {
  const std::string log = write_log("daq.txt", 4000, true);
  const std::string assumed = "assumed column 0 is the time in s and column 1 the rate";
  const foglab::test::CliRun text = run_cli("allan " + log, dir_);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.err.find("foglab allan: warning: " + assumed), std::string::npos) << text.err;
  // With --json, stdout is the object alone: the assumption is among its warnings.
  const foglab::test::CliRun r = run_cli("allan " + log + " --json", dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["warnings"][0].get<std::string>().rfind(assumed, 0), 0u) << j["warnings"];
  EXPECT_NEAR(j["tau_s"][0].get<double>(), 0.01, 1e-9);  // tau0 from the time column's mean interval
}

TEST_F(AllanHeaderless, ANonMonotonicFirstColumnSaysWhatWasAssumed) {
  const std::string log = write_log("daq.txt", 400, false);
  foglab::test::expect_one_line_error("allan " + log, dir_,
                                      {"column 0 taken as time: give --rate-col and --rate-hz if it is not"});
}

TEST_F(AllanHeaderless, ThreeUnnamedColumnsSuggestATimeColumn) {
  const std::string log = write_log("daq3.txt", 400, true, 2);
  foglab::test::expect_one_line_error("allan " + log, dir_, {"--rate-col: which column holds the rate?",
                                                              "--time-col 0"});
}

}  // namespace
