// foglab: the command-line front end. Exit status (SPEC.md): 0 success, 2 bad usage or bad input (one line on
// stderr naming the file, line, key or argument), 1 internal error. With --json stdout holds only the JSON object.
// Every message printed goes through printable() (core/safe_text.hpp): one line, no terminal control bytes.
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "foglab/cli/command.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/safe_text.hpp"

#ifndef FOGLAB_VERSION
#define FOGLAB_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  CLI::App app{"foglab: a laboratory for digital closed-loop fiber-optic gyroscopes"};
  app.set_version_flag("--version", FOGLAB_VERSION);
  app.require_subcommand(1);
  std::vector<foglab::cli::Command> commands{
      foglab::cli::register_info(app),
      foglab::cli::register_simulate(app),
      foglab::cli::register_inject(app),
      foglab::cli::register_characterize(app),
      foglab::cli::register_deadband(app),
      foglab::cli::register_allan(app),
      foglab::cli::register_analyze(app),
      foglab::cli::register_board(app),
      foglab::cli::register_suppression(app),
  };
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    bool known = false;
    std::string names;
    for (const auto& c : commands) {
      known = known || c.app->get_name() == name;
      names += (names.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!known) {
      std::cerr << "foglab: error: unknown command " << foglab::quote_input(name) << " (commands: " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "foglab: error: " << foglab::printable(e.what(), foglab::kMessageBytes) << '\n';
    return 2;
  }
  try {
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    return 2;
  } catch (const foglab::InputError& e) {
    std::cerr << "foglab: error: " << foglab::printable(e.what(), foglab::kMessageBytes) << '\n';
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the filesystem refuses (a symlink loop, no permission): bad input, not a bug.
    std::cerr << "foglab: error: " << foglab::printable(e.what(), foglab::kMessageBytes) << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "foglab: internal error: " << foglab::printable(e.what(), foglab::kMessageBytes) << '\n';
    return 1;
  }
}
