// Fuzz target: the command line of `foglab` (cli/parse_entry.hpp), parsed in process and never run. The input is the
// argument list after the program name, one argument per line ('\n'-separated; a NUL ends an argument early, as in
// a real argv). Parsing either chooses a command or ends with an exit status of 0 (help, version) or 2 (bad usage,
// with exactly one line on stderr).
#include <sstream>
#include <string>
#include <vector>

#include "foglab/cli/parse_entry.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foglab;
  std::vector<std::string> args{"foglab"};
  std::string_view text = fuzz::as_text(data, size);
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view arg = text.substr(0, end);
    args.emplace_back(arg.substr(0, arg.find('\0')));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  std::ostringstream out;
  std::ostringstream err;
  const cli::ParsedCommandLine cl =
      cli::parse_command_line(static_cast<int>(args.size()), argv.data(), "fuzz", out, err);
  if (cl.exit_status) {
    if (*cl.exit_status != 0 && *cl.exit_status != 2) fuzz::fuzz_fail("a parse exit status other than 0 or 2");
    const std::string message = err.str();
    if (*cl.exit_status == 2 && (message.empty() || message.find('\n') != message.size() - 1)) {
      fuzz::fuzz_fail("bad usage without exactly one line on stderr: " + message);
    }
  } else if (cl.chosen == nullptr) {
    fuzz::fuzz_fail("no command chosen and no exit status");
  }
  return 0;
}
