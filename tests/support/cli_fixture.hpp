// A test fixture for the CLI end to end: a private temporary folder and a run of the foglab binary (run_cli.hpp)
// giving the exit status and stdout.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "run_cli.hpp"

namespace foglab::test {

inline std::string slurp(const std::filesystem::path& p) { return slurp_file(p); }

class CliFixture : public ::testing::Test {
 protected:
  // `name` keeps the folders of different suites apart.
  explicit CliFixture(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("foglab_" + name + "_" + std::to_string(::getpid()))) {}
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  int run(const std::string& args, std::string* out) {
    const CliRun r = run_cli(args, dir_);
    *out = r.out;
    return r.status;
  }
  std::filesystem::path dir_;
};

}  // namespace foglab::test
