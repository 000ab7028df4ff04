// `foglab inject` end to end: SPEC fields, achieved rate within Omega_LSB / n, formats, bad arguments.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

std::string run(const std::string& args, int* status) {
  const foglab::test::TempDir dir("foglab_inject_");
  const fs::path out = dir.path() / "stdout";
  const std::string cmd = std::string(FOGLAB_CLI) + " " + args + " >" + out.string() + " 2>/dev/null </dev/null";
  const int raw = std::system(cmd.c_str());
  *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(out);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kGyro = std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml";
constexpr double kLsbRate = 11.0795896;  // deg/h, the paper's gyro

TEST(InjectCli, AchievedRateWithinOneLsbOverN) {
  for (const char* rate : {"0.058", "-0.058", "1.5", "30", "0.3lsb"}) {
    for (int n : {1000, 4321}) {
      int status = 0;
      const auto j = nlohmann::json::parse(
          run("inject " + kGyro + " --rate " + rate + " --taus " + std::to_string(n) + " --json", &status));
      ASSERT_EQ(status, 0) << rate;
      EXPECT_EQ(j["n"].get<int>(), n);
      const double requested = j["rate_deg_per_h"].get<double>();
      EXPECT_LT(std::abs(j["achieved_rate_deg_per_h"].get<double>() - requested), kLsbRate / n) << rate;
      // m of the n steps are q + 1 LSB: the achieved rate is (q n + m) / n LSB per tau.
      const double lsb = (j["q"].get<double>() * n + j["m"].get<double>()) / n;
      EXPECT_NEAR(lsb * kLsbRate, j["achieved_rate_deg_per_h"].get<double>(), 1e-6);
    }
  }
}

TEST(InjectCli, CsvStepsSumToTheAchievedRate) {
  int status = 0;
  const std::string csv = run("inject " + kGyro + " --rate 0.25lsb --taus 400", &status);
  ASSERT_EQ(status, 0);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "tau,step_lsb,dac_code");
  int ones = 0;
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    ones += line.find(",1,") != std::string::npos;
  }
  EXPECT_EQ(rows, 400);
  EXPECT_EQ(ones, 100);
}

TEST(InjectCli, BadArgumentsExitTwo) {
  int status = 0;
  EXPECT_TRUE(run("inject " + kGyro + " --rate 0.1 --taus 0 --json", &status).empty());
  EXPECT_EQ(status, 2);
  run("inject " + kGyro + " --rate fast --taus 10", &status);
  EXPECT_EQ(status, 2);
  run("inject " + kGyro + " --rate 20000lsb --taus 10", &status);
  EXPECT_EQ(status, 2);
  run("inject " + kGyro + " --rate 1 --taus 10 --format bin", &status);
  EXPECT_EQ(status, 2);
  run("inject " + kGyro + " --taus 10", &status);
  EXPECT_EQ(status, 2);
}

}  // namespace
