// Opening the files foglab reads from paths the user gives (gyro and board configs, crosstalk tables, rate profiles,
// logs). Only regular files are read: a folder, a device (/dev/zero never ends), a FIFO or a socket is bad input, as
// is a path that does not resolve (missing, a symlink loop, no permission). The file is opened with O_NONBLOCK and
// checked with fstat on the open descriptor, so a FIFO cannot block the open and the file checked is the file read.
// Every failure is an InputError "path: ..." naming what the file was meant to be (`what`: "config file", "log").
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace foglab {

struct FileCloser {
  void operator()(std::FILE* f) const noexcept {
    if (f) std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

struct RegularFile {
  FilePtr file;            // open for reading, blocking, at offset 0
  std::uint64_t size = 0;  // bytes, from fstat at open
};

RegularFile open_regular_file(const std::string& path, std::string_view what);

// The whole of a regular file, which must hold at most `max_bytes` (the reader's stated limit, named in the message
// when exceeded). At most max_bytes + 1 bytes are ever read, whatever the file grows to meanwhile.
std::string read_bounded_file(const std::string& path, std::string_view what, std::size_t max_bytes);

// The folder that relative paths written inside the file at `path` resolve against: its parent folder, "." for a bare
// file name.
std::string folder_of(const std::string& path);

// "1 MiB", "64 MiB", "1000 bytes": a byte limit for messages.
std::string byte_size_text(std::size_t bytes);

}  // namespace foglab
