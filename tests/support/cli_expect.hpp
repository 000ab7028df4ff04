// The CLI's bad-input contract as a test helper (SPEC.md exit status): status 2, nothing on stdout, exactly one line
// on stderr, holding each of the fragments.
#pragma once

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.hpp"

namespace foglab::test {

inline void expect_one_line_error(const std::string& args, const std::filesystem::path& dir,
                                  std::initializer_list<std::string> fragments) {
  const CliRun r = run_cli(args, dir);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  for (const std::string& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << args << "\n" << r.err << "\nwants: " << f;
}

}  // namespace foglab::test
