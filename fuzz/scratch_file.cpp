#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

#include "fuzz_target.hpp"

namespace foglab::fuzz {

ScratchFile::ScratchFile(const std::string& suffix) {
  std::string name = (std::filesystem::temp_directory_path() / ("foglab_fuzz_XXXXXX" + suffix)).string();
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0) throw std::runtime_error("mkstemps " + name);
  ::close(fd);
  path_ = name;
}

ScratchFile::~ScratchFile() { std::remove(path_.c_str()); }

const std::string& ScratchFile::write(std::string_view bytes) {
  std::FILE* f = std::fopen(path_.c_str(), "wb");
  if (f == nullptr || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fclose(f) != 0) {
    throw std::runtime_error("cannot write " + path_);
  }
  return path_;
}

}  // namespace foglab::fuzz
