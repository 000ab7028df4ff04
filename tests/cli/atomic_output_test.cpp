// Issue 11, atomic outputs under kill: `simulate --out` killed midway (the built binary, fork/exec'd) leaves the
// target as it was (byte-identical, or absent) and, on SIGTERM or SIGINT, no `<target>.tmp.<pid>` behind. SIGKILL
// cannot be caught: its temporary is swept by the next write of the same target.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
namespace test = foglab::test;

std::string gyro() { return std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml"; }

// Starts `foglab simulate` writing `target` for long enough to be killed (1e4 s of gyro time: tens of seconds,
// under the consent limit), stdout and stderr to /dev/null.
pid_t start_simulate(const fs::path& target) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    // A test run from a background job inherits SIGINT ignored; the program under test must see it as a user would.
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    const std::string out = target.string();
    const std::string g = gyro();
    std::vector<const char*> argv{FOGLAB_CLI, "simulate", g.c_str(), "--duration", "10000", "--quiet", "--out",
                                  out.c_str(), nullptr};
    ::execv(FOGLAB_CLI, const_cast<char* const*>(argv.data()));
    ::_exit(127);
  }
  return pid;
}

fs::path temp_of(const fs::path& target, pid_t pid) {
  return fs::path(target.string() + ".tmp." + std::to_string(pid));
}

// Waits until the child's temporary file exists and has grown past its first size seen (the run is writing rows).
bool wait_until_growing(const fs::path& temp) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::uintmax_t first = 0;
  bool seen = false;
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(temp, ec);
    if (!ec && size > 0) {
      if (!seen) {
        seen = true;
        first = size;
      } else if (size > first) {
        return true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// Starts simulate on `target`, kills it by `sig` once its temporary grows; true when it ended by that signal.
// `temp` is set to the run's temporary file.
bool ended_by_signal(const fs::path& target, int sig, fs::path* temp) {
  const pid_t pid = start_simulate(target);
  *temp = temp_of(target, pid);
  const bool growing = wait_until_growing(*temp);
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(growing) << "the temporary file never grew";
  return WIFSIGNALED(status) && WTERMSIG(status) == sig;
}

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(AtomicOutput, SigkillLeavesTheOldTargetByteIdenticalAndTheNextWriteSweepsTheTemporary) {
  const test::TempDir dir("foglab_atomic_kill");
  const fs::path target = dir / "trace.csv";
  const std::string old = "time_s,rate_deg_per_h\n0,1.5\n";
  write_file(target, old);
  fs::path temp;
  ASSERT_TRUE(ended_by_signal(target, SIGKILL, &temp));
  EXPECT_EQ(test::slurp_file(target), old);
  ASSERT_TRUE(fs::exists(temp));  // SIGKILL cannot be caught
  EXPECT_GT(fs::file_size(temp), 0u);

  // The next write of the same target removes the dead run's temporary and replaces the target.
  const test::CliRun r =
      test::run_cli("simulate " + gyro() + " --duration 0.1 --quiet --out " + target.string(), dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_NE(test::slurp_file(target), old);
}

// The handler removes the temporary and re-raises: the process still ends by the signal.
TEST(AtomicOutput, SigtermLeavesNoTemporaryAndNoTarget) {
  const test::TempDir dir("foglab_atomic_term");
  fs::path temp;
  ASSERT_TRUE(ended_by_signal(dir / "trace.csv", SIGTERM, &temp));
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_TRUE(fs::is_empty(dir.path()));  // no target either
}

TEST(AtomicOutput, SigintLeavesNoTemporaryAndTheOldTarget) {
  const test::TempDir dir("foglab_atomic_int");
  const std::string old = "not really numpy";
  write_file(dir / "trace.npy", old);
  fs::path temp;
  ASSERT_TRUE(ended_by_signal(dir / "trace.npy", SIGINT, &temp));
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(test::slurp_file(dir / "trace.npy"), old);
}

}  // namespace
