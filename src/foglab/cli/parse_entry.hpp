// The `foglab` command line parsed in process, without running the command. main() runs the command this returns;
// the fuzz target fuzz/cli_args_fuzz.cpp stops here, so hostile argument lists are tried without long jobs.
// It builds the CLI11 app of every command (register_X of command.hpp), rejects an unknown command by name, and
// parses: CLI11 checks option names, counts, types and the IsMember choices. Help and version end the run with
// status 0, bad usage with status 2 and one line on `err` (SPEC.md exit status).
#pragma once

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "foglab/cli/command.hpp"

namespace foglab::cli {

struct ParsedCommandLine {
  std::unique_ptr<CLI::App> app;
  std::vector<Command> commands;   // their options point into app
  std::optional<int> exit_status;  // set when parsing ended the run (help, version, bad usage)
  const Command* chosen = nullptr;  // the command to run, when exit_status is empty
};

ParsedCommandLine parse_command_line(int argc, const char* const* argv, const std::string& version, std::ostream& out,
                                     std::ostream& err);

}  // namespace foglab::cli
