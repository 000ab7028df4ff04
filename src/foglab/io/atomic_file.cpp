#include "foglab/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "foglab/core/error.hpp"

namespace foglab {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // The rename replaces whatever the name points at: follow a symlink to its file (the link stays), and never
  // replace a device, a directory or a fifo (a report to /dev/null must not turn it into a file).
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path target(path_);
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    const fs::path to = fs::read_symlink(target, ec);
    if (ec || hops > 32) throw InputError(path_ + ": cannot resolve the link");
    target = to.is_absolute() ? to : target.parent_path() / to;
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    throw InputError(path_ + ": not a regular file; foglab writes only regular files");
  }
  target_path_ = target.string();
  temp_path_ = target_path_ + ".tmp." + std::to_string(::getpid());
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) throw InputError(path_ + ": cannot write (" + std::strerror(errno) + ")");
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) {
    throw InputError(path_ + ": write failed (" + std::strerror(errno) + ")");
  }
}

void AtomicFile::write(std::string_view bytes) { write(bytes.data(), bytes.size()); }

void AtomicFile::write_at(long offset, std::string_view bytes) {
  const long here = std::ftell(file_);
  if (std::fseek(file_, offset, SEEK_SET) != 0) throw InputError(path_ + ": seek failed");
  write(bytes);
  if (std::fseek(file_, here, SEEK_SET) != 0) throw InputError(path_ + ": seek failed");
}

void AtomicFile::commit() {
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    throw InputError(path_ + ": write failed (" + std::strerror(errno) + ")");
  }
  std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::rename(temp_path_, target_path_, ec);
  if (ec) throw InputError(path_ + ": cannot replace the file (" + ec.message() + ")");
  committed_ = true;
}

}  // namespace foglab
