// `foglab allan` end to end: the KVH 1750 log's ARW per axis against an independent estimate, exit codes and pure
// JSON on stdout, one line on stderr for bad input.
//
// Independent ARW: the standard deviation of non-overlapping 0.5 s means of the rate (no Allan arithmetic): for
// white rate noise Var(mean over tau) = N^2 / tau, so N_b = sd(means) sqrt(tau). 60 blocks give it a relative error
// of 1/sqrt(2 x 59) = 9%; the ADEV readout near 1 s carries 1/sqrt(2 edf) (11% at edf 42). Accept 4 combined sigma.
// (sd(rate) sqrt(dt) is no independent check here: at 4 ms the KVH rate is not white, ADEV(tau0) exceeds sd by
// 8-15%, and wy, wz are identified as white-angle-dominated at tau0.)
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_log.hpp"

namespace foglab {
namespace {

struct CliResult {
  int status = 0;
  std::string out;
  std::string err;
};

CliResult run_cli(const std::string& args) {
  testing::TempDir d;
  const std::string err_path = d.path("stderr");
  const std::string cmd = std::string(FOGLAB_CLI) + " " + args + " 2>" + err_path;
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_path);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

const std::string kKvh = FOGLAB_SOURCE_DIR "/data/kvh1750_static.jsonl";

// Block-mean ARW in deg/sqrt(h) for a column of the KVH log (deg/s), tau0 from the stamps.
double block_mean_arw(const std::string& column, double block_s) {
  std::ifstream in(kKvh);
  std::string line;
  std::vector<double> t, w;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    t.push_back(j["stamp"].get<double>());
    w.push_back(j[column].get<double>() * 3600.0);  // deg/h
  }
  const double tau0 = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  const auto m = static_cast<std::size_t>(std::llround(block_s / tau0));
  std::vector<double> means;
  for (std::size_t i = 0; i + m <= w.size(); i += m) {
    double s = 0.0;
    for (std::size_t k = i; k < i + m; ++k) s += w[k];
    means.push_back(s / static_cast<double>(m));
  }
  double mean = 0.0;
  for (double v : means) mean += v;
  mean /= static_cast<double>(means.size());
  double var = 0.0;
  for (double v : means) var += (v - mean) * (v - mean);
  var /= static_cast<double>(means.size() - 1);
  return std::sqrt(var * static_cast<double>(m) * tau0) / 60.0;  // deg/h sqrt(s) -> deg/sqrt(h)
}

TEST(AllanCli, KvhArwPerAxisAgreesWithBlockMeans) {
  const CliResult r = run_cli("allan " + kKvh + " --time-col stamp --rate-col wx,wy,wz --units deg/s --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout is exactly one JSON object
  ASSERT_EQ(j["axes"].size(), 3u);
  EXPECT_EQ(j["timestamps"]["gaps"], 0);
  EXPECT_FALSE(j["warnings"].empty());  // the host stamps are jittered
  for (const auto& a : j["axes"]) {
    const std::string col = a["column"];
    const auto& read = a["readouts"]["arw_deg_per_sqrt_h"];
    ASSERT_FALSE(read.is_null()) << col;
    const double n = read["value"];
    const double rel_adev = (read["upper"].get<double>() - read["lower"].get<double>()) / (2.0 * n);  // ~1 sigma
    const double blocks = 30.0 / 0.5;
    const double rel_block = 1.0 / std::sqrt(2.0 * (blocks - 1.0));
    const double independent = block_mean_arw(col, 0.5);
    EXPECT_NEAR(n / independent, 1.0, 4.0 * std::hypot(rel_adev, rel_block)) << col << ": " << n << " vs " << independent;
    // A navigation-grade FOG IMU: 0.005 .. 0.05 deg/sqrt(h).
    EXPECT_GT(n, 0.005);
    EXPECT_LT(n, 0.05);
    EXPECT_EQ(a["arw_deg_per_sqrt_h"].get<double>(), n);
  }
  EXPECT_EQ(j["arw_deg_per_sqrt_h"], j["axes"][0]["arw_deg_per_sqrt_h"]);
}

TEST(AllanCli, OcxoPlainTextWithRateHz) {
  const CliResult r = run_cli("allan " FOGLAB_SOURCE_DIR "/data/ocxo_frequency.txt --rate-hz 1 --taus decade --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"], 19982);
  EXPECT_EQ(j["tau_s"][0], 1.0);
  EXPECT_TRUE(j["timestamps"].is_null());
}

TEST(AllanCli, ModifiedAndExplicitTaus) {
  const CliResult r = run_cli("allan " + kKvh + " --time-col stamp --rate-col 7 --units deg/s --taus 0.1,1,2s "
                              "--modified --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["column"], "wz");
  EXPECT_EQ(j["tau_s"].size(), 3u);
  EXPECT_EQ(j["mdev_deg_per_h"].size(), 3u);
  // Mod sigma <= sigma for these noises (ratio 0.5..1 of the variances, NIST SP 1065 table 2).
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(j["mdev_deg_per_h"][i].get<double>(), j["adev_deg_per_h"][i].get<double>());
}

TEST(AllanCli, BadInputExitsTwoWithOneLine) {
  testing::TempDir d;
  const std::string bad = d.write("bad.csv", "time_s,rate_deg_per_h\n0,1\n0.1,nan\n");
  const std::string back = d.write("back.csv", "time_s,rate_deg_per_h\n0,1\n0.1,2\n0.05,3\n0.2,4\n0.3,5\n");
  const struct {
    std::string args;
    std::string says;
  } cases[] = {
      {"allan " + bad + " --json", "bad.csv:3: rate_deg_per_h: 'nan' is not a finite number"},
      {"allan " + back + " --json", "back.csv:4: time_s: time is not increasing"},
      {"allan " + kKvh + " --rate-col nope --json", "no column 'nope'"},
      {"allan " + kKvh + " --rate-col wx --units furlong/fortnight --json", "unknown rate unit"},
      {"allan " + kKvh + " --rate-col wx --units lsb --json", "--units lsb: needs --gyro"},
      {"allan " + kKvh + " --rate-col wx --time-col none --json", "give --rate-hz"},
      {"allan " + kKvh + " --time-col stamp --rate-col wx --taus 1000 --json", "--taus: tau 1000 s is outside"},
      {"allan /nonexistent.csv --json", "no such file"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(AnalyzeCli, BadInputExitsTwo) {
  testing::TempDir d;
  const std::string noapplied = d.write("a.csv", "time_s,rate_deg_per_h\n0,1\n0.1,2\n");
  const CliResult r = run_cli("analyze " + noapplied + " --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--applied-col"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace foglab
