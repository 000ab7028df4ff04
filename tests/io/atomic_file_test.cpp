// AtomicFile: the rename of a temporary must never replace what is not a regular file, and follows a symlink to
// the file it names (the link stays a link). Temporaries of dead processes are swept; a signal removes the open one.
#include "foglab/io/atomic_file.hpp"

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "foglab/core/error.hpp"
#include "temp_dir.hpp"

namespace foglab {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, RefusesDevicesAndFolders) {
  EXPECT_THROW(AtomicFile("/dev/null"), InputError);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_THROW(AtomicFile(fs::temp_directory_path().string()), InputError);
}

TEST(AtomicFile, WritesThroughASymlink) {
  const test::TempDir temp("foglab_atomic_");
  const fs::path& dir = temp.path();
  const fs::path real = dir / "real.txt";
  const fs::path link = dir / "link.txt";
  fs::create_symlink(real, link);  // dangling until written
  AtomicFile f(link.string());
  f.write(std::string_view("abc"));
  f.commit();
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  std::ifstream in(real);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "abc");
}

// A pid that ran and is gone: a child that exited and was reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

std::string make_temp_dir(const char* prefix) {
  std::string tmpl = (fs::temp_directory_path() / (std::string(prefix) + "_XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp");
  return tmpl;
}

TEST(AtomicFile, SweepsTemporariesOfDeadProcessesOnly) {
  const fs::path dir = make_temp_dir("foglab_atomic_sweep");
  const fs::path target = dir / "trace.csv";
  const fs::path dead = dir / ("trace.csv.tmp." + std::to_string(dead_pid()));
  const fs::path live = dir / ("trace.csv.tmp." + std::to_string(::getppid()));  // our parent runs
  const fs::path other = dir / ("other.csv.tmp." + std::to_string(dead_pid()));  // another target's
  const fs::path not_a_pid = dir / "trace.csv.tmp.12ab";
  for (const fs::path& p : {dead, live, other, not_a_pid}) std::ofstream(p) << "partial";
  {
    AtomicFile f(target.string());
    f.write(std::string_view("new"));
    f.commit();
  }
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(not_a_pid));
  EXPECT_EQ(sweep_stale_temp_files(target.string()), 0);
  fs::remove_all(dir);
}

// In a child: an open AtomicFile, then `sig`. The child must end by that signal, its temporary gone.
void expect_signal_removes_temp(int sig) {
  const fs::path dir = make_temp_dir("foglab_atomic_signal");
  const fs::path target = dir / "out.csv";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(sig, SIG_DFL);
    AtomicFile f(target.string());
    f.write(std::string_view("partial"));
    ::raise(sig);
    ::_exit(0);  // not reached: the handler re-raises with the default action
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << sig << " " << status;
  EXPECT_TRUE(fs::is_empty(dir)) << sig;
  fs::remove_all(dir);
}

TEST(AtomicFile, SigtermSigintSighupRemoveTheOpenTemporary) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) expect_signal_removes_temp(sig);
}

TEST(AtomicFile, HandlersAreOursOnlyWhileAFileIsOpen) {
  const fs::path dir = make_temp_dir("foglab_atomic_handlers");
  struct sigaction before {};
  ::sigaction(SIGTERM, nullptr, &before);
  {
    AtomicFile f((dir / "out.csv").string());
    struct sigaction during {};
    ::sigaction(SIGTERM, nullptr, &during);
    EXPECT_NE(during.sa_handler, before.sa_handler);
  }
  struct sigaction after {};
  ::sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace foglab
