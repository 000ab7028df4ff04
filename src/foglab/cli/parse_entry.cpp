#include "foglab/cli/parse_entry.hpp"

#include <fmt/format.h>

#include "foglab/cli/help_text.hpp"
#include "foglab/core/did_you_mean.hpp"
#include "foglab/core/safe_text.hpp"

namespace foglab::cli {
namespace {

std::vector<std::string> command_names(const std::vector<Command>& commands) {
  std::vector<std::string> names;
  for (const auto& c : commands) names.push_back(c.app->get_name());
  names.emplace_back("help");
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

// The command a name chooses, or nullptr.
const Command* find_command(const std::vector<Command>& commands, const std::string& name) {
  for (const auto& c : commands) {
    if (c.app->get_name() == name) return &c;
  }
  return nullptr;
}

// CLI11 names the arguments it did not expect; an option among them gets the chosen command's options within edit
// distance 2 ("--sweep-rat" -> "--sweep-rate").
std::string unexpected_arguments_message(const CLI::App& app, const std::vector<Command>& commands,
                                         const std::string& cli11_message) {
  const CLI::App* chosen = &app;
  for (const auto& c : commands) chosen = c.app->parsed() ? c.app : chosen;
  std::vector<std::string> options;
  for (const CLI::Option* opt : chosen->get_options()) {
    for (const std::string& name : opt->get_lnames()) options.push_back("--" + name);
  }
  std::vector<std::string> unexpected = app.remaining();
  for (const std::string& arg : chosen->remaining()) unexpected.push_back(arg);
  for (const std::string& arg : unexpected) {
    if (arg.rfind("--", 0) != 0) continue;
    const std::string name = arg.substr(0, arg.find('='));
    const std::string where = chosen == &app ? std::string("foglab") : chosen->get_name();
    return fmt::format("{}: unknown option {}{}", where, quote_input(name), did_you_mean(name, options));
  }
  return printable(cli11_message, kMessageBytes);
}

}  // namespace

ParsedCommandLine parse_command_line(int argc, const char* const* argv, const std::string& version, std::ostream& out,
                                     std::ostream& err) {
  ParsedCommandLine r;
  r.app = std::make_unique<CLI::App>("foglab: a laboratory for digital closed-loop fiber-optic gyroscopes");
  CLI::App& app = *r.app;
  use_help_formatter(app);
  app.set_version_flag("--version", "foglab " + version);
  app.require_subcommand(1);
  r.commands = {
      register_init(app),
      register_info(app),
      register_plan(app),
      register_simulate(app),
      register_deadband(app),
      register_characterize(app),
      register_inject(app),
      register_allan(app),
      register_analyze(app),
      register_board(app),
      register_suppression(app),
      register_completion(app),
  };
  // `foglab` alone: the overview, and bad usage (no command); `foglab help [COMMAND]`: the overview or the
  // command's help, status 0.
  if (argc <= 1) {
    out << overview_text(app);
    err << "foglab: error: no command given (commands: " << joined(command_names(r.commands)) << ")\n";
    r.exit_status = 2;
    return r;
  }
  const std::string first = argv[1];
  if (first == "help") {
    const std::string topic = argc > 2 ? argv[2] : "";
    const Command* c = find_command(r.commands, topic);
    if (topic.empty() || c != nullptr) {
      out << (c ? c->app->help() : overview_text(app));
      r.exit_status = 0;
      return r;
    }
  }
  if (first[0] != '-' || first == "help") {
    const std::string name = first == "help" ? argv[2] : first;
    if (find_command(r.commands, name) == nullptr) {
      const std::vector<std::string> names = command_names(r.commands);
      err << "foglab: error: unknown command " << quote_input(name) << did_you_mean(name, names)
          << " (commands: " << joined(names) << ")\n";
      r.exit_status = 2;
      return r;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    r.exit_status = app.exit(e, out, err);
    return r;
  } catch (const CLI::CallForVersion& e) {
    r.exit_status = app.exit(e, out, err);
    return r;
  } catch (const CLI::ExtrasError& e) {
    err << "foglab: error: " << unexpected_arguments_message(app, r.commands, e.what()) << '\n';
    r.exit_status = 2;
    return r;
  } catch (const CLI::ParseError& e) {
    err << "foglab: error: " << printable(e.what(), kMessageBytes) << '\n';
    r.exit_status = 2;
    return r;
  }
  for (const auto& c : r.commands) {
    if (c.app->parsed()) {
      r.chosen = &c;
      return r;
    }
  }
  r.exit_status = 2;
  return r;
}

}  // namespace foglab::cli
