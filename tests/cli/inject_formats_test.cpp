// `foglab inject`, issue 15: the JSON names the format asked for, each header gives the rate with its unit and the
// sequence's exact period, mem/vhdl/sv hold the DAC codes csv holds, --taus beyond 1e6 needs --force, and the
// half-scale accumulator start makes +R and -R patterns symmetric.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "cli_fixture.hpp"

namespace {

using foglab::test::run_cli;

const std::string kGyro = std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml";

class InjectFormats : public foglab::test::CliFixture {
 protected:
  InjectFormats() : CliFixture("inject_formats") {}
  nlohmann::json json(const std::string& args) {
    const foglab::test::CliRun r = run_cli("inject " + kGyro + " " + args + " --json", dir_);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return nlohmann::json::parse(r.out);
  }
  // The csv's dac_code column.
  std::vector<std::string> csv_codes(const std::string& args) {
    std::istringstream in(run_cli("inject " + kGyro + " " + args + " --format csv", dir_).out);
    std::vector<std::string> codes;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) codes.push_back(line.substr(line.rfind(',') + 1));
    return codes;
  }
};

TEST_F(InjectFormats, TheJsonNamesTheFormatAskedFor) {
  for (const char* f : {"csv", "hex", "mem", "c", "vhdl", "sv"}) {
    EXPECT_EQ(json(std::string("--rate 0.03 --taus 100 --format ") + f)["format"], f);
  }
  EXPECT_EQ(json("--rate 0.03 --taus 100 --out " + (dir_ / "x.vhd").string())["format"], "vhdl");
  EXPECT_EQ(json("--rate 0.03 --taus 100 --out " + (dir_ / "x.mem").string())["format"], "mem");
}

TEST_F(InjectFormats, ThePeriodIsExact) {
  // W mod 2^32 = 2^32 / 4 for 0.25 LSB per tau: every 4 taus; a whole number of LSB: every tau.
  EXPECT_EQ(json("--rate 0.25lsb --taus 8")["period_taus"], 4);
  EXPECT_EQ(json("--rate 2lsb --taus 8")["period_taus"], 1);
  // In general 2^(32 - ctz(W mod 2^32)).
  const nlohmann::json j = json("--rate 0.03 --taus 10");
  const auto w = static_cast<std::uint64_t>(j["rate_word"].get<std::int64_t>()) & 0xffffffffu;
  EXPECT_EQ(j["period_taus"].get<std::int64_t>(), std::int64_t{1} << (32 - std::countr_zero(w)));
}

TEST_F(InjectFormats, HeadersGiveTheRateWithItsUnitAndThePeriod) {
  for (const char* f : {"c", "mem", "vhdl", "sv"}) {
    const std::string text = run_cli("inject " + kGyro + " --rate 0.03 --taus 10 --format " + f, dir_).out;
    EXPECT_NE(text.find("at 0.03 deg/h"), std::string::npos) << f << "\n" << text.substr(0, 300);
    EXPECT_NE(text.find("repeats every"), std::string::npos) << f;
  }
  EXPECT_NE(run_cli("inject " + kGyro + " --rate 3e-5deg/s --taus 10 --format c", dir_).out.find("at 3e-5deg/s"),
            std::string::npos);
}

TEST_F(InjectFormats, MemVhdlAndSvHoldTheCsvsDacCodes) {
  const std::vector<std::string> codes = csv_codes("--rate 0.5lsb --taus 40");
  ASSERT_EQ(codes.size(), 40u);
  const std::string mem = run_cli("inject " + kGyro + " --rate 0.5lsb --taus 40 --format mem", dir_).out;
  const std::string vhdl = run_cli("inject " + kGyro + " --rate 0.5lsb --taus 40 --format vhdl", dir_).out;
  const std::string sv = run_cli("inject " + kGyro + " --rate 0.5lsb --taus 40 --format sv", dir_).out;
  std::istringstream in(mem);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("// ", 0), 0u);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    std::getline(in, line);
    EXPECT_EQ(std::stoull(line, nullptr, 16), std::stoull(codes[i])) << i;
  }
  EXPECT_NE(vhdl.find("package foglab_inject_pkg is"), std::string::npos);
  EXPECT_NE(vhdl.find("to_unsigned(" + codes[39] + ", 15)\n  );"), std::string::npos) << vhdl;
  EXPECT_NE(sv.find("localparam logic [14:0] FOGLAB_INJECT_CODES [40]"), std::string::npos) << sv;
  EXPECT_NE(sv.find("endpackage"), std::string::npos);
}

TEST_F(InjectFormats, ManyTausNeedForce) {
  foglab::test::expect_one_line_error("inject " + kGyro + " --rate 0.03 --taus 2000000", dir_,
                                      {"--taus: 2000000 taus", "--force"});
  EXPECT_EQ(json("--rate 0.03 --taus 2000000 --force")["n"], 2000000);
}

TEST_F(InjectFormats, AHalfScaleStartIsSymmetricInTheRatesSign) {
  // The case: +-0.03 deg/h over 2000 taus read 0.0265 against -0.0353 from a zero start.
  const double up = json("--rate 0.03 --taus 2000 --accumulator-start half")["achieved_rate_deg_per_h"];
  const double down = json("--rate -0.03 --taus 2000 --accumulator-start half")["achieved_rate_deg_per_h"];
  EXPECT_DOUBLE_EQ(up, -down);
  const double zero_up = json("--rate 0.03 --taus 2000")["achieved_rate_deg_per_h"];
  const double zero_down = json("--rate -0.03 --taus 2000")["achieved_rate_deg_per_h"];
  EXPECT_NE(zero_up, -zero_down);
  EXPECT_EQ(json("--rate 0.03 --taus 10 --accumulator-start half")["accumulator_start"], "half");
}

}  // namespace
