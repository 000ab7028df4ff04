// temp_dir.hpp: every test folder is private. The old fixtures named theirs from a pointer value or a pid, which
// repeat across the processes of a parallel ctest (a forked child has the parent's addresses), so one test's
// TearDown removed another's files.
#include "temp_dir.hpp"

#include <filesystem>
#include <memory>
#include <new>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace foglab::test {
namespace {

namespace fs = std::filesystem;

TEST(TempDir, TwoFoldersOfOnePrefixAreDistinctAndRemovedOneByOne) {
  auto a = std::make_unique<TempDir>("foglab_tmp_same_");
  const TempDir b("foglab_tmp_same_");
  EXPECT_NE(a->path(), b.path());
  EXPECT_TRUE(fs::is_directory(a->path()));
  const fs::path a_path = a->path();
  a.reset();
  EXPECT_FALSE(fs::exists(a_path));
  EXPECT_TRUE(fs::is_directory(b.path()));
}

TEST(TempDir, IsPrivate) {
  const TempDir d("foglab_tmp_mode_");
  EXPECT_EQ(fs::status(d.path()).permissions() & fs::perms::all, fs::perms::owner_all);
}

// A forked child makes its folder with the same prefix and at the same address as the parent's (the old fixtures
// named theirs from `this`): it must get another name, and removing its folder must leave the parent's in place.
TEST(TempDir, AForkedProcessAtTheSameAddressGetsItsOwnFolder) {
  alignas(TempDir) static unsigned char slot[sizeof(TempDir)];
  TempDir* parent = new (slot) TempDir("foglab_tmp_fork_");
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    // The child's copy of the parent's object is left alone (its folder is the parent's): a new one takes its place.
    TempDir* child = new (slot) TempDir("foglab_tmp_fork_");
    const std::string p = child->path().string();
    const bool sent = ::write(fds[1], p.data(), p.size()) == static_cast<ssize_t>(p.size());
    child->~TempDir();
    ::close(fds[1]);
    ::_exit(sent ? 0 : 3);
  }
  ::close(fds[1]);
  std::string child_path;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) child_path.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_FALSE(child_path.empty());
  EXPECT_NE(child_path, parent->path().string());
  EXPECT_FALSE(fs::exists(child_path));
  EXPECT_TRUE(fs::is_directory(parent->path()));
  parent->~TempDir();
}

}  // namespace
}  // namespace foglab::test
