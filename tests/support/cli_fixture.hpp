// A test fixture for the CLI end to end: a private temporary folder (temp_dir.hpp, made in SetUp) and a run of the
// foglab binary (run_cli.hpp) giving the exit status and stdout.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace foglab::test {

inline std::string slurp(const std::filesystem::path& p) { return slurp_file(p); }

class CliFixture : public ::testing::Test {
 protected:
  // `name` keeps the folders of different suites apart.
  explicit CliFixture(const std::string& name) : prefix_("foglab_" + name + "_") {}
  void SetUp() override { dir_ = make_temp_dir(prefix_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  int run(const std::string& args, std::string* out) {
    const CliRun r = run_cli(args, dir_);
    *out = r.out;
    return r.status;
  }
  std::string prefix_;
  std::filesystem::path dir_;
};

}  // namespace foglab::test
