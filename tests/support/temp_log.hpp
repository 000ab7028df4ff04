// Temporary files for the log-reading tests: a fresh folder per test, removed at the end.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>
#include <string>

namespace foglab::testing {

class TempDir {
 public:
  // A fresh private folder from mkdtemp (unique even across parallel test processes).
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "foglab_test_XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + tmpl);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `text` (bytes as given) to NAME in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream out(p, std::ios::binary);
    out << text;
    return p;
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

  // Hostile files: NAME a symlink to NAME.loop, which links back to NAME; NAME a FIFO (opening it blocks). Their path.
  std::string symlink_loop(const std::string& name) const {
    const std::string a = path(name);
    const std::string b = a + ".loop";
    if (::symlink(b.c_str(), a.c_str()) != 0 || ::symlink(a.c_str(), b.c_str()) != 0) {
      throw std::runtime_error("symlink failed in " + path_.string());
    }
    return a;
  }
  std::string fifo(const std::string& name) const {
    const std::string p = path(name);
    if (::mkfifo(p.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed for " + p);
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace foglab::testing
