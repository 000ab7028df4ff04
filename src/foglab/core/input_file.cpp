#include "foglab/core/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "foglab/core/error.hpp"

namespace foglab {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string errno_text(int err) {
  if (err == ENOENT) return "no such file";
  if (err == ELOOP) return "too many levels of symbolic links (a symlink loop?)";
  std::string s = std::strerror(err);
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = static_cast<char>(s[0] - 'A' + 'a');
  return s;
}

}  // namespace

RegularFile open_regular_file(const std::string& path, std::string_view what) {
  const std::string w(what);
  if (path.empty()) throw InputError("an empty path was given for the " + w);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    if (err == EISDIR) throw InputError(path + ": is a folder, not a " + w);
    throw InputError(path + ": cannot open the " + w + ": " + errno_text(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw InputError(path + ": cannot open the " + w + ": " + errno_text(err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    const std::string kind = kind_of(st.st_mode);
    throw InputError(path + ": is " + kind + ", not a " + w + " (only regular files are read)");
  }
  // Back to blocking reads: O_NONBLOCK only kept a FIFO from blocking the open.
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "rb");
  if (!f) {
    const int err = errno;
    ::close(fd);
    throw InputError(path + ": cannot open the " + w + ": " + errno_text(err));
  }
  return {FilePtr(f), static_cast<std::uint64_t>(st.st_size)};
}

std::string read_bounded_file(const std::string& path, std::string_view what, std::size_t max_bytes) {
  RegularFile rf = open_regular_file(path, what);
  const auto too_large = [&] {
    return InputError(path + ": the " + std::string(what) + " is larger than " + byte_size_text(max_bytes) +
                      ", the limit for it");
  };
  if (rf.size > max_bytes) throw too_large();
  std::string text(static_cast<std::size_t>(rf.size) + 1, '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (text.size() > max_bytes) throw too_large();  // it grew past the limit since fstat
      text.resize(text.size() + 1);
    }
    const std::size_t n = std::fread(text.data() + got, 1, text.size() - got, rf.file.get());
    got += n;
    if (n == 0) break;
  }
  if (std::ferror(rf.file.get())) throw InputError(path + ": read error in the " + std::string(what));
  if (got > max_bytes) throw too_large();
  text.resize(got);
  return text;
}

// A new string rather than `s = "."` on an existing one: gcc 12 reports a false -Wrestrict in that assignment.
std::string folder_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string byte_size_text(std::size_t bytes) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  constexpr std::size_t kKiB = std::size_t{1} << 10;
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace foglab
