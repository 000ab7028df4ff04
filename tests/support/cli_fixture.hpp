// A test fixture for the CLI end to end: a private temporary folder, the text of a file, and a run of the foglab
// binary (FOGLAB_CLI) with stdout captured and stderr dropped, giving the exit status.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace foglab::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliFixture : public ::testing::Test {
 protected:
  // `name` keeps the folders of different suites apart.
  explicit CliFixture(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("foglab_" + name + "_" + std::to_string(::getpid()))) {}
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  int run(const std::string& args, std::string* out) {
    const std::string o = (dir_ / "out").string();
    const int raw = std::system((std::string(FOGLAB_CLI) + " " + args + " >" + o + " 2>/dev/null </dev/null").c_str());
    *out = slurp(o);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  std::filesystem::path dir_;
};

}  // namespace foglab::test
