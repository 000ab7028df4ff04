// AtomicFile: the rename of a temporary must never replace what is not a regular file, and follows a symlink to
// the file it names (the link stays a link).
#include "foglab/io/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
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

}  // namespace
}  // namespace foglab
