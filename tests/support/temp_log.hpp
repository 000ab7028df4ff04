// Temporary files for the log-reading tests: a fresh folder per test (temp_dir.hpp), removed at the end.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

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

  // Hostile files: NAME a symlink to NAME.loop, which links back to NAME; NAME a FIFO (opening it blocks). Their path.
  std::string symlink_loop(const std::string& name) const {
    const std::string a = path(name);
    const std::string b = a + ".loop";
    if (::symlink(b.c_str(), a.c_str()) != 0 || ::symlink(a.c_str(), b.c_str()) != 0) {
      throw std::runtime_error("symlink failed in " + dir_.path().string());
    }
    return a;
  }
  std::string fifo(const std::string& name) const {
    const std::string p = path(name);
    if (::mkfifo(p.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed for " + p);
    return p;
  }

 private:
  foglab::test::TempDir dir_{"foglab_log_"};
};

}  // namespace foglab::testing
