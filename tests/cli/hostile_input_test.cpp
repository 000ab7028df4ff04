// Hostile inputs end to end (issue 11, the input layer): each is exit status 2 with one line on stderr naming the
// file (and line and column where there is one); nothing hangs (every run is under timeout(1)), crashes or prints a
// terminal control byte.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

using testing::TempDir;

const std::string kOptics = "[optics]\ncoil_length_m = 2000\ncoil_diameter_m = 0.1\nwavelength_nm = 1550\n";

// A timeout turns a hang into status 124 instead of a stuck test.
test::CliRun run(const std::string& args, const TempDir& d) {
  return test::run_cli(args, d.path(""), std::string("timeout 60 ") + FOGLAB_CLI);
}

bool has_control_byte(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return (b < 0x20 && b != '\n') || b == 0x7F;
  });
}

// Exit 2, exactly one line on stderr, no control byte in it, containing `fragment`.
void expect_bad_input(const test::CliRun& r, const std::string& fragment) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(has_control_byte(r.err)) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
}

// 100 samples at 100 Hz with `bad` as the rate of line `bad_line` (1-based, the header being line 1).
std::string rate_log(const std::string& bad, int bad_line) {
  std::string s = "time_s,rate_deg_per_h,applied_deg_per_h\n";
  for (int i = 0; i < 100; ++i) {
    const std::string rate = i + 2 == bad_line ? bad : std::to_string(0.1 * (i % 7));
    s += std::to_string(0.01 * i) + "," + rate + "," + std::to_string(i - 50) + "\n";
  }
  return s;
}

TEST(HostileCli, SpecialFilesAsConfigOrLog) {
  TempDir d;
  expect_bad_input(run("info /dev/zero", d), "/dev/zero: is a character device, not a config file");
  expect_bad_input(run("allan /dev/zero --rate-hz 100", d), "/dev/zero: is a character device, not a log");
  const std::string fifo = d.fifo("pipe.csv");
  expect_bad_input(run("allan " + fifo + " --rate-hz 100", d), "is a FIFO, not a log");
  expect_bad_input(run("info " + fifo, d), "is a FIFO, not a config file");
  const std::string xt = d.write("g.toml", kOptics + "[crosstalk]\nmodel = \"table\"\ntable = \"/dev/zero\"\n");
  expect_bad_input(run("info " + xt, d), xt + ":7: crosstalk.table: /dev/zero: is a character device");
}

TEST(HostileCli, SymlinkLoopIsBadInputNotAnInternalError) {
  TempDir d;
  const std::string a = d.symlink_loop("a.toml");
  expect_bad_input(run("info " + a, d), a + ": cannot open the config file: too many levels of symbolic links");
  expect_bad_input(run("allan " + a + " --rate-hz 100", d), "too many levels of symbolic links");
}

// A finite but absurd rate is a bad row naming file:line:column, in JSON and text mode, for allan and analyze.
TEST(HostileCli, FiniteExtremeRatesAreBadRows) {
  TempDir d;
  const std::string p = d.write("big.csv", rate_log("1e308", 40));
  for (const std::string mode : {" --json", ""}) {
    const auto r = run("allan " + p + mode, d);
    expect_bad_input(r, p + ":40: rate_deg_per_h: 1e+308 is out of range: |rate| must not exceed 1e+09 deg/h");
    EXPECT_EQ(r.out.find("nan"), std::string::npos);
    expect_bad_input(run("analyze " + p + mode, d), p + ":40: rate_deg_per_h: 1e+308 is out of range");
  }
  // 1e306 deg/s overflowed on conversion to deg/h; its bound is in the log's unit.
  const std::string s = d.write("degs.csv", rate_log("1e306", 7));
  expect_bad_input(run("allan " + s + " --units deg/s --json", d),
                   s + ":7: rate_deg_per_h: 1e+306 is out of range: |rate| must not exceed 277778 deg/s");
  // Just inside the bound still runs.
  const std::string ok = d.write("ok.csv", rate_log("9e8", 7));
  EXPECT_EQ(run("allan " + ok + " --json", d).status, 0);
  // The applied column and the time column are bounded too.
  std::string t = rate_log("1", 7);
  t.replace(t.find("\n0.050000,"), 10, "\n1e300,");
  const std::string tp = d.write("time.csv", t);
  expect_bad_input(run("allan " + tp + " --json", d),
                   tp + ":7: time_s: 1e+300 is out of range: |time| must not exceed");
}

TEST(HostileCli, MaxRowsNamesTheOption) {
  TempDir d;
  const std::string p = d.write("rows.csv", rate_log("1", 7));
  expect_bad_input(run("allan " + p + " --max-rows 50 --json", d),
                   p + ": more than 50 rows, the limit for a log (--max-rows raises it)");
  expect_bad_input(run("analyze " + p + " --max-rows 99", d), "more than 99 rows");
  EXPECT_EQ(run("allan " + p + " --max-rows 100 --json", d).status, 0);
  expect_bad_input(run("allan " + p + " --max-rows 0", d), "--max-rows: must be a whole number in [1,");
}

TEST(HostileCli, HostileNpyHeaders) {
  TempDir d;
  auto npy = [&](const std::string& name, const std::string& dict, const std::string& data) {
    std::string header = dict;
    while ((12 + header.size() + 1) % 64 != 0) header += ' ';
    header += '\n';
    std::string out = std::string("\x93NUMPY\x02", 7) + '\0';
    const auto n = static_cast<std::uint32_t>(header.size());
    for (int k = 0; k < 4; ++k) out += static_cast<char>((n >> (8 * k)) & 0xFF);
    return d.write(name, out + header + data);
  };
  const std::string nested = npy("nested.npy", "{'descr': " + std::string(2'000'000, '(') + "}", "");
  expect_bad_input(run("allan " + nested + " --rate-hz 100", d), nested + ": npy header: ");
  const std::string wide =
      npy("wide.npy", "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 100000000), }", std::string(864, '\0'));
  expect_bad_input(run("allan " + wide + " --rate-hz 100", d), wide + ": 100000000 columns");
  const std::string wrap =
      npy("wrap.npy", "{'descr': '<f8', 'fortran_order': False, 'shape': (4611686018427387904, 4), }",
          std::string(32, '\0'));
  expect_bad_input(run("analyze " + wrap, d), wrap + ": ");
}

TEST(HostileCli, MessagesQuoteInputSafely) {
  TempDir d;
  const std::string esc = d.write("esc.csv", "time_s,rate_deg_per_h\n0,1\n0.01,\x1b]0;owned\x07\r\n");
  expect_bad_input(run("allan " + esc, d), esc + ":3: rate_deg_per_h: '\\x1b]0;owned\\x07' is not a number");
  const std::string big = d.write("big.csv", "time_s,rate_deg_per_h\n0,1\n0.01," + std::string(900'000, '9') + "x\n");
  const auto r = run("allan " + big, d);
  expect_bad_input(r, big + ":3: rate_deg_per_h: '999");
  EXPECT_LT(r.err.size(), 400u);
  const std::string toml = d.write("g.toml", kOptics + "[loop]\nramp_reset = \"\\u001b[31m" + std::string(10000, 'r') +
                                                 "\"\n");
  const auto t = run("info " + toml, d);
  expect_bad_input(t, toml + ":6: loop.ramp_reset: \"\\x1b[31mrrr");
  EXPECT_LT(t.err.size(), 400u);
}

}  // namespace
}  // namespace foglab
