#include "foglab/cli/parse_entry.hpp"

#include "foglab/core/safe_text.hpp"

namespace foglab::cli {

ParsedCommandLine parse_command_line(int argc, const char* const* argv, const std::string& version, std::ostream& out,
                                     std::ostream& err) {
  ParsedCommandLine r;
  r.app = std::make_unique<CLI::App>("foglab: a laboratory for digital closed-loop fiber-optic gyroscopes");
  CLI::App& app = *r.app;
  app.set_version_flag("--version", version);
  app.require_subcommand(1);
  r.commands = {
      register_info(app),
      register_simulate(app),
      register_inject(app),
      register_characterize(app),
      register_deadband(app),
      register_allan(app),
      register_analyze(app),
      register_board(app),
      register_suppression(app),
      register_plan(app),
  };
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    bool known = false;
    std::string names;
    for (const auto& c : r.commands) {
      known = known || c.app->get_name() == name;
      names += (names.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!known) {
      err << "foglab: error: unknown command " << quote_input(name) << " (commands: " << names << ")\n";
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
