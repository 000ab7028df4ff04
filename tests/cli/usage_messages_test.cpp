// Issue 15's command line: a misspelt config key, command or option names what was meant (edit distance <= 2), a
// decimal comma says the separator is '.', every rate, duration and angle option takes its units, an option the
// chosen method does not use is an error, --help shows every default and the unit spellings, `foglab` alone and
// `foglab help` print the overview. Each case: its exit status and its one line (SPEC.md).
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using foglab::test::expect_one_line_error;
using foglab::test::run_cli;

const std::string kGyro = std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml";

class UsageMessages : public foglab::test::CliFixture {
 protected:
  UsageMessages() : CliFixture("usage") {}
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
};

TEST_F(UsageMessages, AMisspeltRequiredKeyIsReportedAsTheUnknownKeyItIs) {
  const std::string cfg = write("typo.toml",
                                "[optics]\ncoil_lenght_m = 2200\ncoil_diameter_m = 0.12\nwavelength_nm = 1550\n");
  // The unknown key first (line 2), with the key it was meant to be; not "coil_length_m: required key is missing".
  expect_one_line_error("info " + cfg, dir_,
                        {cfg + ":2: optics.coil_lenght_m: unknown key (did you mean 'coil_length_m'?)"});
  const foglab::test::CliRun r = run_cli("info " + cfg, dir_);
  EXPECT_EQ(r.err.find("required key is missing"), std::string::npos) << r.err;
}

