// A private temporary folder for a test: mkdtemp(3) creates it with a name no other process or thread can be given
// (ctest -j runs each test in its own process, where pointer values and pids of earlier runs repeat), and the
// destructor removes it with everything in it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace foglab::test {

// Creates "<temp dir>/<prefix>XXXXXX" (mode 0700) and returns its path; throws when it cannot.
inline std::filesystem::path make_temp_dir(const std::string& prefix) {
  std::string name = (std::filesystem::temp_directory_path() / (prefix + "XXXXXX")).string();
  if (::mkdtemp(name.data()) == nullptr) {
    throw std::system_error(errno, std::generic_category(), "mkdtemp " + name);
  }
  return name;
}

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "foglab_test_") : path_(make_temp_dir(prefix)) {}
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace foglab::test
