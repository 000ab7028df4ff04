// Temporary files for the log-reading tests: a fresh folder per test (temp_dir.hpp), removed at the end.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "temp_dir.hpp"

namespace foglab::testing {

class TempDir {
 public:
  TempDir() = default;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `text` (bytes as given) to NAME in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (dir_.path() / name).string();
    std::ofstream out(p, std::ios::binary);
    out << text;
    return p;
  }
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }

 private:
  foglab::test::TempDir dir_{"foglab_log_"};
};

}  // namespace foglab::testing
