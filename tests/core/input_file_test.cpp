// open_regular_file / read_bounded_file (core/input_file.hpp): only regular files are read, with a size bound; a
// device, a FIFO, a folder, a symlink loop or a missing file is one InputError naming the path (and never blocks).
#include "foglab/core/input_file.hpp"

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "foglab/core/error.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

using testing::TempDir;

std::string read_error(const std::string& path, std::size_t max_bytes = 1024) {
  try {
    read_bounded_file(path, "config file", max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ReadsARegularFileWithinTheLimit) {
  TempDir d;
  const std::string p = d.write("a.toml", "name = \"x\"\n");
  EXPECT_EQ(read_bounded_file(p, "config file", 11), "name = \"x\"\n");
  EXPECT_EQ(open_regular_file(p, "log").size, 11u);
}

TEST(InputFile, LargerThanTheLimitNamesTheLimit) {
  TempDir d;
  const std::string p = d.write("a.toml", std::string(1025, '#'));
  const std::string m = read_error(p, 1024);
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("larger than 1 KiB"), std::string::npos) << m;
}

TEST(InputFile, RefusesDevicesWithoutReading) {
  const std::string m = read_error("/dev/zero", std::size_t{1} << 30);
  EXPECT_NE(m.find("/dev/zero: is a character device, not a config file"), std::string::npos) << m;
}

TEST(InputFile, RefusesAFolder) {
  TempDir d;
  const std::string m = read_error(d.path(""));
  EXPECT_NE(m.find("is a folder, not a config file"), std::string::npos) << m;
}

TEST(InputFile, RefusesAFifoWithoutBlocking) {
  TempDir d;
  const std::string p = d.fifo("pipe");
  const std::string m = read_error(p);  // a blocking open would hang here: no writer ever comes
  EXPECT_NE(m.find("is a FIFO"), std::string::npos) << m;
}

TEST(InputFile, SymlinkLoopAndMissingFileAreInputErrors) {
  TempDir d;
  const std::string a = d.symlink_loop("a.toml");
  std::string m = read_error(a);
  EXPECT_NE(m.find(a + ": cannot open the config file: too many levels of symbolic links"), std::string::npos) << m;
  m = read_error(d.path("missing.toml"));
  EXPECT_NE(m.find("missing.toml: cannot open the config file: no such file"), std::string::npos) << m;
  m = read_error("");
  EXPECT_NE(m.find("empty path"), std::string::npos) << m;
}

TEST(InputFile, FollowsASymlinkToARegularFile) {
  TempDir d;
  const std::string target = d.write("real.toml", "x = 1\n");
  const std::string link = d.path("link.toml");
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  EXPECT_EQ(read_bounded_file(link, "config file", 100), "x = 1\n");
}

}  // namespace
}  // namespace foglab
