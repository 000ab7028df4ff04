// A file written atomically: the bytes go to a temporary file beside the target, and commit() renames it over the
// target. An interrupted or failed run leaves either the old file or none, never a truncated one that looks complete;
// the destructor of an uncommitted AtomicFile removes its temporary file.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace foglab {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws InputError when the folder cannot be written
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  void write(const void* data, std::size_t size);
  // Position for patching a header after the body is known (e.g. the row count of a .npy file).
  void write_at(long offset, std::string_view bytes);
  void commit();  // flush, sync and rename; throws InputError on failure

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string target_path_;  // path_ with a symlink followed
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace foglab