TEST_F(UsageMessages, MisspeltSectionsAndFarNamesGetNoWrongGuess) {
  const std::string section = write("s.toml", "[optic]\ncoil_length_m = 2200\n");
  expect_one_line_error("info " + section, dir_, {"optic: unknown section or key (did you mean 'optics'?)"});
  const std::string far = write("f.toml", "[optics]\nzzzzzz = 1\n");
  const foglab::test::CliRun r = run_cli("info " + far, dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("optics.zzzzzz: unknown key"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
}

TEST_F(UsageMessages, MisspeltCommandsAndOptionsNameWhatWasMeant) {
  expect_one_line_error("simulat " + kGyro, dir_, {"unknown command 'simulat' (did you mean 'simulate'?)"});
  expect_one_line_error("dedband " + kGyro, dir_, {"did you mean 'deadband'?"});
  expect_one_line_error("deadband " + kGyro + " --sweep-rat 1", dir_,
                        {"deadband: unknown option '--sweep-rat' (did you mean '--sweep-rate'?)"});
  expect_one_line_error("simulate " + kGyro + " --durration=10", dir_, {"did you mean '--duration'?"});
  expect_one_line_error("help simulat", dir_, {"did you mean 'simulate'?"});
}

TEST_F(UsageMessages, ADecimalCommaSaysTheSeparatorIsAPoint) {
  expect_one_line_error("simulate " + kGyro + " --rate 0,05", dir_,
                        {"--rate: '0,05': the decimal separator is '.' ('0.05')"});
  expect_one_line_error("simulate " + kGyro + " --duration 1,5min", dir_, {"--duration", "decimal separator is '.'"});
}

TEST_F(UsageMessages, EveryRateDurationAndAngleOptionTakesItsUnits) {
  // --table-rate in deg/s unless suffixed: 100 deg/s is its upper end, 1 rad/s (57 deg/s) inside, 2 rad/s beyond.
  expect_one_line_error("deadband " + kGyro + " --method turntable --table-rate 2rad/s", dir_,
                        {"--table-rate: must lie in (0, 100] deg/s (got '2rad/s')"});
  expect_one_line_error("deadband " + kGyro + " --method turntable --table-rate 1furlong", dir_,
                        {"--table-rate: unknown rate unit 'furlong' (deg/h (dph), deg/s (dps), rad/s, lsb)"});
  expect_one_line_error("deadband " + kGyro + " --method turntable --span 7rad", dir_,
                        {"--span: must lie in [0, 360] deg (got '7rad')"});
  expect_one_line_error("deadband " + kGyro + " --method turntable --tilt 3parsec", dir_,
                        {"--tilt: unknown angle unit 'parsec' (deg, rad, mrad)"});
  expect_one_line_error("board " + std::string(FOGLAB_SOURCE_DIR) + "/examples/board/BOARD.toml --level-time 3fortnights",
                        dir_, {"--level-time", "unknown duration unit 'fortnights'"});
  expect_one_line_error("suppression " + kGyro + " --dither-amplitude 2deg/h", dir_,
                        {"--dither-amplitude", "unknown angle unit"});
}

TEST_F(UsageMessages, OptionsTheChosenMethodDoesNotUseAreErrors) {
  expect_one_line_error("deadband " + kGyro + " --method turntable --sweep-rate 0.001", dir_,
                        {"--sweep-rate: --method turntable does not use it"});
  expect_one_line_error("deadband " + kGyro + " --method turntable --from -0.1", dir_, {"--from: --method turntable"});
  expect_one_line_error("deadband " + kGyro + " --method injected --table-rate 0.01", dir_,
                        {"--table-rate: --method injected does not use it"});
  expect_one_line_error("deadband " + kGyro + " --span 10", dir_, {"--span: --method injected"});
  expect_one_line_error("deadband " + kGyro + " --strategy adaptive --sweep-rate 1e-4", dir_,
                        {"--sweep-rate: --strategy adaptive does not use it"});
}

TEST_F(UsageMessages, HelpShowsEveryDefaultAndTheUnitSpellings) {
  const foglab::test::CliRun r = run_cli("simulate --help", dir_);
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("[default: 10]"), std::string::npos) << r.out;   // --duration: 10 s
  EXPECT_NE(r.out.find("[default: 0]"), std::string::npos) << r.out;    // --rate
  EXPECT_NE(r.out.find("[default: phase]"), std::string::npos) << r.out;
  const foglab::test::CliRun d = run_cli("deadband --help", dir_);
  const std::size_t table = d.out.find("--table-rate");
  ASSERT_NE(table, std::string::npos);
  const std::string line = d.out.substr(table, d.out.find('\n', table) - table);
  EXPECT_NE(line.find("deg/s unless suffixed"), std::string::npos) << line;
  EXPECT_NE(line.find("dph"), std::string::npos) << line;
  EXPECT_NE(line.find("2 % of the expected half width"), std::string::npos) << line;
}

TEST_F(UsageMessages, BareFoglabAndHelpPrintTheOverview) {
  const foglab::test::CliRun bare = run_cli("", dir_);
  EXPECT_EQ(bare.status, 2);
  EXPECT_EQ(std::count(bare.err.begin(), bare.err.end(), '\n'), 1) << bare.err;
  const foglab::test::CliRun help = run_cli("help", dir_);
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.out, bare.out);
  for (const char* c : {"init", "info", "plan", "simulate", "deadband", "inject", "allan", "analyze", "board"}) {
    EXPECT_NE(help.out.find(std::string("\n  ") + c + " "), std::string::npos) << c << "\n" << help.out;
  }
  const foglab::test::CliRun topic = run_cli("help deadband", dir_);
  EXPECT_EQ(topic.status, 0);
  EXPECT_NE(topic.out.find("--method"), std::string::npos) << topic.out;
}

TEST_F(UsageMessages, BashCompletionCoversTheCommandsAndTheirOptions) {
  const foglab::test::CliRun r = run_cli("completion bash", dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("complete -o filenames -F _foglab foglab"), std::string::npos);
  EXPECT_NE(r.out.find("--sweep-rate"), std::string::npos);
  EXPECT_NE(r.out.find("deadband:--method) COMPREPLY=($(compgen -W \"injected turntable\""), std::string::npos)
      << r.out;
  // The build writes the same script, and the man page when help2man is there, for `cmake --install`.
  EXPECT_EQ(foglab::test::slurp(fs::path(FOGLAB_CLI).parent_path() / "share" / "foglab.bash"), r.out);
}

}  // namespace
