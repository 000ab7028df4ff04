// foglab: the command-line front end. Exit status (SPEC.md): 0 success, 2 bad usage or bad input (one line on
// stderr naming the file, line, key or argument), 1 internal error. With --json stdout holds only the JSON object.
// Every message printed goes through printable() (core/safe_text.hpp): one line, no terminal control bytes.
// Parsing is parse_entry.hpp's (shared with the fuzz target); here the chosen command runs and errors map to status.
#include <exception>
#include <filesystem>
#include <iostream>

#include "foglab/cli/parse_entry.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/safe_text.hpp"

#ifndef FOGLAB_VERSION
#define FOGLAB_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  const foglab::cli::ParsedCommandLine cl =
      foglab::cli::parse_command_line(argc, argv, FOGLAB_VERSION, std::cout, std::cerr);
  if (cl.exit_status) return *cl.exit_status;
  try {
    return cl.chosen->run();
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
