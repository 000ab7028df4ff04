#include "foglab/cli/help_text.hpp"

#include <memory>

#include <fmt/format.h>

#include "foglab/core/quantity.hpp"

namespace foglab::cli {

std::string rate_help(const std::string& what, std::string_view bare) {
  return fmt::format("{} ({} unless suffixed: {})", what, bare, kRateUnitSpellings);
}

std::string duration_help(const std::string& what) {
  return fmt::format("{} (s unless suffixed: {})", what, kDurationUnitSpellings);
}

std::string angle_help(const std::string& what) {
  return fmt::format("{} (deg unless suffixed: {})", what, kAngleUnitSpellings);
}

std::string HelpFormatter::make_option_desc(const CLI::Option* opt) const {
  std::string desc = CLI::Formatter::make_option_desc(opt);
  const std::string& d = opt->get_default_str();
  // A flag's captured default is its bool; an absent option's meaning is in its description.
  if (opt->get_expected_min() > 0 && !d.empty() && !opt->get_positional()) {
    desc += " [default: " + d + "]";
  }
  return desc;
}

// CLI11's own, without its "=DEFAULT" after the type name (make_option_desc says it in words).
std::string HelpFormatter::make_option_opts(const CLI::Option* opt) const {
  std::string opts = CLI::Formatter::make_option_opts(opt);
  const std::string& d = opt->get_default_str();
  if (!d.empty()) {
    if (const std::size_t at = opts.find("=" + d); at != std::string::npos) opts.erase(at, d.size() + 1);
  }
  return opts;
}

void use_help_formatter(CLI::App& app) {
  app.formatter(std::make_shared<HelpFormatter>());
  app.option_defaults()->always_capture_default();
}

std::string overview_text(const CLI::App& app) {
  std::string text = app.get_description() + "\n\nUsage: foglab COMMAND [OPTIONS]   (foglab help COMMAND, or "
                     "foglab COMMAND --help, for a command's options and defaults)\n\nCommands:\n";
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    text += fmt::format("  {:<13}{}\n", sub->get_name(), sub->get_description());
  }
  text +=
      "\nStart with your own gyro: foglab init my_gyro.toml (a commented config with every key), then\n"
      "  foglab info my_gyro.toml, foglab plan my_gyro.toml, foglab deadband my_gyro.toml --method injected\n"
      "Rates are deg/h unless suffixed (" + std::string(kRateUnitSpellings) + "), durations s (" +
      std::string(kDurationUnitSpellings) + "). Exit status: 0 ok, 2 bad input, 1 internal error.\n";
  return text;
}

}  // namespace foglab::cli
