// read_rate_profile_csv (stimulus/rate_profile.hpp) on hostile input: a device or an oversized file is refused
// before reading, and a bad cell is quoted escaped.
#include "foglab/stimulus/rate_profile.hpp"

#include <unistd.h>

#include <string>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

std::string error_of(const std::string& path) {
  try {
    read_rate_profile_csv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RateProfileCsv, ReadsAProfile) {
  testing::TempDir d;
  const auto p = d.write("p.csv", "time_s,rate_deg_per_h\n0,1\n10,2\n");
  EXPECT_EQ(error_of(p), "");
}

TEST(RateProfileCsv, HostileFilesAreOneInputError) {
  testing::TempDir d;
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero: is a character device, not a rate profile"), std::string::npos);
  const auto big = d.write("big.csv", "");
  ASSERT_EQ(::truncate(big.c_str(), static_cast<off_t>(kMaxRateProfileBytes) + 1), 0);
  EXPECT_NE(error_of(big).find("the rate profile is larger than 64 MiB"), std::string::npos);
  const auto esc = d.write("esc.csv", "time_s,rate_deg_per_h\n0,\x1b[2J\n");
  EXPECT_NE(error_of(esc).find(esc + ":2: rate_deg_per_h: '\\x1b[2J' is not a finite number"), std::string::npos)
      << error_of(esc);
}

}  // namespace
}  // namespace foglab
