// A file written atomically: the bytes go to a temporary file beside the target, `<target>.tmp.<pid>`, and commit()
// renames it over the target. An interrupted or failed run leaves either the old file or none, never a truncated one
// that looks complete; the destructor of an uncommitted AtomicFile removes its temporary file.
// Killed runs leave no temporary behind either, as far as a process can see to it:
//  - SIGINT, SIGTERM, SIGHUP: while any AtomicFile is open, an async-signal-safe handler unlinks the open temporary
//    files, restores the signal's previous disposition and re-raises it (the process still ends by that signal). A
//    signal the process ignored when the first file opened (nohup, a background job's SIGINT) stays ignored.
//  - SIGKILL (or a crash) cannot be caught: the next AtomicFile of the same target sweeps `<target>.tmp.<pid>` files
//    whose pid no longer runs (kill(pid, 0) says ESRCH). A live pid's file is left alone: another foglab may be
//    writing it, and a reused pid only delays the sweep.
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
  const std::string& temp_path() const { return temp_path_; }

 private:
  void release();  // leaves the signal handler's table

  std::string path_;
  std::string target_path_;  // path_ with a symlink followed
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool registered_ = false;  // counted among the open temporaries (the signal handlers stay while any is)
  int slot_ = -1;            // this temporary's entry in the signal handler's table, -1 when none
  bool committed_ = false;
};

// Removes the temporary files `<target>.tmp.<pid>` beside `target` whose process no longer runs; returns how many.
// AtomicFile calls it before it opens its own.
int sweep_stale_temp_files(const std::string& target);

}  // namespace foglab
