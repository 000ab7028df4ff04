// Hostile config inputs (issue 11): special files, symlink loops and oversized files as the gyro config, the board
// file or the crosstalk table are one InputError naming the file (and key); quoted TOML values are escaped.
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include <gtest/gtest.h>

#include "foglab/config/board_config.hpp"
#include "foglab/config/crosstalk_table_csv.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/error.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

using testing::TempDir;

const std::string kOptics = "[optics]\ncoil_length_m = 2000\ncoil_diameter_m = 0.1\nwavelength_nm = 1550\n";

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A file of `bytes` bytes without writing them (a hole): the size check must refuse it before reading.
std::string sparse_file(const TempDir& d, const std::string& name, off_t bytes) {
  const std::string p = d.write(name, "");
  EXPECT_EQ(::truncate(p.c_str(), bytes), 0);
  return p;
}

TEST(HostileConfig, DevZeroIsRefusedNotRead) {
  EXPECT_NE(error_of([] { load_gyro_config("/dev/zero"); }).find("/dev/zero: is a character device, not a config file"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_board_config("/dev/zero"); }).find("/dev/zero: is a character device, not a board file"),
            std::string::npos);
  EXPECT_NE(error_of([] { read_crosstalk_table_csv("/dev/zero"); }).find("not a crosstalk table"), std::string::npos);
}

TEST(HostileConfig, CrosstalkTableOnADeviceNamesTheKey) {
  TempDir d;
  const std::string p = d.write("g.toml", kOptics + "[crosstalk]\nmodel = \"table\"\ntable = \"/dev/zero\"\n");
  const std::string m = error_of([&] { load_gyro_config(p); });
  EXPECT_NE(m.find(p + ":7: crosstalk.table: /dev/zero: is a character device, not a crosstalk table"),
            std::string::npos)
      << m;
}

TEST(HostileConfig, SymlinkLoopIsAnInputError) {
  TempDir d;
  const std::string a = d.symlink_loop("a.toml");
  EXPECT_NE(error_of([&] { load_gyro_config(a); }).find("too many levels of symbolic links"), std::string::npos);
  EXPECT_NE(error_of([&] { load_board_config(a); }).find("too many levels of symbolic links"), std::string::npos);
  // As a board's axis file: the board's own message, not a filesystem_error.
  const std::string board = d.write("board.toml", "axes = [\"a.toml\", \"a.toml\", \"a.toml\"]\n");
  const std::string m = error_of([&] { load_board_config(board); });
  EXPECT_NE(m.find(board + ":1: axes[0]: cannot open the axis config"), std::string::npos) << m;
}

TEST(HostileConfig, OversizedFilesNameTheLimit) {
  TempDir d;
  const std::string big = sparse_file(d, "big.toml", static_cast<off_t>(kMaxConfigFileBytes) + 1);
  EXPECT_NE(error_of([&] { load_gyro_config(big); }).find(big + ": the config file is larger than 1 MiB, the limit"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load_board_config(big); }).find("the board file is larger than 1 MiB"), std::string::npos);
  const std::string table = sparse_file(d, "xt.csv", static_cast<off_t>(kMaxCrosstalkTableBytes) + 1);
  EXPECT_NE(error_of([&] { read_crosstalk_table_csv(table); }).find("the crosstalk table is larger than 64 MiB"),
            std::string::npos);
  // At the limit it is read (and then judged by its content).
  const std::string edge = d.write("edge.toml", kOptics + std::string(kMaxConfigFileBytes - kOptics.size(), '\n'));
  EXPECT_EQ(error_of([&] { load_gyro_config(edge); }), "");
}

TEST(HostileConfig, QuotedValuesAreEscapedAndCut) {
  TempDir d;
  const std::string p =
      d.write("g.toml", kOptics + "[loop]\nramp_reset = \"\\u001b[2J\\u0007" + std::string(5000, 'w') + "\"\n");
  const std::string m = error_of([&] { load_gyro_config(p); });
  EXPECT_NE(m.find(p + ":6: loop.ramp_reset: \"\\x1b[2J\\x07www"), std::string::npos) << m;
  EXPECT_NE(m.find("...\" is not one of"), std::string::npos) << m;
  EXPECT_LT(m.size(), p.size() + 300);
  const std::string t = d.write("xt.csv", "ramp_phase_rad,error_rad\n0,\x1b]0;x\x07\n");
  const std::string n = error_of([&] { read_crosstalk_table_csv(t); });
  EXPECT_NE(n.find(t + ":2: error_rad: '\\x1b]0;x\\x07' is not a finite number"), std::string::npos) << n;
}

}  // namespace
}  // namespace foglab
