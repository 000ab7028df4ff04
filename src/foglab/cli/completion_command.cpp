// `foglab completion bash`: a bash completion script written from CLI11's option tree, so it completes exactly the
// commands and options this binary has: the commands after `foglab` (and `foglab help`), each command's options
// after a '-', the choices of an option with a fixed set ("--method " -> injected, turntable), else file names.
// CMake runs it at build time and `cmake --install` puts the script in share/bash-completion/completions/foglab.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"

namespace foglab::cli {
namespace {

// "TEXT:{injected,turntable}" (CLI::IsMember's type name) -> "injected turntable"; "" without a fixed set.
std::string choices_of(const CLI::Option& opt) {
  const std::string type = opt.get_type_name();
  const std::size_t open = type.find('{');
  const std::size_t close = type.find('}', open);
  if (open == std::string::npos || close == std::string::npos) return "";
  std::string words = type.substr(open + 1, close - open - 1);
  for (char& c : words) c = c == ',' ? ' ' : c;
  return words;
}

std::string long_names(const CLI::App& app) {
  std::string names;
  for (const CLI::Option* opt : app.get_options()) {
    for (const std::string& n : opt->get_lnames()) names += (names.empty() ? "--" : " --") + n;
  }
  return names;
}

}  // namespace

std::string bash_completion(const CLI::App& root) {
  std::string commands;
  std::string per_command;
  std::string choices;
  for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; })) {
    commands += (commands.empty() ? "" : " ") + sub->get_name();
    per_command += fmt::format("    {}) opts=\"{}\" ;;\n", sub->get_name(), long_names(*sub));
    for (const CLI::Option* opt : sub->get_options()) {
      const std::string words = choices_of(*opt);
      if (words.empty() || opt->get_lnames().empty()) continue;
      choices += fmt::format("    {}:--{}) COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")); return ;;\n", sub->get_name(),
                             opt->get_lnames()[0], words);
    }
  }
  return fmt::format(
      "# bash completion for foglab, written by `foglab completion bash` from its option tree.\n"
      "_foglab() {{\n"
      "  local cur=\"${{COMP_WORDS[COMP_CWORD]}}\" prev=\"${{COMP_WORDS[COMP_CWORD-1]}}\"\n"
      "  local commands=\"{0}\"\n"
      "  if [[ $COMP_CWORD -eq 1 ]]; then COMPREPLY=($(compgen -W \"$commands help --help --version\" -- \"$cur\")); "
      "return; fi\n"
      "  local command=\"${{COMP_WORDS[1]}}\" opts=\"\"\n"
      "  if [[ $command == help ]]; then COMPREPLY=($(compgen -W \"$commands\" -- \"$cur\")); return; fi\n"
      "  case \"$command:$prev\" in\n{2}  esac\n"
      "  case \"$command\" in\n{1}  esac\n"
      "  if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\")); "
      "else COMPREPLY=($(compgen -f -- \"$cur\")); fi\n"
      "}}\n"
      "complete -o filenames -F _foglab foglab\n",
      commands, per_command, choices);
}

Command register_completion(CLI::App& root) {
  auto shell = std::make_shared<std::string>();
  CLI::App* app = root.add_subcommand("completion", "print a shell completion script: foglab completion bash");
  app->add_option("shell", *shell, "the shell")->required()->check(CLI::IsMember({"bash"}));
  // The lambda keeps `shell` alive: CLI11 writes the parsed value through the reference given to add_option.
  return {app, [&root, shell] {
            std::cout << bash_completion(root);
            return 0;
          }};
}

}  // namespace foglab::cli
