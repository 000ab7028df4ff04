// The shape every `foglab` command takes: a register_X() that adds its CLI11 subcommand with its options and
// returns the action to run when it was chosen. main() parses, runs the chosen action and maps errors to the exit
// codes of SPEC.md (0 ok, 2 bad input, 1 internal error).
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace foglab::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command register_info(CLI::App& root);
Command register_simulate(CLI::App& root);
Command register_inject(CLI::App& root);
Command register_characterize(CLI::App& root);
Command register_deadband(CLI::App& root);
Command register_allan(CLI::App& root);
Command register_analyze(CLI::App& root);
Command register_board(CLI::App& root);
Command register_suppression(CLI::App& root);
Command register_plan(CLI::App& root);
Command register_init(CLI::App& root);
Command register_completion(CLI::App& root);

// The bash completion script of `root`'s commands and options (completion_command.cpp).
std::string bash_completion(const CLI::App& root);

}  // namespace foglab::cli
