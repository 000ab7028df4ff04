// Runs the foglab CLI (FOGLAB_CLI) as a child process, for the end-to-end tests: exit status, stdout, stderr.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace foglab::test {

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` after the program name, as one shell word list; stdin is /dev/null. `program` may wrap the binary (script(1)
// for a terminal).
inline CliRun run_cli(const std::string& args, const std::filesystem::path& scratch_dir,
                      const std::string& program = FOGLAB_CLI) {
  const auto out = scratch_dir / "cli.stdout";
  const auto err = scratch_dir / "cli.stderr";
  const std::string cmd = program + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp_file(out);
  r.err = slurp_file(err);
  return r;
}

}  // namespace foglab::test
