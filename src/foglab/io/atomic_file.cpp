#include "foglab/io/atomic_file.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>

#include <signal.h>
#include <unistd.h>

#include "foglab/core/error.hpp"

namespace foglab {
namespace {

// The temporary files open in this process, for the signal handler. The handler may only touch what is
// async-signal-safe: fixed storage, lock-free atomics, unlink(2), sigaction(2), raise(3). A slot's path is written
// before `used` is set (release) and `used` is cleared before the slot is reused, so the handler never reads a
// half-written path. 16 files open at once is far beyond a run's trace and report; a file beyond that, or with a
// path longer than PATH_MAX, is still atomic, only not removed on a signal (the next write's sweep removes it).
constexpr std::size_t kSlots = 16;
constexpr std::size_t kPathMax = 4096;  // PATH_MAX on Linux

struct TempSlot {
  std::atomic<bool> used{false};
  char path[kPathMax];
};
static_assert(std::atomic<bool>::is_always_lock_free);

std::array<TempSlot, kSlots> g_slots;
constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};
std::array<struct sigaction, kSignals.size()> g_previous;  // each signal's disposition before ours
std::array<bool, kSignals.size()> g_installed{};
std::mutex g_mutex;  // registration only (never taken in the handler)
int g_open = 0;

extern "C" void remove_temp_files_and_reraise(int sig) {
  const int saved_errno = errno;
  for (TempSlot& s : g_slots) {
    if (s.used.load(std::memory_order_acquire)) ::unlink(s.path);
  }
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    if (kSignals[i] == sig) ::sigaction(sig, &g_previous[i], nullptr);
  }
  errno = saved_errno;
  // Blocked while this handler runs: delivered on return, with the previous disposition (by default: the process
  // ends by `sig`, so its parent and shell see what they sent).
  ::raise(sig);
}

void install_handlers() {
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    struct sigaction previous {};
    if (::sigaction(kSignals[i], nullptr, &previous) != 0 || previous.sa_handler == SIG_IGN) continue;
    struct sigaction ours {};
    ours.sa_handler = remove_temp_files_and_reraise;
    sigemptyset(&ours.sa_mask);
    for (int s : kSignals) sigaddset(&ours.sa_mask, s);  // one handler at a time
    ours.sa_flags = SA_RESTART;
    g_previous[i] = previous;
    g_installed[i] = ::sigaction(kSignals[i], &ours, nullptr) == 0;
  }
}

void restore_handlers() {
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    if (g_installed[i]) ::sigaction(kSignals[i], &g_previous[i], nullptr);
    g_installed[i] = false;
  }
}

// Registers `path` for the handler; returns its slot or -1 when it cannot be kept (see kSlots).
int register_temp(const std::string& path) {
  const std::lock_guard lock(g_mutex);
  if (g_open++ == 0) install_handlers();
  if (path.size() >= kPathMax) return -1;
  for (std::size_t i = 0; i < kSlots; ++i) {
    TempSlot& s = g_slots[i];
    if (s.used.load(std::memory_order_relaxed)) continue;
    std::memcpy(s.path, path.c_str(), path.size() + 1);
    s.used.store(true, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_temp(int slot) {
  const std::lock_guard lock(g_mutex);
  if (slot >= 0) g_slots[static_cast<std::size_t>(slot)].used.store(false, std::memory_order_release);
  if (--g_open == 0) restore_handlers();
}

// The pid of `<prefix><pid>`, or 0 when `name` is not of that form.
pid_t temp_owner(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(first, last, pid);
  if (ec != std::errc() || end != last || pid <= 0) return 0;
  return pid;
}

}  // namespace

int sweep_stale_temp_files(const std::string& target) {
  namespace fs = std::filesystem;
  const fs::path t(target);
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  const std::string prefix = t.filename().string() + ".tmp.";
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    const pid_t pid = temp_owner(it->path().filename().string(), prefix);
    if (pid == 0 || pid == ::getpid()) continue;
    // kill(pid, 0): 0 or EPERM means the process exists (perhaps another user's); only ESRCH means it is gone.
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code status_ec;
    if (!fs::is_regular_file(it->symlink_status(status_ec))) continue;
    std::error_code remove_ec;
    if (fs::remove(it->path(), remove_ec)) ++removed;
  }
  return removed;
}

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
  sweep_stale_temp_files(target_path_);
  // Registered before it exists: a signal between the two finds nothing to unlink, never an unregistered file.
  slot_ = register_temp(temp_path_);
  registered_ = true;
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    const int err = errno;
    release();
    throw InputError(path_ + ": cannot write (" + std::strerror(err) + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) std::remove(temp_path_.c_str());
  release();
}

void AtomicFile::release() {
  if (registered_) unregister_temp(slot_);
  registered_ = false;
  slot_ = -1;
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
  release();  // the temporary is the target now: nothing for a signal to remove
}

}  // namespace foglab
