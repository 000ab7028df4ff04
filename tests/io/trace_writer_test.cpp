#include "foglab/io/trace_writer.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "temp_dir.hpp"

namespace foglab {
namespace {

namespace fs = std::filesystem;

class TraceFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = foglab::test::make_temp_dir("foglab_trace_");
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t files_in_dir() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}));
  }
  fs::path dir_;
};

TEST_F(TraceFiles, CsvHasHeaderAndRoundTrippingNumbers) {
  const fs::path p = dir_ / "t.csv";
  auto w = make_trace_writer(p.string(), {{"time_s"}, {"rate_deg_per_h"}, {"resets", true}});
  const double r1[] = {0.005, 0.1 + 0.2, 3.0};
  const double r2[] = {0.015, -1e-300, 0.0};
  w->write_row(r1);
  w->write_row(r2);
  EXPECT_FALSE(fs::exists(p));  // nothing at the target until the trace is complete
  w->close();
  std::istringstream in(slurp(p));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,rate_deg_per_h,resets");
  for (const auto* row : {r1, r2}) {
    std::getline(in, line);
    double a = 0.0;
    double b = 0.0;
    long c = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%ld", &a, &b, &c), 3) << line;
    EXPECT_EQ(a, row[0]);  // bit-exact round trip
    EXPECT_EQ(b, row[1]);
    EXPECT_EQ(static_cast<double>(c), row[2]);
    EXPECT_EQ(line.find(".", line.rfind(',')), std::string::npos);  // integer column printed as an integer
  }
  EXPECT_FALSE(std::getline(in, line));
  EXPECT_EQ(files_in_dir(), 1u);  // no temporary left behind
}

TEST_F(TraceFiles, NpyIsAStructuredArrayWithTheRowCount) {
  const fs::path p = dir_ / "t.npy";
  auto w = make_trace_writer(p.string(), {{"time_s"}, {"resets", true}});
  for (int i = 0; i < 1000; ++i) {
    const double row[] = {i * 0.5, static_cast<double>(i % 3)};
    w->write_row(row);
  }
  w->close();
  const std::string b = slurp(p);
  ASSERT_EQ(b.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t hlen = static_cast<unsigned char>(b[8]) | (static_cast<unsigned char>(b[9]) << 8);
  EXPECT_EQ((10 + hlen) % 64, 0u);  // data aligned as NumPy requires
  const std::string header = b.substr(10, hlen);
  EXPECT_NE(header.find("'descr': [('time_s', '<f8'), ('resets', '<i8')]"), std::string::npos);
  EXPECT_NE(header.find("1000,)"), std::string::npos);
  EXPECT_EQ(header.back(), '\n');
  ASSERT_EQ(b.size(), 10 + hlen + 1000 * 16);
  double t = 0.0;
  std::int64_t r = 0;
  std::memcpy(&t, b.data() + 10 + hlen + 16 * 999, 8);
  std::memcpy(&r, b.data() + 10 + hlen + 16 * 999 + 8, 8);
  EXPECT_EQ(t, 499.5);
  EXPECT_EQ(r, 0);
}

TEST_F(TraceFiles, AnUnfinishedTraceLeavesTheOldFileAndNoTemporary) {
  const fs::path p = dir_ / "t.csv";
  std::ofstream(p) << "old\n";
  {
    auto w = make_trace_writer(p.string(), {{"time_s"}});
    const double row[] = {1.0};
    w->write_row(row);
    // destroyed without close(): as if the run was interrupted
  }
  EXPECT_EQ(slurp(p), "old\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(TraceFiles, BadPathsAreInputErrors) {
  EXPECT_THROW(make_trace_writer((dir_ / "t.txt").string(), {{"a"}}), InputError);
  EXPECT_THROW(make_trace_writer((dir_ / "no" / "such" / "t.csv").string(), {{"a"}}), InputError);
}

}  // namespace
}  // namespace foglab
